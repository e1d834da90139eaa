// The parameters of the model that an uncertainty box can vary, templated on the scalar: doubles
// at a point, intervals over a box (certify/IntervalSystem.hpp). Per cable its rest length and
// modulus; for the platform a load beyond the robot's own (a change of its mass, an external
// wrench), which enters the equilibrium alone; and the robot's geometry as offsets from its own:
// where each cable is mounted, its weight, the platform's centre of mass.
#pragma once

#include <string>
#include <vector>

#include "model/ModelError.hpp"

namespace cdpr {

// The Young moduli the model accepts [Pa]: from soft elastomers (nitrile ~5e6) to beyond any
// cable fibre (steel 2e11, carbon ~1e12), with margins of 1e3 on each side. Outside it a modulus
// is an input error: 1e300 Pa or 1e-300 Pa reaches infinities deep in the model, which then
// fail with a reason that has nothing to do with the input.
constexpr double kSmallestModulus = 1e3;
constexpr double kLargestModulus = 1e13;
inline bool acceptedModulus(double E) { return E >= kSmallestModulus && E <= kLargestModulus; }
// The problem with a modulus outside that range, for a message.
inline std::string modulusProblem(double E) {
  return "E = " + messageNumber(E) + " Pa is outside the moduli the model accepts (" +
         messageNumber(kSmallestModulus) + " to " + messageNumber(kLargestModulus) + " Pa)";
}

template <typename S>
struct CableParametersOf {
  std::vector<S> L0;  // unstretched lengths [m]
  std::vector<S> E;   // Young moduli [Pa]
  // Empty (no load beyond the robot's), or kLoadMass plus dof entries: the platform's mass minus
  // the robot's [kg] (its weight acts at G), then an external wrench at G beyond the robot's,
  // world frame, in the component order of CableTerms::wrench [N], [N m].
  std::vector<S> load;
  // Empty (the robot's own geometry), or offsets from the robot's values: per cable
  // kMountingEntries (its winch point A_i, world frame [m]; its attachment b_i, platform frame
  // [m]; its linear density mu_i [kg/m]), then the platform's centre of mass g (platform frame,
  // [m]). A planar robot's y offsets stay zero.
  std::vector<S> geometry;
};
using CableParameters = CableParametersOf<double>;

// The geometry's layout: per cable A_i (3), b_i (3), mu_i, then g (3).
constexpr int kMountingEntries = 7;
constexpr int winchEntry(int cable, int k) { return kMountingEntries * cable + k; }
constexpr int attachmentEntry(int cable, int k) { return kMountingEntries * cable + 3 + k; }
constexpr int densityEntry(int cable) { return kMountingEntries * cable + 6; }
constexpr int centerOfMassEntry(int k, int cables) { return kMountingEntries * cables + k; }
constexpr int geometrySize(int cables) { return kMountingEntries * cables + 3; }

// The parameters beyond L0 and E, all offsets from the robot's own values (zero is the robot as
// it is) and all taken as they are (no change of coordinates): the load's entries, then the
// geometry's. Their H_p columns follow L0's and E's in this order.
template <typename S>
int offsetCount(const CableParametersOf<S>& p) {
  return static_cast<int>(p.load.size() + p.geometry.size());
}
template <typename S>
const S& offsetAt(const CableParametersOf<S>& p, int k) {
  const int m = static_cast<int>(p.load.size());
  return k < m ? p.load[k] : p.geometry[k - m];
}
template <typename S>
S& offsetAt(CableParametersOf<S>& p, int k) {
  const int m = static_cast<int>(p.load.size());
  return k < m ? p.load[k] : p.geometry[k - m];
}

// The columns of H_p at p: L0 and E of every cable, then the offsets p has.
template <typename S>
int parameterColumns(const CableParametersOf<S>& p) {
  return static_cast<int>(2 * p.L0.size()) + offsetCount(p);
}

// The load as the model's assembly takes it: null when there is none.
template <typename S>
const S* loadOf(const CableParametersOf<S>& p) {
  return p.load.empty() ? nullptr : p.load.data();
}

// The kinds, in the column order of H_p (SquareSystem::linearize): L0_1..L0_n, then E_1..E_n,
// then (when the parameters have one) the load: the mass change, then the wrench's components;
// then (when they have one) the geometry, in its layout.
enum class CableParameter { L0, E };
constexpr int parameterColumn(CableParameter kind, int cable, int cables) {
  return (kind == CableParameter::L0 ? 0 : cables) + cable;
}
constexpr int kLoadMass = 1;  // load entries before the wrench's
constexpr int loadColumn(int entry, int cables) { return 2 * cables + entry; }
// loadSize: the parameters' load entries (0 when they have none).
constexpr int geometryColumn(int entry, int cables, int loadSize) {
  return 2 * cables + loadSize + entry;
}
// The H_p column of cable i's linear density, -1 when p does not vary the geometry.
template <typename S>
int densityColumn(const CableParametersOf<S>& p, int i) {
  if (p.geometry.empty()) return -1;
  const int n = static_cast<int>(p.L0.size());
  return geometryColumn(densityEntry(i), n, static_cast<int>(p.load.size()));
}

}  // namespace cdpr
