#pragma once
/// @file PedestalProperties.hpp
/// The flexible pedestal a bearing may sit on (spec Sec. 6.3): its mass and isotropic lineal
/// and angular stiffness and damping to ground, SI. Shared by the kernel's series bearing and
/// by damped strategies that model the pedestal as degrees of freedom of their own.

namespace whirl {

struct PedestalProperties {
  double mass = 0.0;        ///< [kg]
  double k = 0.0;           ///< lineal stiffness to ground [N/m]
  double b = 0.0;           ///< lineal damping to ground [N*s/m]
  double inertia = 0.0;     ///< rotational inertia (angular block) [kg*m^2]
  double k_theta = 0.0;     ///< angular stiffness to ground [N*m/rad]; 0 = angularly rigid
  double b_theta = 0.0;     ///< angular damping [N*m*s/rad]
};

}  // namespace whirl
