#pragma once
/// @file ProgressCallback.hpp
/// How a long kernel computation reports how far it has got: `done` of `total` steps.
/// An empty callback means nobody is listening. The kernel never draws anything itself.
#include <cstddef>
#include <functional>

namespace whirl {

using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

}  // namespace whirl
