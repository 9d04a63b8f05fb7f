#pragma once
/// @file Listing.hpp
/// What `whirl plugins` and `whirl analyses` print: every registered implementation with its
/// parameters (name, type, default, unit in both systems, allowed range, meaning), and every
/// analysis with its study keys, the system it runs on, the shared sections it reads and the
/// tables it makes. The user guide's key tables are checked against this listing.
#include <ostream>
#include <string>

#include "whirl/core/Export.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl {

/// One parameter as a listing line pair: "name type default D unit U range\n  meaning".
WHIRL_API std::string describeSpec(const ParamSpec& spec, const std::string& indent);
/// The default of a parameter as listed: shortest round-trip text, with its SI unit.
WHIRL_API std::string listedDefault(const ParamSpec& spec);

/// Every plugin (all kinds but analyses), by kind then key.
WHIRL_API void listPlugins(const Registry& registry, std::ostream& out);
/// Every analysis, or only `name` (InputError listing the valid ones if it is unknown).
WHIRL_API void listAnalyses(const Registry& registry, std::ostream& out, const std::string& name = "");

}  // namespace whirl
