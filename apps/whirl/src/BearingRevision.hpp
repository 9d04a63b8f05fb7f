#pragma once
/// @file BearingRevision.hpp
/// Level-II bearing revision of one analysis (the seed's Level II bearing cards, which may
/// differ from one speed group to the next): the study key
///     <analysis>.bearing.<NAME> = [model=<plugin>] key=value key=value ...
/// revises the model's bearing NAME for that analysis (or analysis instance) only. Without
/// `model=` the listed parameters replace or extend the model bearing's own; with it the
/// bearing becomes that plugin with only the listed parameters. A bearing on a pedestal stays
/// on it. Bearings without a revision key are the model's. A relative path in a revision
/// (`file=coeffs.csv`) is relative to the study file's folder, as a model file's are to the
/// model's; given with --set, to the current directory.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Settings.hpp"
#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::app {

/// The bearings one analysis uses, in the model's order (`view[i]` is model bearing i).
struct BearingSet {
  std::vector<const BearingImpedance*> view;
  std::vector<std::unique_ptr<BearingImpedance>> owned;  ///< the revised ones
};

/// Reads `<section>.bearing.<NAME>` for every model bearing. `base` are the model's bearings;
/// `described` receives "bearing NAME (section)" -> plugin description for each revision, its
/// numbers in `shown_units` with their labels (nullptr: the model's units).
/// InputError naming the key on a malformed entry, an unknown plugin or parameter.
std::shared_ptr<const BearingSet> reviseBearings(const Registry& registry, const RotorModel& model,
                                                 const std::vector<const BearingImpedance*>& base, Settings& s,
                                                 const std::string& section, const std::string& label,
                                                 std::map<std::string, std::string>& described,
                                                 const Units* shown_units = nullptr);

}  // namespace whirl::app
