#pragma once
/// @file IsolatorTables.hpp
/// The tables of the isolated-mass analyses. CG response columns come in one order everywhere:
/// the six absolute accelerations (x, y, z in G; rx, ry, rz in rad/s^2), then the six relative
/// displacements and rotations.
#include "whirl/analysis/Results.hpp"

namespace whirl::tables {

namespace isolator_modes {
WHIRL_API const TableSpecPtr& frequencies();    ///< natural_frequencies: mode, frequency, damping ratio, m_eff x..rz [%]
WHIRL_API const TableSpecPtr& shapes();         ///< mode_shapes: mode, x..rz
WHIRL_API const TableSpecPtr& participation();  ///< participation_factors: mode, x..rz
WHIRL_API const TableSpecPtr& effectiveMass();  ///< effective_mass: mode, x..rz, and a total row
WHIRL_API const TableSpecPtr& damped();         ///< damped_modes (non-classical damping only)
}  // namespace isolator_modes

namespace transmissibility {
enum PeakColumn { Input, Response, Peak, Unit, At };
WHIRL_API const TableSpecPtr& curve();  ///< transmissibility_{axis}: frequency, then the 12 CG channels per G
WHIRL_API const TableSpecPtr& peaks();  ///< transmissibility_peaks
}  // namespace transmissibility

namespace sine {
WHIRL_API const TableSpecPtr& response();   ///< sine: frequency, the 12 CG amplitudes
WHIRL_API const TableSpecPtr& isolators();  ///< sine_isolators_{frequency}
}  // namespace sine

namespace random {
WHIRL_API const TableSpecPtr& rms();        ///< random: input GRMS, the 12 CG RMS values
WHIRL_API const TableSpecPtr& isolators();  ///< random_isolators
WHIRL_API const TableSpecPtr& psd();        ///< random_psd: frequency, input PSD, the 12 CG PSDs
}  // namespace random

/// half_sine and arbitrary (`{shock}` in the names).
namespace shock {
enum ExtremeColumn { Solver, Axis, AccelMax, AccelMaxAt, AccelMin, AccelMinAt, DispMax, DispMaxAt, DispMin, DispMinAt };
enum IsolatorColumn { IsoSolver, Isolator, IsoAxis, IsoMax, IsoMaxAt, IsoMin, IsoMinAt };
enum SrsColumn { Frequency, InputPositive, InputNegative, InputMaximax, CgX, CgY, CgZ };
struct Specs {
  TableSpecPtr extremes, rotation, isolators, cross_check, history, history_solver, srs;
};
WHIRL_API const Specs& halfSine();
WHIRL_API const Specs& arbitrary();
}  // namespace shock

namespace static_acceleration {
WHIRL_API const TableSpecPtr& response();   ///< static: axis, displacement, rotation
WHIRL_API const TableSpecPtr& isolators();  ///< static_isolators: deflection and force per isolator
}  // namespace static_acceleration

}  // namespace whirl::tables
