#include "whirl/rotor/analyses/RotorAnalyses.hpp"

#include "Analyses.hpp"

namespace whirl {

void registerRotorAnalyses(Registry& registry) {
  using namespace rotor_analyses;
  registry.add<Analysis>(naturalFrequenciesInfo(), makeNaturalFrequencies);
  registry.add<Analysis>(criticalSpeedsInfo(), makeCriticalSpeeds);
  registry.add<Analysis>(staticLoadsInfo(), makeStaticLoads);
  registry.add<Analysis>(campbellInfo(), makeCampbell);
  registry.add<Analysis>(torsionalFrequenciesInfo(), makeTorsionalFrequencies);
  registry.add<Analysis>(holzerListingInfo(), makeHolzerListing);
  registry.add<Analysis>(torsionalResponseInfo(), makeTorsionalResponse);
  registry.add<Analysis>(resonancesInfo(), makeResonances);
  registry.add<Analysis>(levelOneListingInfo(), makeLevelOneListing);
  registry.add<Analysis>(dampedModesInfo(), makeDampedModes);
  registry.add<Analysis>(dampedCriticalSpeedsInfo(), makeDampedCriticalSpeeds);
  registry.add<Analysis>(unbalanceResponseInfo(), makeUnbalanceResponse);
  registry.add<Analysis>(asynchronousResponseInfo(), makeAsynchronousResponse);
}

}  // namespace whirl
