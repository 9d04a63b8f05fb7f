#pragma once
/// @file WhirlInput.hpp
/// Whirl model and study files loaded for writing a deck: the model, its study, its bearings
/// made through the registry, and the WhirlSource view WhirlToDeck reads (with each
/// analysis' Level II bearings, its bearing.NAME revisions applied).
#include <memory>
#include <string>
#include <vector>

#include "whirl/io/StudySettings.hpp"
#include "whirl/io/deck/WhirlToDeck.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/rotor/RotorSystem.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

struct LoadedPart {
  RotorModel model;
  StudySettings study;
  std::string study_name;
  std::unique_ptr<RotorSystem> system;  ///< the model's bearings and their Level-II revisions
};

/// Reads a model file and its study (with `--set` overrides). InputError if either is bad.
WHIRL_API void loadPart(LoadedPart& part, const std::string& model, const std::string& study,
              const std::vector<std::string>& overrides);

/// The parts as WhirlToDeck reads them; `parts` and `registry` must outlive the result.
WHIRL_API std::vector<WhirlSource> whirlSources(std::vector<LoadedPart>& parts, const Registry& registry);

}  // namespace whirl::deck
