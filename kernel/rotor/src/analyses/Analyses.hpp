#pragma once
// The built-in rotor analyses (not installed). Each file of this folder defines one or a
// few: a function returning the analysis' registration record (key, study keys, tables,
// figures) and one making it. WHIRL_ROTOR_ANALYSES lists them, once: the list declares both
// functions of each and RotorAnalyses.cpp registers them in this order.
//
// Adding an analysis: one new file in this folder defining `AnalysisInfo nameInfo()` and
// `std::unique_ptr<Analysis> makeName(const ParamSet&)`, and one line X(name, Name) below
// (docs/architecture.md, "Adding an analysis").
#include <memory>

#include "whirl/analysis/Analysis.hpp"

#define WHIRL_ROTOR_ANALYSES(X) \
  X(naturalFrequencies, NaturalFrequencies) \
  X(criticalSpeeds, CriticalSpeeds) \
  X(staticLoads, StaticLoads) \
  X(campbell, Campbell) \
  X(torsionalFrequencies, TorsionalFrequencies) \
  X(holzerListing, HolzerListing) \
  X(torsionalResponse, TorsionalResponse) \
  X(resonances, Resonances) \
  X(levelOneListing, LevelOneListing) \
  X(dampedModes, DampedModes) \
  X(dampedCriticalSpeeds, DampedCriticalSpeeds) \
  X(unbalanceResponse, UnbalanceResponse) \
  X(asynchronousResponse, AsynchronousResponse)

namespace whirl::rotor_analyses {

#define WHIRL_DECLARE_ANALYSIS(lower, Upper) \
  AnalysisInfo lower##Info();                \
  std::unique_ptr<Analysis> make##Upper(const ParamSet& p);
WHIRL_ROTOR_ANALYSES(WHIRL_DECLARE_ANALYSIS)
#undef WHIRL_DECLARE_ANALYSIS

}  // namespace whirl::rotor_analyses
