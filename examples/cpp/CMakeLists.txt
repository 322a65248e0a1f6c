# Built against an installed vamir: cmake -S examples/cpp -B build-example
# -DCMAKE_PREFIX_PATH=<the prefix vamir was installed into>
cmake_minimum_required(VERSION 3.25)
project(vamir_example LANGUAGES CXX)

find_package(vamir REQUIRED)

add_executable(reconstruct_case reconstruct_case.cpp)
target_compile_features(reconstruct_case PRIVATE cxx_std_20)
target_link_libraries(reconstruct_case PRIVATE vamir::vamir)
