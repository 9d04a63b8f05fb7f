#pragma once
// The built-in isolated-mass analyses (not installed): each file of this folder defines one or
// a few, with a function returning its registration record and one making it.
// IsolatorAnalyses.cpp registers them.
#include <memory>

#include "whirl/analysis/Analysis.hpp"

namespace whirl::isolator::analyses {

AnalysisInfo modesInfo();
std::unique_ptr<Analysis> makeModes(const ParamSet& p);
AnalysisInfo transmissibilityInfo();
std::unique_ptr<Analysis> makeTransmissibility(const ParamSet& p);
AnalysisInfo sineInfo();
std::unique_ptr<Analysis> makeSine(const ParamSet& p);
AnalysisInfo randomInfo();
std::unique_ptr<Analysis> makeRandom(const ParamSet& p);
AnalysisInfo halfSineInfo();
std::unique_ptr<Analysis> makeHalfSine(const ParamSet& p);
AnalysisInfo arbitraryInfo();
std::unique_ptr<Analysis> makeArbitrary(const ParamSet& p);
AnalysisInfo staticInfo();
std::unique_ptr<Analysis> makeStatic(const ParamSet& p);

}  // namespace whirl::isolator::analyses
