#pragma once
/// @file Study.hpp
/// A study: a model file plus its study settings (INI file, the model file's [study] tables,
/// --set overrides) -> the system every analysis of the run shares, the analyses of
/// `analysis.run` made from the registry and prepared, and their Results. Nothing is printed
/// or written here: the caller renders the Results (whirl/io/ResultWriter.hpp).
///
///     Study study(registry, options);       // reads and checks everything, runs nothing
///     Results all = study.run(progress);    // header + every analysis, in order
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/io/StudySettings.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl {

struct StudyOptions {
  std::string model_path;
  std::string study_path;              ///< empty: study.ini beside the model, if any
  std::vector<std::string> overrides;  ///< "section.key=value"
  std::string output_dir = "whirl-out";
  std::string output_units;            ///< "us" | "si" | "" (the model's)
};

class WHIRL_API Study {
 public:
  /// Reads the model and the study, builds the system, makes and prepares every analysis.
  /// InputError (naming file, key, value and what is valid) for anything wrong; runs nothing.
  Study(const Registry& registry, const StudyOptions& options);
  ~Study();
  Study(const Study&) = delete;
  Study& operator=(const Study&) = delete;

  /// What is known before running: info, settings, plugins and the report's header (the
  /// model summary, the study file, the plugins; for an isolated mass the isolator table).
  const Results& header() const { return header_; }
  /// The system the analyses share.
  const AnalysisSystem& system() const { return *system_; }
  /// The model kind: "rotor" or "isolated_mass".
  const std::string& kind() const { return kind_; }
  /// The analyses of analysis.run, as entered ("name" or "name@label").
  const std::vector<std::string>& entries() const { return entries_; }
  /// Every setting that replaced an earlier value of the same key, in order (a study file's
  /// key over the model's [study] table, a --set over either): "--set a.b=3 overrides a.b =
  /// '2' of study.ini:7". Documented behaviour, reported by the caller.
  const std::vector<std::string>& overrides() const { return overrides_; }

  /// Runs every analysis in order and returns the header followed by their results (tables of
  /// an instance NAME@LABEL are named TABLE@LABEL and titled "... [LABEL]"). `done(part)`
  /// (optional) is called after each analysis with its own results, so a caller can print as
  /// the run goes (the report names an instance on the line before its tables).
  /// An exception of an analysis that is not a whirl::Error (std::bad_alloc, any other
  /// std::exception) becomes an Error naming the analysis.
  Results run(Progress& progress = silentProgress(),
              const std::function<void(const Results& part)>& done = {});

 private:
  struct Planned;
  void plan(const Registry& registry, const StudyOptions& options);

  std::string kind_;
  std::unique_ptr<AnalysisSystem> system_;
  std::vector<std::string> entries_;
  std::vector<std::string> overrides_;
  std::vector<Planned> analyses_;
  Results header_;
};

/// Every built-in analysis (rotor and isolated mass) registered into `registry`.
WHIRL_API void registerBuiltInAnalyses(Registry& registry);

/// The registry a program uses: the built-in analyses, then every plugin on the search path
/// (pluginSearchPath(extra_dirs)).
WHIRL_API void loadRegistry(Registry& registry, const std::vector<std::string>& extra_dirs);

}  // namespace whirl
