#pragma once
// Conversions between Eigen and ODE's row-major 3x4 rotation matrices and vectors, for the
// engine's files that build or read ODE objects.

#include <ode/ode.h>
#include <Eigen/Geometry>

namespace fg {

/// ODE's index of the z axis, the direction argument of dMassSetCylinderTotal and
/// dMassSetCapsuleTotal that lays the shape along its local z.
constexpr int kOdeAxisZ = 3;

/// `m` as ODE's dMatrix3 (3 rows of 4, the 4th column unused).
inline void to_ode(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0;
  }
}

/// An ODE rotation matrix as Eigen.
inline Eigen::Matrix3d from_ode(const dReal* r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i * 4 + j];
  return m;
}

/// An ODE vector as Eigen.
inline Eigen::Vector3d from_ode_vector(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace fg
