#pragma once
/// @file ModelKeys.hpp
/// The valid range of every number of a rotor model file, declared in one place with the
/// same schema machinery as plugin parameters (ParamSchema): "segment.length" is the key
/// `length` of every [[segment]]; "rotor.*" are derived quantities of the whole model.
/// Ranges are SI, inclusive and physically generous: they only refuse what no real rotor
/// has and what would overflow, underflow or exhaust memory in an analysis. The list is in
/// docs/user-guide.md, "Limits and input errors".
#include <string>

#include "whirl/core/Params.hpp"

namespace whirl::io {

/// Every declared number of a rotor model file.
const ParamSchema& modelKeys();
/// The declaration of `table.key` ("segment.length"); Error if there is none (a reader bug).
const ParamSpec& modelKey(const std::string& name);

}  // namespace whirl::io
