#pragma once
/// @file Analysis.hpp
/// Interface: an analysis — what a study's `analysis.run` names (critical_speeds,
/// unbalance_response, transmissibility, ...). Analyses are registered in the Registry like
/// every plugin: a key, a ParamSchema of their study keys, and a factory; the registration
/// (AnalysisInfo) also declares the system they run on, the tables they make and their figures.
///
/// Contract
/// - The factory receives the analysis' study section, validated against its schema (an
///   instance NAME@LABEL: its own section over the shared [NAME] one) and keeps it. It may
///   throw InputError for combinations the schema cannot express (both forms of a window).
/// - `prepare` (told which analysis.run entry it is) checks the settings against the system (station numbers, action stations,
///   loads) and asks the system for what `run` will need (the frequency range of Level I,
///   revised bearings). It throws InputError naming the key and the valid values; it runs no
///   analysis. Every analysis of a study is prepared before any runs, so a bad key fails fast.
/// - `run` computes and returns Results holding only tables made from the declared specs
///   (makeTable), the lines the text report prints between them, and the warnings. It prints
///   nothing and writes no file. It may throw NumericalError when the numbers cannot be
///   trusted. It reports its progress through `progress` (which may ignore it).
/// - An analysis is used by one thread at a time; `run` may be called more than once.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "whirl/analysis/Figure.hpp"
#include "whirl/analysis/Results.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Export.hpp"
#include "whirl/core/Params.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/plugin/PluginInfo.hpp"

namespace whirl {

/// The assembled system an analysis runs on: RotorSystem (whirl/rotor/RotorSystem.hpp) or
/// IsolatedMassSystem (whirl/isolator/IsolatedMassSystem.hpp).
class WHIRL_API AnalysisSystem {
 public:
  virtual ~AnalysisSystem();
  /// "rotor" or "isolated_mass" (AnalysisInfo::system of the analyses that take it).
  virtual const char* kind() const = 0;
  /// The unit system results are reported in.
  virtual const Units& outputUnits() const = 0;

  /// This system as S; InputError naming `analysis` if it is another kind.
  template <class S> const S& as(const std::string& analysis) const {
    if (const auto* s = dynamic_cast<const S*>(this)) return *s;
    throw InputError("analysis '" + analysis + "' does not run on a " + kind() + " model");
  }
  template <class S> S& as(const std::string& analysis) {
    if (auto* s = dynamic_cast<S*>(this)) return *s;
    throw InputError("analysis '" + analysis + "' does not run on a " + kind() + " model");
  }
};

/// Where an analysis reports how far it has got (a terminal bar, a notebook widget, nothing).
class WHIRL_API Progress {
 public:
  virtual ~Progress();
  /// A task of `total` steps starts (0: unknown until update() says).
  virtual void begin(const std::string& label, std::size_t total) = 0;
  /// `done` of `total` steps are done (`total` may change).
  virtual void update(std::size_t done, std::size_t total) = 0;
  /// The task is over (erase a bar).
  virtual void end() = 0;
};

/// A Progress that ignores everything.
WHIRL_API Progress& silentProgress();

/// One task of a Progress for the time of a scope: begin() now, end() when destroyed.
class WHIRL_API ProgressTask {
 public:
  ProgressTask(Progress& p, const std::string& label, std::size_t total);
  ~ProgressTask();
  ProgressTask(const ProgressTask&) = delete;
  ProgressTask& operator=(const ProgressTask&) = delete;
  void step();
  /// A kernel ProgressCallback forwarding to update(); valid while this task lives.
  std::function<void(std::size_t, std::size_t)> callback();

 private:
  Progress& p_;
  std::size_t done_ = 0, total_ = 0;
};

class WHIRL_API Analysis {
 public:
  virtual ~Analysis();
  /// @param instance the entry of analysis.run this is ("name" or "name@label"), for messages
  virtual void prepare(AnalysisSystem& system, const std::string& instance) = 0;
  virtual Results run(const AnalysisSystem& system, Progress& progress) const = 0;
};

class RotorModel;  // whirl/rotor/RotorModel.hpp (the figures of rotor analyses include it)

/// What the figures of an analysis see: every table of the run (figures may combine tables
/// of several analyses; an analysis run as instances has one table per instance), its output
/// units, and the rotor model of a rotor run if it is known (bearing and disk markers).
struct FigureInput {
  const Results& results;
  const Units& units;
  const RotorModel* rotor = nullptr;
};

/// The name of a figure of `table`: `base`, with the table's instance label ("@label") if it
/// has one, so the figures of instances never overwrite each other.
WHIRL_API std::string figureName(const std::string& base, const Table& table);
using FigureMaker = std::function<std::vector<Figure>(const FigureInput&)>;

/// The registration of an analysis: PluginInfo (kind "analysis", key, description, source,
/// schema of its study keys) and what it declares besides.
struct AnalysisInfo : PluginInfo {
  std::string system;                ///< kind of system it runs on: "rotor" | "isolated_mass"
  std::vector<TableSpecPtr> tables;  ///< every table it can make
  /// Study sections it reads besides its own ([damped_search], [level1], [level2]): their keys
  /// are an error in a study that runs no analysis reading them only when they are misspelt.
  std::vector<std::string> reads;
  FigureMaker figures;  ///< its figures (may be empty)
};

template <> struct InterfaceKind<Analysis> {
  static constexpr const char* name = "analysis";
  static constexpr int rank = 5;
};
template <> struct InterfaceInfo<Analysis> {
  using type = AnalysisInfo;
};

}  // namespace whirl
