#pragma once
/// @file IsolatedMassReader.hpp
/// Reads an isolated-mass model file (TOML, [model] kind = "isolated_mass"). The format is
/// documented in docs/isolator.md. Every error names the file, the line and the key, the
/// value and what would be valid.
///
/// Besides the physical model the file may carry analysis settings in [study.<section>]
/// tables; they are returned flattened as "section.key" entries (arrays joined by commas)
/// so that a study file and --set overrides can take precedence over them.
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/isolator/IsolatedMassModel.hpp"

namespace whirl::isolator {

struct WHIRL_API StudyEntry {
  std::string key;       ///< "section.key"
  std::string value;     ///< as text
  std::string origin;    ///< "model.toml:12: key study.sine.axis"
  std::string base_dir;  ///< directory of the model file (for relative paths)
};

struct IsolatedMassFile {
  IsolatedMassModel model;
  std::vector<StudyEntry> study;
};

/// Parse and validate a model file. Throws InputError.
WHIRL_API IsolatedMassFile readIsolatedMassFile(const std::string& path);
/// Parse a model from text; `name` is used as the file name in messages.
WHIRL_API IsolatedMassFile readIsolatedMassText(const std::string& text, const std::string& name);

}  // namespace whirl::isolator
