#pragma once
// What vamir.Seed holds: the topology pipeline's labels and the random seed they were drawn
// with, which an Evolution gives its strategy unless told otherwise (as reconstruct does).
#include <cstdint>

#include "vamir/topology/seed.h"

namespace vamir::python {

struct SeedObject {
  Seed seed;
  std::uint64_t random_seed = 1;
};

}  // namespace vamir::python
