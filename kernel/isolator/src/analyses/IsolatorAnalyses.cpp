#include "whirl/isolator/analyses/IsolatorAnalyses.hpp"

#include "Analyses.hpp"

namespace whirl::isolator {

void registerIsolatorAnalyses(Registry& registry) {
  using namespace analyses;
  registry.add<Analysis>(modesInfo(), makeModes);
  registry.add<Analysis>(transmissibilityInfo(), makeTransmissibility);
  registry.add<Analysis>(sineInfo(), makeSine);
  registry.add<Analysis>(randomInfo(), makeRandom);
  registry.add<Analysis>(halfSineInfo(), makeHalfSine);
  registry.add<Analysis>(arbitraryInfo(), makeArbitrary);
  registry.add<Analysis>(staticInfo(), makeStatic);
}

}  // namespace whirl::isolator
