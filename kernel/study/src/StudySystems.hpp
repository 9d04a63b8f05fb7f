#pragma once
// The two kinds of system a study builds (rotor, isolated mass): reading the model, building
// the system from the study's run-wide sections, checking that every other section belongs
// to someone, and the report header (not installed).
#include <memory>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/io/IsolatedMassReader.hpp"
#include "whirl/io/StudySettings.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/study/Study.hpp"

namespace whirl::study_systems {

using Model = std::variant<RotorModel, isolator::IsolatedMassFile>;

/// InputError "unknown study key 'SEC.KEY'" (naming the keys of the section) for a key of `raw`
/// that `schema` does not declare.
void checkKeys(const ParamSchema& schema, const RawParams& raw, const std::string& sec);

/// Reads the model file of `kind`; an isolated mass's [study] tables go into `s` first.
Model readModel(const std::string& kind, const std::string& path, StudySettings& s);
const Units& modelUnits(const Model& m);

/// Builds the system from the model and the study's run-wide sections. `units` is the output
/// unit system's name ("" = the model's); `reads` are the shared sections the running
/// analyses read.
std::unique_ptr<AnalysisSystem> build(const Registry& registry, const std::string& kind, Model model,
                                      const StudySettings& s, const std::string& units,
                                      const std::vector<std::string>& reads);

/// Checks every section of the study that is not a running analysis' own: the run-wide ones
/// (validated), those of analyses not run (validated against their schema and noted), and
/// anything else (an InputError naming the key). Returns the noted sections, sorted.
std::vector<std::string> checkSections(const Registry& registry, const std::string& kind, const StudySettings& s,
                                       const std::vector<std::string>& entries, const std::set<std::string>& running,
                                       const std::vector<std::string>& reads, const Units& model_units);

/// Info, settings, plugins and the report lines printed before the analyses.
Results header(const std::string& kind, const AnalysisSystem& system, const StudyOptions& o, const std::string& study,
               const StudySettings& s, const std::vector<std::string>& not_run);

}  // namespace whirl::study_systems
