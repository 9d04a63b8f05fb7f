#pragma once
// The built-in isolated-mass analyses (not installed). Each file of this folder defines one or a
// few: a function returning the analysis' registration record (key, study keys, tables,
// figures) and one making it. WHIRL_ISOLATOR_ANALYSES lists them, once: the list declares both
// functions of each and IsolatorAnalyses.cpp registers them in this order.
//
// Adding an analysis: one new file in this folder defining `AnalysisInfo nameInfo()` and
// `std::unique_ptr<Analysis> makeName(const ParamSet&)`, and one line X(name, Name) below
// (docs/architecture.md, "Adding an analysis").
#include <memory>

#include "whirl/analysis/Analysis.hpp"

#define WHIRL_ISOLATOR_ANALYSES(X) \
  X(modes, Modes) \
  X(transmissibility, Transmissibility) \
  X(sine, Sine) \
  X(random, Random) \
  X(halfSine, HalfSine) \
  X(arbitrary, Arbitrary) \
  X(static, Static)

namespace whirl::isolator::analyses {

#define WHIRL_DECLARE_ANALYSIS(lower, Upper) \
  AnalysisInfo lower##Info();                \
  std::unique_ptr<Analysis> make##Upper(const ParamSet& p);
WHIRL_ISOLATOR_ANALYSES(WHIRL_DECLARE_ANALYSIS)
#undef WHIRL_DECLARE_ANALYSIS

}  // namespace whirl::isolator::analyses
