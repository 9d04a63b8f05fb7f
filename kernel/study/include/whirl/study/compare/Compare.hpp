#pragma once
/// @file Compare.hpp
/// `whirl compare`: runs a model's study under every combination of the varied settings
/// (--vary KEY=V1,V2,...) and tabulates every tracked result quantity against the reference (a
/// combination, or exact values; see Comparison.hpp): on `out` and as compare.md, compare.csv,
/// combinations.csv and compare.json in the output folder; each combination's own results in
/// DIR/runs/NN/.
#include <ostream>
#include <string>
#include <vector>

#include "whirl/study/Study.hpp"
#include "whirl/study/compare/Variation.hpp"

namespace whirl::compare {

struct CompareOptions {
  StudyOptions run;                    ///< model, study, --set, units
  std::vector<Axis> axes;              ///< the --vary axes
  std::vector<std::string> reference;  ///< --reference key=value pairs
  std::string exact_file;              ///< --exact FILE
  std::string output_dir = "whirl-compare";
  std::vector<std::string> only;  ///< keep the quantities whose id contains one of these
};

/// Checks every combination before anything runs (InputError naming the combination), runs
/// them, writes the tables. Returns 0. `notes` (optional) gets the overrides of the --set
/// options over the study ("whirl: note: ..."; a --vary value is no override, it is the point).
WHIRL_API int runComparison(const Registry& registry, const CompareOptions& options, std::ostream& out,
                            Progress& progress = silentProgress(), std::ostream* notes = nullptr);

/// The figures of a comparison: error versus refinement per varied numeric key.
WHIRL_API std::vector<Figure> compareFigures(const FigureInput& in);

}  // namespace whirl::compare
