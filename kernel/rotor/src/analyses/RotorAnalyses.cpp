#include "whirl/rotor/analyses/RotorAnalyses.hpp"

#include "Analyses.hpp"

namespace whirl {

void registerRotorAnalyses(Registry& registry) {
  using namespace rotor_analyses;
#define WHIRL_REGISTER_ANALYSIS(lower, Upper) registry.add<Analysis>(lower##Info(), make##Upper);
  WHIRL_ROTOR_ANALYSES(WHIRL_REGISTER_ANALYSIS)
#undef WHIRL_REGISTER_ANALYSIS
}

}  // namespace whirl
