#include "whirl/isolator/analyses/IsolatorAnalyses.hpp"

#include "Analyses.hpp"

namespace whirl::isolator {

void registerIsolatorAnalyses(Registry& registry) {
  using namespace analyses;
#define WHIRL_REGISTER_ANALYSIS(lower, Upper) registry.add<Analysis>(lower##Info(), make##Upper);
  WHIRL_ISOLATOR_ANALYSES(WHIRL_REGISTER_ANALYSIS)
#undef WHIRL_REGISTER_ANALYSIS
}

}  // namespace whirl::isolator
