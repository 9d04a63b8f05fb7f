#pragma once
/// @file PluginInfo.hpp
/// What the registry knows of one registered implementation, and how an interface names
/// its kind (the first word of its study section: element, bearing, search, ...).
#include <string>

#include "whirl/core/Params.hpp"

namespace whirl {

/// Kind of each interface: every interface header specializes it with
///     static constexpr const char* name;  // e.g. "element"
///     static constexpr int rank;          // order in listings
template <class I> struct InterfaceKind;

/// What `whirl plugins` (and `whirl analyses`) list for one registered implementation.
struct PluginInfo {
  std::string kind;         ///< interface kind
  std::string key;          ///< registry key, e.g. "euler_distributed"
  std::string description;  ///< one line
  std::string source;       ///< shared object it came from, or "(built in)"
  ParamSchema schema;
};

/// The registration record of interface I: PluginInfo, or a richer struct derived from it
/// (an interface header specializes this, e.g. AnalysisInfo for Analysis).
template <class I> struct InterfaceInfo {
  using type = PluginInfo;
};

}  // namespace whirl
