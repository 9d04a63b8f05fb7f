#pragma once
/// @file RotorSystem.hpp
/// The rotor system every rotor analysis of a run shares, built in one place: the model with
/// the static loads of its load-dependent bearings filled in (typed values, not text), the
/// element and search plugins, the bearings (in series with their pedestals), Level-II bearing
/// revisions per analysis, the Level-II placements (level2.move / level2.remove), the damped
/// eigen strategies, and Level I shared by the impedance analyses.
///
/// A RotorSystem is built from a RotorModel and the run-wide settings (the study's [element],
/// [search], [damped_search], [level1], [level2] sections, read by the study layer). Parts
/// that only some analyses need (revised bearings, damped strategies, Level I) are made when
/// an analysis asks for them in Analysis::prepare; nothing is made twice.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/rotor/LevelOne.hpp"
#include "whirl/rotor/LevelTwo.hpp"
#include "whirl/rotor/Pedestal.hpp"
#include "whirl/rotor/RotorModel.hpp"

namespace whirl {

/// A plugin choice: registry key and its raw parameters, with where they came from.
struct PluginChoice {
  std::string key;
  RawParams params;
  std::string context;  ///< for messages, e.g. "study [element]"
};

/// The run-wide settings of a rotor system.
struct RotorSystemSettings {
  PluginChoice element{"euler_distributed", {}, "study [element]"};
  PluginChoice search{"newton", {}, "study [search]"};
  PluginChoice damped{"seed_newton", {}, "study [damped_search]"};
  std::string level1_cache;                 ///< level1.cache: Level I kept between runs ("" = none)
  std::vector<std::string> level2_move;     ///< level2.move entries NAME@STATION
  std::vector<std::string> level2_remove;   ///< level2.remove bearing names
  Units output = Units();                   ///< units of the results
};

/// The bearings one analysis uses, in the model's order (`view[i]` is model bearing i).
struct BearingSet {
  std::vector<const BearingImpedance*> view;
  std::vector<std::unique_ptr<BearingImpedance>> owned;  ///< the revised ones (and their pedestals)
};

/// A static load the system computed for a load-dependent bearing (static_load omitted or "auto").
struct FilledStaticLoad {
  std::string bearing;  ///< bearing name
  double load = 0.0;    ///< W along +x [N]
};

class WHIRL_API RotorSystem final : public AnalysisSystem {
 public:
  /// Builds the system. InputError for a bad plugin key or parameter, a bearing whose static
  /// load is not positive, or a bad level2.move / level2.remove entry.
  RotorSystem(const Registry& registry, RotorModel model, RotorSystemSettings settings);
  ~RotorSystem() override;

  const char* kind() const override { return "rotor"; }
  const Units& outputUnits() const override { return settings_.output; }

  const RotorModel& model() const { return model_; }
  const Registry& registry() const { return registry_; }
  const ElementTransfer& element() const { return *element_; }
  /// The element plugin and its parameters as text (the identity of a Level I cache).
  const std::string& elementId() const { return element_id_; }
  const EigenStrategy& search() const { return *search_; }
  /// The model's bearings, each in series with its pedestal if it has one.
  const std::vector<const BearingImpedance*>& bearings() const { return bearings_.view; }
  const std::vector<FilledStaticLoad>& filledStaticLoads() const { return filled_; }

  /// The bearings of an analysis whose study section revises some (`revisions`: bearing name ->
  /// "[model=PLUGIN] key=value ..."; the seed's Level II bearing cards). Without `model=` the
  /// listed parameters replace or extend the model bearing's own; with it the bearing becomes
  /// that plugin with only the listed ones. A bearing on a pedestal stays on it; a fluid-film
  /// bearing without static_load takes it from the static load distribution with the
  /// revisions in place. `label` names the analysis (instance) in messages and descriptions.
  /// No revision: the model's bearings. InputError naming the key on a malformed entry.
  std::shared_ptr<const BearingSet> bearingSet(const std::map<std::string, RawParam>& revisions,
                                               const std::string& label);

