#pragma once
/// @file Variation.hpp
/// The settings a comparison varies (`--vary section.key=v1,v2,...`) and the combinations
/// they span. A plugin parameter (e.g. element.subdivisions) applies only to combinations
/// whose selected plugin declares it; elsewhere it is left out, and combinations that become
/// identical are run once.
#include <functional>
#include <string>
#include <vector>

#include "whirl/plugin/Registry.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::compare {

/// One --vary option: a study key and its values, listed from coarse to fine.
struct Axis {
  std::string key;  ///< "section.key"
  std::vector<std::string> values;
  bool numeric = false;  ///< every value a positive number: a refinement, with an observed order
};

/// One run of the study.
struct WHIRL_API Combination {
  std::vector<int> value_index;  ///< per axis: index into Axis::values, -1 = not applicable
  std::vector<std::string> overrides() const;  ///< "section.key=value" (needs the axes)
  const std::vector<Axis>* axes = nullptr;
  std::string label() const;  ///< "element.model=myklestad_lumped element.subdivisions=4"
  const std::string* value(std::size_t axis) const;  ///< nullptr if not applicable
};

/// Parse "section.key=v1,v2,..."; InputError if malformed.
WHIRL_API Axis parseAxis(const std::string& option);

/// The plugin selected in a plugin section ("element", "search", "damped_search",
/// "integrator") by default, by the study (`base`, the study's settings and --set
/// overrides) or by an axis of this combination.
struct Selection {
  std::string section;   ///< "element"
  std::string selector;  ///< "model"
  std::string fallback;  ///< the analyses' default plugin key
};
WHIRL_API const std::vector<Selection>& pluginSections();

/// Every combination of the axes (the first axis varies slowest), with plugin parameters
/// left out where the selected plugin does not declare them, duplicates removed.
/// `base_value(key)` returns the study's value of a key, or "" if unset.
/// InputError: an axis key that no selected plugin declares (listing the valid parameters),
/// an unknown plugin key, or a key given twice.
WHIRL_API std::vector<Combination> combinations(const std::vector<Axis>& axes, const Registry& registry,
                                      const std::function<std::string(const std::string&)>& base_value);

}  // namespace whirl::compare
