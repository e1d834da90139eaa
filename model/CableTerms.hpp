// What one cable contributes to the square system: its two Irvine equations and the wrench it
// applies to the platform. Every cable's terms depend only on the pose and on that cable's own
// forces and parameters, which is what makes derivatives cheap (one small dual per cable).
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "model/CableParameters.hpp"
#include "model/IrvineCable.hpp"
#include "model/ModelError.hpp"
#include "model/Pose.hpp"
#include "model/Robot.hpp"

namespace cdpr {

// Wrench components of a robot with Dof degrees of freedom, world frame, moments about G:
// planar (f_x, f_z, m_y), spatial (f_x, f_y, f_z, m_x, m_y, m_z).
template <int Dof>
constexpr int kForceComponents = Dof == 3 ? 2 : 3;

template <int Dof, typename T>
struct CableTerms {
  T residualX;                // x_r(F) - horizontal distance A->B [m]
  T residualZ;                // z_r(F) - (B_z - A_z) [m]
  std::array<T, Dof> wrench;  // wrench of the cable on the platform [N], [N m]
};

// Cable i below the limit of this horizontal distance [m] is vertical: its plane is undefined.
constexpr double kVerticalCableTolerance = 1e-12;

[[noreturn]] inline void throwVerticalCable(int i) {
  throw ModelError("cable " + std::to_string(i + 1) +
                   " is vertical: its plane, and so its horizontal force, is undefined");
}

// What every cable needs of the pose, computed once for all cables.
template <typename T>
struct PlatformPlacement {
  Mat3<T> R;   // platform rotation
  Vec3<T> P;   // platform origin, world frame [m]
  Vec3<T> rg;  // R g_m: the centre of mass relative to P, world frame [m]
};

// G: the scalar of the centre of mass g (platform frame [m]): double for the robot's own, the
// model's scalar when an uncertainty box varies it.
template <int Dof, typename T, typename G>
PlatformPlacement<T> placePlatform(const T* pose, const Vec3<G>& g) {
  PlatformPlacement<T> x;
  x.R = platformRotation<Dof>(pose);
  x.P = platformPosition<Dof>(pose);
  x.rg = rotate(x.R, g);
  return x;
}

template <int Dof, typename T>
PlatformPlacement<T> placePlatform(const Robot& robot, const T* pose) {
  return placePlatform<Dof>(pose, toVec3(robot.centerOfMass));
}

// Where cable i is mounted: its winch point A_i (world frame) and its attachment b_i (platform
// frame) [m], and its weight per metre w_i [N/m]. G as for placePlatform.
template <typename G>
struct CableMounting {
  Vec3<G> A, b;
  G w;
};

inline CableMounting<double> robotMounting(const Robot& robot, int i) {
  return {toVec3(robot.winches[i]), toVec3(robot.attachments[i]), robot.weightPerLength(i)};
}

// The same values in a scalar T of the model (constants: no derivatives).
template <typename T, typename G>
Vec3<T> asScalar(const Vec3<G>& a) {
  return {T(a[0]), T(a[1]), T(a[2])};
}
template <typename T, typename G>
CableMounting<T> asScalar(const CableMounting<G>& m) {
  return {asScalar<T>(m.A), asScalar<T>(m.b), T(m.w)};
}

// Cable i's weight per metre at parameters p [N/m].
template <typename S>
S weightPerLength(const Robot& robot, int i, const CableParametersOf<S>& p) {
  const int entry = p.layout.density(i);
  if (entry < 0) return S(robot.weightPerLength(i));
  return (robot.cables[i].linearDensity + p.geometry[static_cast<std::size_t>(entry)]) *
         robot.gravity;
}

// The mounting and the centre of mass at parameters p (the robot's own plus p's offsets).
template <typename S>
CableMounting<S> mountingWith(const Robot& robot, int i, const CableParametersOf<S>& p) {
  CableMounting<S> m;
  for (int k = 0; k < 3; ++k) {
    m.A[k] = robot.winches[i][k] + geometryOffset(p, p.layout.winch(i, k));
    m.b[k] = robot.attachments[i][k] + geometryOffset(p, p.layout.attachment(i, k));
  }
  m.w = weightPerLength(robot, i, p);
  return m;
}
template <typename S>
Vec3<S> centerOfMassWith(const Robot& robot, const CableParametersOf<S>& p) {
  Vec3<S> g;
  for (int k = 0; k < 3; ++k)
    g[k] = robot.centerOfMass[k] + geometryOffset(p, p.layout.centerOfMassEntry(k));
  return g;
}

// The wrench about G of a force f [N] applied at the attachment point whose offset from P is
// rb = R b_i (world frame), in the component order of CableTerms::wrench.
template <int Dof, typename T>
std::array<T, Dof> wrenchAtAttachment(const PlatformPlacement<T>& placement, const Vec3<T>& rb,
                                      const Vec3<T>& f) {
  const Vec3<T>& rg = placement.rg;
  const Vec3<T> r{rb[0] - rg[0], rb[1] - rg[1], rb[2] - rg[2]};  // B - G
  if constexpr (Dof == 3) {
    return {f[0], f[2], r[2] * f[0] - r[0] * f[2]};
  } else {
    return {f[0],
            f[1],
            f[2],
            r[1] * f[2] - r[2] * f[1],
            r[2] * f[0] - r[0] * f[2],
            r[0] * f[1] - r[1] * f[0]};
  }
}

// Cable i's chord in its vertical plane: the attachment B_i's offset from the winch A_i, the
// horizontal distance between them and the rise dz [m], and R b_i, B_i's offset from P.
template <typename T>
struct CableChord {
  Vec3<T> rb;
  T dx, dy, dz, horizontal;
};
template <int Dof, typename T, typename G>
CableChord<T> cableChord(const CableMounting<G>& mounting, int i,
                         const PlatformPlacement<T>& placement) {
  using std::sqrt;
  const Vec3<T>& P = placement.P;
  CableChord<T> c;
  c.rb = rotate(placement.R, mounting.b);
  const Vec3<G>& A = mounting.A;
  c.dx = P[0] + c.rb[0] - A[0];
  c.dy = P[1] + c.rb[1] - A[1];
  c.dz = P[2] + c.rb[2] - A[2];
  if constexpr (Dof == 3)
    c.horizontal = (certainlyNegative(baseScalar(c.dx)) ? -1.0 : 1.0) * c.dx;
  else
    c.horizontal = sqrt(c.dx * c.dx + c.dy * c.dy);
  if (!certainlyPositive(baseScalar(c.horizontal - kVerticalCableTolerance))) throwVerticalCable(i);
  return c;
}

// The terms of cable i around a given end point of its Irvine functions: what the geometry of the
// pose and the forces contribute (the certifier adds the Irvine part itself, in its own frame).
template <int Dof, typename T, typename G>
CableTerms<Dof, T> cableTermsAround(const CableMounting<G>& mounting, int i,
                                    const PlatformPlacement<T>& placement, const T& Fx, const T& Fz,
                                    const CableEndPoint<T>& end) {
  const CableChord<T> c = cableChord<Dof>(mounting, i, placement);
  // Horizontal unit vector e from A towards B.
  T ex, ey;
  if constexpr (Dof == 3) {
    ex = T(certainlyNegative(baseScalar(c.dx)) ? -1.0 : 1.0);
    ey = T(0.0);
  } else {
    ex = c.dx / c.horizontal;
    ey = c.dy / c.horizontal;
  }

  CableTerms<Dof, T> terms;
  terms.residualX = end.x - c.horizontal;
  terms.residualZ = end.z - c.dz;

  // Force of the cable on the platform: f = -(Fx e, Fz), at B_i.
  terms.wrench = wrenchAtAttachment<Dof>(placement, c.rb, Vec3<T>{-(Fx * ex), -(Fx * ey), -Fz});
  return terms;
}

template <int Dof, typename T>
CableTerms<Dof, T> cableTermsAround(const Robot& robot, int i,
                                    const PlatformPlacement<T>& placement, const T& Fx, const T& Fz,
                                    const CableEndPoint<T>& end) {
  return cableTermsAround<Dof, T>(robotMounting(robot, i), i, placement, Fx, Fz, end);
}

template <int Dof, typename T, typename G>
CableTerms<Dof, T> cableTerms(const CableMounting<G>& mounting, int i,
                              const PlatformPlacement<T>& placement, const T& Fx, const T& Fz,
                              const T& L0, const T& EA) {
  return cableTermsAround<Dof, T>(mounting, i, placement, Fx, Fz,
                                  cableEndPoint(Fx, Fz, L0, EA, T(mounting.w)));
}

template <int Dof, typename T>
CableTerms<Dof, T> cableTerms(const Robot& robot, int i, const PlatformPlacement<T>& placement,
                              const T& Fx, const T& Fz, const T& L0, const T& EA) {
  return cableTerms<Dof, T>(robotMounting(robot, i), i, placement, Fx, Fz, L0, EA);
}

// The component of CableTerms::wrench that is the vertical force.
template <int Dof>
constexpr int kVerticalForce = Dof == 3 ? 1 : 2;

// The wrench that does not come from the cables: weight at G and the constant external wrench,
// in the component order of CableTerms::wrench (Robot::externalWrenchComponent's).
template <int Dof>
std::array<double, Dof> appliedWrench(const Robot& robot) {
  std::array<double, Dof> w;
  for (int k = 0; k < Dof; ++k) w[k] = robot.externalWrenchComponent(k);
  w[kVerticalForce<Dof>] -= robot.mass * robot.gravity;
  return w;
}

}  // namespace cdpr