  /// Level-II placements of `bearings` (model order) with level2.move and level2.remove applied.
  std::vector<BearingPlacement> placements(const std::vector<const BearingImpedance*>& bearings) const;

  /// A damped eigen strategy of [damped_search], and its key. Each analysis makes its own: a
  /// strategy may keep state between searches (state_space reuses its reduced model).
  std::unique_ptr<DampedEigenStrategy> makeDampedStrategy() const;
  const std::string& dampedKey() const { return settings_.damped.key; }
  /// The other built-in strategy, for cross-checks (state_space <-> seed_newton).
  std::unique_ptr<DampedEigenStrategy> makeCrossCheckStrategy(const std::string& context) const;
  std::string crossCheckKey() const;

  /// Level I shared by the impedance analyses: each asks for the highest frequency it needs in
  /// prepare; Level I is built at the first levelOne() call for the highest of them (and the
  /// level1.cache file loaded then).
  void requestLevelOne(double nu_max);
  LevelOne& levelOne() const;
  /// Level I statistics as the report prints them ("  Level I: 12 points computed (...)");
  /// saves the cache file if one is set. Records them in `info`.
  std::string levelOneReport(std::map<std::string, std::string>& info) const;

  /// What the report says of the plugins: role ("element", "search", "bearing B1",
  /// "bearing B1 (label)") -> "key parameters (file)".
  const std::map<std::string, std::string>& descriptions() const { return descriptions_; }
  /// The model summary lines of the text report (model, bearings, filled static loads).
  std::vector<std::string> summary() const;

 private:
  /// Makes bearing `b` (in series with its pedestal) into `set` as model bearing `index`.
  void addBearing(BearingSet& set, std::size_t index, const BearingSpec& b,
                  const std::map<std::string, ParamSet::Value>& typed, const std::string& context) const;
  std::string describeBearing(const BearingSpec& b, const std::map<std::string, ParamSet::Value>& typed) const;

  const Registry& registry_;
  RotorModel model_;
  RotorSystemSettings settings_;
  std::unique_ptr<ElementTransfer> element_;
  std::string element_id_;
  std::unique_ptr<EigenStrategy> search_;
  BearingSet bearings_;
  std::vector<FilledStaticLoad> filled_;
  std::vector<std::map<std::string, ParamSet::Value>> typed_;  ///< per model bearing: its filled static load
  std::vector<std::shared_ptr<const BearingSet>> revised_;
  double level1_nu_max_ = 0.0;
  mutable std::unique_ptr<LevelOne> level1_;
  mutable bool level1_loaded_ = false;
  std::map<std::string, std::string> descriptions_;
};

/// Stiffness [N/m] standing in for a rigid support in the static solve: 1e6 times the
/// mid-span stiffness 48 EI/L^3 of the whole shaft (largest EI, total length L), so the support
/// yields ~1e-6 of the rotor's own deflection while the static system stays well conditioned.
WHIRL_API double rigidSupportStiffness(const RotorModel& model);

/// Static loads of the load-dependent bearings (whirl/bearing/StaticLoadParameter.hpp) of
/// `model`: sets the static stiffness of every bearing whose plugin takes a static load (unless
/// the model gives static_k / static_k_theta) to a rigid lineal support (in series with its
/// pedestal) and no angular stiffness, so that no such bearing is evaluated at standstill;
/// then, for those that omit static_load or write "auto", solves the static load distribution
/// (gravity along +x) and returns their loads along +x, in bearing order (the caller passes
/// each to its bearing as the typed value of static_load). `candidates` (optional, one flag per
/// bearing) limits which bearings may be filled; the others count as given. InputError naming
/// a bearing whose load is not positive.
WHIRL_API std::vector<FilledStaticLoad> fillStaticLoads(const Registry& registry, RotorModel& model,
                                                        const std::vector<bool>* candidates = nullptr);

/// True if `params` leave the static load to the system (no static_load, or "auto").
WHIRL_API bool isAutoStaticLoad(const RawParams& params);

}  // namespace whirl
