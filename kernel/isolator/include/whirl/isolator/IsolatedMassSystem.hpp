#pragma once
/// @file IsolatedMassSystem.hpp
/// The isolated mass every isolator analysis of a run shares: the model (with a study's modal
/// damping override applied), its SixDofSystem (matrices, modes, channels), the time
/// integrator of the shock analyses (made when one asks for it), the shock response spectrum
/// settings ([srs]) and whether time histories are written ([output] histories).
#include <memory>
#include <string>
#include <vector>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/isolator/SixDofSystem.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::isolator {

/// [srs]: the oscillators of every shock response spectrum.
struct SrsSettings {
  double f_min = 10.0, f_max = 2000.0;  ///< [Hz]
  int points_per_octave = 6;
  double q = 10.0;
};

struct IsolatedMassSettings {
  Units output = Units();
  std::string integrator = "cvode";  ///< [integrator] method
  RawParams integrator_params;       ///< [integrator] besides method
  bool integrator_section = false;   ///< the study has an [integrator] section: make it even if no analysis needs it
  SrsSettings srs;
  bool write_histories = true;
};

class WHIRL_API IsolatedMassSystem final : public AnalysisSystem {
 public:
  /// Validates the model and solves its modes (InputError for a rigid-body mode).
  IsolatedMassSystem(const Registry& registry, IsolatedMassModel model, IsolatedMassSettings settings);
  ~IsolatedMassSystem() override;

  const char* kind() const override { return "isolated_mass"; }
  const Units& outputUnits() const override { return settings_.output; }

  const SixDofSystem& system() const { return system_; }
  const IsolatedMassModel& model() const { return system_.model(); }
  const SrsSettings& srs() const { return settings_.srs; }
  bool writeHistories() const { return settings_.write_histories; }

  /// The time integrator of [integrator] (made on first use: in Analysis::prepare).
  const TimeIntegrator& integrator();
  const TimeIntegrator& integrator() const;
  /// The integrator's registry key (the solver name in the shock tables).
  const std::string& integratorKey() const { return settings_.integrator; }

  /// role -> "key parameters  (file)" of the plugins used (the integrator).
  const std::map<std::string, std::string>& descriptions() const { return descriptions_; }
  /// The model summary lines of the text report.
  std::vector<std::string> summary(const std::string& study) const;
  /// The table of isolators (positions relative to the CG, stiffness, damping), in output units.
  Table isolatorTable() const;

 private:
  const Registry& registry_;
  IsolatedMassSettings settings_;
  SixDofSystem system_;
  std::unique_ptr<TimeIntegrator> integrator_;
  std::map<std::string, std::string> descriptions_;
};

}  // namespace whirl::isolator

namespace whirl::tables::isolators {
/// The isolators of an isolated mass (printed before its analyses).
enum Column { Isolator, X, Y, Z, Kx, Ky, Kz, Krx, Kry, Krz, Cx, Cy, Cz, Crx, Cry, Crz };
WHIRL_API const TableSpecPtr& spec();
}  // namespace whirl::tables::isolators
