# The strategy interface, its registry, the annealing schedule the evolutions share, and the
# comparison of strategies by the one metric.
add_library(vamir_strategy STATIC
  compare.cpp
  strategy.cpp
)
target_link_libraries(vamir_strategy PUBLIC vamir_model vamir_metric vamir_topology)
vamir_library(vamir_strategy)
