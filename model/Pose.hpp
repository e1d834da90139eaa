// Pose of the platform and the rotation it implies, templated on the scalar type.
//
// Planar pose (x, z, theta) [m, m, rad]: P = (x, 0, z); R rotates the (x, z) plane by theta,
//   R b = (cos t bx - sin t bz, by, sin t bx + cos t bz)   (model.md section 1).
// Spatial pose (x, y, z, roll, pitch, yaw) [m, rad]: P = (x, y, z);
//   R = Rz(yaw) Ry(pitch) Rx(roll), i.e. roll about the world x axis first, then pitch about the
//   world y axis, then yaw about the world z axis.
#pragma once

#include <array>
#include <cmath>

#include "model/Dual.hpp"
#include "model/Robot.hpp"

namespace cdpr {

template <typename T>
using Vec3 = std::array<T, 3>;

// Row-major 3x3 rotation.
template <typename T>
using Mat3 = std::array<T, 9>;

template <int Dof, typename T>
Mat3<T> platformRotation(const T* pose) {
  if constexpr (Dof == 3) {
    const SinCos<T> t = sinCos(pose[2]);
    const T &c = t.cos, &s = t.sin;
    return {c, T(0.0), -s, T(0.0), T(1.0), T(0.0), s, T(0.0), c};
  } else {
    const SinCos<T> r = sinCos(pose[3]), p = sinCos(pose[4]), y = sinCos(pose[5]);
    const T &cr = r.cos, &sr = r.sin, &cp = p.cos, &sp = p.sin, &cy = y.cos, &sy = y.sin;
    return {cy * cp,
            cy * sp * sr - sy * cr,
            cy * sp * cr + sy * sr,
            sy * cp,
            sy * sp * sr + cy * cr,
            sy * sp * cr - cy * sr,
            -sp,
            cp * sr,
            cp * cr};
  }
}

template <int Dof, typename T>
Vec3<T> platformPosition(const T* pose) {
  if constexpr (Dof == 3) {
    return {pose[0], T(0.0), pose[1]};
  } else {
    return {pose[0], pose[1], pose[2]};
  }
}

inline Vec3<double> toVec3(const Eigen::Vector3d& b) { return {b.x(), b.y(), b.z()}; }

// R b, for a point b in doubles or in the rotation's scalar.
template <typename T, typename G>
Vec3<T> rotate(const Mat3<T>& R, const Vec3<G>& b) {
  return {R[0] * b[0] + R[1] * b[1] + R[2] * b[2], R[3] * b[0] + R[4] * b[1] + R[5] * b[2],
          R[6] * b[0] + R[7] * b[1] + R[8] * b[2]};
}
template <typename T>
Vec3<T> rotate(const Mat3<T>& R, const Eigen::Vector3d& b) {
  return rotate(R, toVec3(b));
}

}  // namespace cdpr
