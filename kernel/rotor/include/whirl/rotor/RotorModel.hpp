#pragma once
/// @file RotorModel.hpp
/// The rotor description shared by every analysis: stations along the axis, uniform
/// segments between them, materials, lumped rigid bodies, bearings, constraints and action
/// stations. Everything is SI; station and segment indices are 0-based here (files and
/// reports are 1-based).
#include <optional>
#include <string>
#include <vector>

#include "whirl/rotor/Pedestal.hpp"
#include "whirl/core/Export.hpp"
#include "whirl/core/Params.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/search/DampedEigenStrategy.hpp"

namespace whirl {

struct Material {
  std::string name;
  double density = 0.0;  ///< mass density [kg/m^3]
  double E = 0.0;        ///< Young's modulus [Pa]
  double G = 0.0;        ///< shear modulus [Pa]
  int first_segment = 0; ///< applies from this segment on, until the next material
};

/// A uniform segment between station k and k+1, with separate stiffness and mass diameters.
struct Segment {
  double length = 0.0;
  double outer_diameter = 0.0;       ///< stiffness outer diameter D_o [m]
  double inner_diameter = 0.0;       ///< stiffness inner diameter D_i [m]
  double mass_outer_diameter = 0.0;  ///< mass outer diameter d_o [m]
  double mass_inner_diameter = 0.0;  ///< mass inner diameter d_i [m]
};

/// A lumped rigid body (disk, impeller, collar) at a station.
struct RigidBody {
  std::string name;
  int station = 0;
  double mass = 0.0;        ///< [kg]
  double polar = 0.0;       ///< polar moment of inertia I_p [kg*m^2]
  double transverse = 0.0;  ///< transverse moment of inertia J_t about its own CG [kg*m^2]
  double cg_offset = 0.0;   ///< axial CG offset Delta, + toward higher z [m]
};

/// Static data of a bearing for the static load distribution (spec Sec. 11).
struct BearingStatic {
  std::optional<double> k;        ///< static lineal stiffness [N/m]; unset: the model's Kxx at rest
  std::optional<double> k_theta;  ///< static angular stiffness [N*m/rad]; unset: 0, no angular restraint (Card 7 T5)
  double misalignment_x = 0.0;    ///< bearing offset along x (vertical) [m]
  double misalignment_y = 0.0;    ///< bearing offset along y [m]
};

/// A bearing at a station: its model is a BearingImpedance plugin key with raw parameters
/// (converted to SI when the plugin is created), its static data and its pedestal.
struct BearingSpec {
  std::string name;
  int station = 0;
  std::string model;
  RawParams params;
  std::string origin;  ///< "file:line" of the bearing's table
  BearingStatic statics;                         ///< its data for the static load distribution
  std::optional<PedestalProperties> pedestal;    ///< the pedestal it sits on (pedestal_* keys), if any
};


/// A Level-I nominal isotropic, undamped spring at a station (spec Sec. 3.5): part of the
/// rotor whose impedance Level I computes; Level II replaces it by actual bearings.
struct NominalSpring {
  int station = 0;
  double k = 0.0;        ///< lineal [N/m]
  double k_theta = 0.0;  ///< angular [N*m/rad]
};

/// Ideal constraints (rigid supports) at a station.
struct Constraint {
  int station = 0;
  bool deflection = false;  ///< w = 0 (both planes)
  bool slope = false;       ///< theta = 0 (both planes)
  bool twist = false;       ///< phi = 0
};

/// A torsional spring from a station to ground (torsional analyses only).
struct TorsionalSpring {
  int station = 0;
  double k = 0.0;  ///< torsional stiffness [N*m/rad]
};

/// A station where loads act, bearings may be altered and results are wanted.
struct ActionStation {
  int station = 0;
  bool torque = false;  ///< torsional moment capability
  bool force = false;   ///< lateral force capability (-> deflection)
  bool moment = false;  ///< lateral moment capability (-> slope)
};

class WHIRL_API RotorModel {
 public:
  std::string name;
  std::string source;  ///< model file path
  Units units;         ///< the unit system the model was written in
  std::vector<Material> materials;
  std::vector<Segment> segments;
  std::vector<RigidBody> bodies;
  std::vector<BearingSpec> bearings;
  std::vector<NominalSpring> nominal_springs;
  std::vector<Constraint> constraints;
  std::vector<ActionStation> actions;
  std::vector<TorsionalSpring> torsional_springs;

  int stationCount() const { return int(segments.size()) + 1; }
  /// Axial coordinate of every station (station 0 at z = 0).
  std::vector<double> stationPositions() const;
  /// Material of segment k.
  const Material& materialOf(int segment) const;
  /// Section properties of segment k.
  SegmentSection section(int segment) const;
  /// The element's piece count of every segment up to nu_max [rad/s], checked before anything
  /// is allocated: InputError naming the segment, the system ("lateral", "torsional") and the
  /// window above kMaxPiecesPerSegment pieces in a segment or kMaxPiecesTotal in all.
  std::vector<int> pieceCounts(const ElementTransfer& element, double nu_max, const std::string& system) const;
  /// The rotor as assembled for the analyses: every segment's section, the rigid bodies, the
  /// lateral constraints (what the damped strategies may discretise themselves).
  AssembledRotor assembled() const;
  /// Total mass of shaft and rigid bodies [kg].
  double totalMass() const;
  /// Total polar inertia of the rigid bodies [kg*m^2].
  double totalBodyPolarInertia() const;
  /// Throws InputError if the model is inconsistent (checks every rule the reader checks,
  /// for models built in code).
  void validate() const;
};

}  // namespace whirl
