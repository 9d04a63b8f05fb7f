#pragma once
// The built-in rotor analyses: each file of this folder defines one or a few, with a function
// returning its registration record and one making it (not installed). RotorAnalyses.cpp
// registers them.
#include <memory>

#include "whirl/analysis/Analysis.hpp"

namespace whirl::rotor_analyses {

AnalysisInfo naturalFrequenciesInfo();
std::unique_ptr<Analysis> makeNaturalFrequencies(const ParamSet& p);
AnalysisInfo criticalSpeedsInfo();
std::unique_ptr<Analysis> makeCriticalSpeeds(const ParamSet& p);
AnalysisInfo staticLoadsInfo();
std::unique_ptr<Analysis> makeStaticLoads(const ParamSet& p);
AnalysisInfo campbellInfo();
std::unique_ptr<Analysis> makeCampbell(const ParamSet& p);
AnalysisInfo torsionalFrequenciesInfo();
std::unique_ptr<Analysis> makeTorsionalFrequencies(const ParamSet& p);
AnalysisInfo holzerListingInfo();
std::unique_ptr<Analysis> makeHolzerListing(const ParamSet& p);
AnalysisInfo torsionalResponseInfo();
std::unique_ptr<Analysis> makeTorsionalResponse(const ParamSet& p);
AnalysisInfo resonancesInfo();
std::unique_ptr<Analysis> makeResonances(const ParamSet& p);
AnalysisInfo levelOneListingInfo();
std::unique_ptr<Analysis> makeLevelOneListing(const ParamSet& p);
AnalysisInfo dampedModesInfo();
std::unique_ptr<Analysis> makeDampedModes(const ParamSet& p);
AnalysisInfo dampedCriticalSpeedsInfo();
std::unique_ptr<Analysis> makeDampedCriticalSpeeds(const ParamSet& p);
AnalysisInfo unbalanceResponseInfo();
std::unique_ptr<Analysis> makeUnbalanceResponse(const ParamSet& p);
AnalysisInfo asynchronousResponseInfo();
std::unique_ptr<Analysis> makeAsynchronousResponse(const ParamSet& p);

}  // namespace whirl::rotor_analyses
