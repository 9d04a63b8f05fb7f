#pragma once
// What a damped analysis keeps between prepare and run (not installed): its bearings (with the
// section's Level-II revisions), their placements (level2.move / remove), the damped eigen
// strategy of [damped_search] (and the other one for cross-checks), and Level I / Level II for
// the highest frequency it needs: the run's shared Level I (RotorSystem::levelOne), Level II of
// its own bearings built at the first run.
#include <memory>
#include <string>

#include "Support.hpp"
#include "whirl/rotor/DampedAnalysis.hpp"

namespace whirl::rotor_analyses {

class DampedContext {
 public:
  /// In prepare: the bearings, placements and strategies of analysis `instance` (section `sec`).
  void prepare(RotorSystem& rotor, const std::map<std::string, RawParam>& revisions, const std::string& instance,
               const std::string& sec, bool cross_check, double nu_max) {
    rotor.requestLevelOne(nu_max);
    bearings_ = rotor.bearingSet(revisions, instance);
    placements_ = rotor.placements(bearings_->view);
    checkLevelTwoInputs(rotor.model(), placements_);
    strategy_ = rotor.makeDampedStrategy();
    strategy_key_ = rotor.dampedKey();
    if (cross_check) {
      other_ = rotor.makeCrossCheckStrategy("study [" + sec + "] cross_check");
      other_key_ = rotor.crossCheckKey();
    }
  }

  /// Level II of this analysis on the run's Level I (built once).
  const LevelTwo& levelTwo(const RotorSystem& rotor) const {
    if (!l2_) l2_ = std::make_unique<LevelTwo>(rotor.levelOne(), placements_);
    return *l2_;
  }

  const DampedEigenStrategy& strategy() const { return *strategy_; }
  const std::string& strategyKey() const { return strategy_key_; }
  const DampedEigenStrategy* other() const { return other_.get(); }
  const std::string& otherKey() const { return other_key_; }

 private:
  std::shared_ptr<const BearingSet> bearings_;
  std::vector<BearingPlacement> placements_;
  std::unique_ptr<DampedEigenStrategy> strategy_, other_;  // owned: a strategy may keep state between searches
  std::string strategy_key_, other_key_;
  mutable std::unique_ptr<LevelTwo> l2_;
};

}  // namespace whirl::rotor_analyses
