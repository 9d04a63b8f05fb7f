#pragma once
/// @file ModelReader.hpp
/// Reads a rotor model file (TOML). The format is documented in docs/user-guide.md.
/// Every error names the file, the line and the key, the value and what would be valid.
#include <string>

#include "whirl/core/Export.hpp"
#include "whirl/rotor/RotorModel.hpp"

namespace whirl {

/// Parse and validate a model file. Throws InputError.
WHIRL_API RotorModel readModelFile(const std::string& path);

/// The kind of model a file describes: [model] kind = "rotor" (default) or "isolated_mass".
/// Only parses the file; InputError if it is not valid TOML.
WHIRL_API std::string modelKind(const std::string& path);

/// Parse a model from text (for tests); `name` is used as the file name in messages.
WHIRL_API RotorModel readModelText(const std::string& text, const std::string& name);

}  // namespace whirl
