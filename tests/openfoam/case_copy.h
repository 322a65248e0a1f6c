#pragma once
// What the OpenFOAM tests share: the generated cases, copies of them to damage, and the message
// of the InputError a read throws.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "vamir/error.h"

namespace openfoam_tests {

using vamir::InputError;

namespace fs = std::filesystem;

inline const std::string cases = VAMIR_OPENFOAM_CASES;

inline std::string case_path(const std::string& name) { return cases + "/" + name; }

/// The message of the InputError `read` throws (fails the test when it throws nothing).
inline std::string input_error(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

/// A fresh temporary directory for the running test, unique across processes.
inline fs::path test_directory() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / ("vamir_openfoam_" + std::string(test->name()) +
                                                    "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// A copy of a case in a fresh temporary directory, removed at the end of the test.
class CaseCopy {
 public:
  explicit CaseCopy(const std::string& name) {
    root_ = test_directory();
    fs::copy(case_path(name), root_ / name, fs::copy_options::recursive);
    dir_ = (root_ / name).string();
  }
  ~CaseCopy() { fs::remove_all(root_); }
  const std::string& dir() const { return dir_; }
  std::string file(const std::string& relative) const { return dir_ + "/" + relative; }

  /// Keeps the first `fraction` of the file's bytes.
  void truncate(const std::string& relative, double fraction) const {
    const std::string path = file(relative);
    fs::resize_file(path, std::uintmax_t(double(fs::file_size(path)) * fraction));
  }
  /// Replaces the first occurrence of `from` in the file with `to`.
  void replace(const std::string& relative, const std::string& from, const std::string& to) const {
    std::string text = read(relative);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << relative;
    text.replace(at, from.size(), to);
    write(relative, text);
  }
  std::string read(const std::string& relative) const {
    std::ifstream in(file(relative), std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void write(const std::string& relative, const std::string& text) const {
    std::ofstream(file(relative), std::ios::binary) << text;
  }

 private:
  fs::path root_;
  std::string dir_;
};

}  // namespace openfoam_tests
