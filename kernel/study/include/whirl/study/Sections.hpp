#pragma once
/// @file Sections.hpp
/// The study sections that belong to no single analysis: the run's selection ([analysis]), the
/// plugin selections ([element], [search], [damped_search], [integrator]) and the shared
/// settings of a system ([level1], [level2]; [damping], [srs], [output]). Each is declared once
/// here, with a ParamSchema like an analysis' own keys: the study validates against these
/// declarations and `whirl analyses` lists them, so the reference cannot drift from the code.
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/Params.hpp"

namespace whirl {

struct StudySection {
  std::string name;         ///< section name, e.g. "level2"
  std::string system;       ///< "rotor", "isolated_mass" or "" (every system)
  std::string description;  ///< one line
  ParamSchema schema;       ///< its keys (for a plugin selection: only the selecting key)
  std::string plugin_kind;  ///< a plugin selection: the interface kind whose parameters also go here
  std::string read_by;      ///< when it is read, e.g. "analyses that list it under 'also reads'"
};

/// Every shared section, in listing order.
WHIRL_API const std::vector<StudySection>& studySections();
/// The section `name` (std::out_of_range if it is not one).
WHIRL_API const StudySection& studySection(const std::string& name);

}  // namespace whirl
