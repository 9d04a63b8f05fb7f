#pragma once
/// @file StaticLoadParameter.hpp
/// How a bearing plugin asks for its static load (fluid-film bearings: the coefficients scale
/// with the load W and the Sommerfeld number depends on it). A bearing opts in by declaring a
/// Real parameter named `static_load` with Quantity::Force; when a model omits it or writes
/// `static_load = "auto"`, the whirl application computes the rotor's static load
/// distribution once at set-up (gravity along +x, whirl/rotor/StaticLoads.hpp) and fills
/// the parameter with the bearing's load along +x before it constructs the plugin. The plugin
/// itself only ever sees a number. Such a bearing is never evaluated at standstill for the
/// static solve: it enters it as a rigid support (its static_k, if the model gives one).
#include "whirl/core/Params.hpp"

namespace whirl {

inline constexpr const char* kStaticLoadParameter = "static_load";
inline constexpr const char* kStaticLoadAuto = "auto";

/// True if a bearing with this schema takes its static load as the parameter `static_load`.
inline bool takesStaticLoad(const ParamSchema& schema) {
  const ParamSpec* p = schema.find(kStaticLoadParameter);
  return p != nullptr && p->type == ParamType::Real && p->quantity == Quantity::Force;
}

}  // namespace whirl
