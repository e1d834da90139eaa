// The parameters of the model that an uncertainty box can vary, templated on the scalar: doubles
// at a point, intervals over a box (certify/IntervalSystem.hpp). Per cable its rest length and
// modulus; for the platform a load beyond the robot's own (a change of its mass, an external
// wrench), which enters the equilibrium alone; and the robot's geometry as offsets from its own:
// where each cable is mounted, its weight, the platform's centre of mass.
#pragma once

#include <algorithm>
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

// Which parts of the robot's geometry a parameter vector varies, and where each lies in its
// geometry offsets: the sections present, in this order, winch points A_i (3 per cable, world
// frame), attachments b_i (3 per cable, platform frame), linear densities mu_i (1 per cable),
// the centre of mass g (3, platform frame). A box varying the centre of mass alone carries 3
// offsets, not one per cable and kind.
struct GeometryLayout {
  int cables = 0;
  bool winches = false, attachments = false, densities = false, centerOfMass = false;

  int size() const { return centerOfMassStart() + (centerOfMass ? 3 : 0); }
  bool operator==(const GeometryLayout& o) const {
    return cables == o.cables && winches == o.winches && attachments == o.attachments &&
           densities == o.densities && centerOfMass == o.centerOfMass;
  }
  // The entry of each item in the offsets, -1 when its section is absent; k: 0 x, 1 y, 2 z.
  int winch(int cable, int k) const { return winches ? 3 * cable + k : -1; }
  int attachment(int cable, int k) const {
    return attachments ? attachmentStart() + 3 * cable + k : -1;
  }
  int density(int cable) const { return densities ? densityStart() + cable : -1; }
  int centerOfMassEntry(int k) const { return centerOfMass ? centerOfMassStart() + k : -1; }
  // The layout of both: every section either has.
  GeometryLayout merged(const GeometryLayout& o) const {
    return {std::max(cables, o.cables), winches || o.winches, attachments || o.attachments,
            densities || o.densities, centerOfMass || o.centerOfMass};
  }

 private:
  int attachmentStart() const { return winches ? 3 * cables : 0; }
  int densityStart() const { return attachmentStart() + (attachments ? 3 * cables : 0); }
  int centerOfMassStart() const { return densityStart() + (densities ? cables : 0); }
};

template <typename S>
struct CableParametersOf {
  std::vector<S> L0;  // unstretched lengths [m]
  std::vector<S> E;   // Young moduli [Pa]
  // Empty (no load beyond the robot's), or kLoadMass plus dof entries: the platform's mass minus
  // the robot's [kg] (its weight acts at G), then an external wrench at G beyond the robot's,
  // world frame, in the component order of CableTerms::wrench [N], [N m].
  std::vector<S> load;
  // Offsets from the robot's own geometry [m], [kg/m], in the layout's order (empty when the
  // layout has no section: the robot as it is). A planar robot's y offsets stay zero.
  std::vector<S> geometry;
  GeometryLayout layout;
};
using CableParameters = CableParametersOf<double>;

// The entry of an item of p's geometry, or -1; its offset, zero when p does not vary it.
template <typename S>
S geometryOffset(const CableParametersOf<S>& p, int entry) {
  return entry < 0 ? S(0.0) : p.geometry[static_cast<std::size_t>(entry)];
}

// p in the layout given (a merge of its own): its offsets where it has them, zero elsewhere.
template <typename S>
CableParametersOf<S> inLayout(CableParametersOf<S> p, const GeometryLayout& layout) {
  if (p.layout == layout) return p;
  std::vector<S> g(static_cast<std::size_t>(layout.size()), S(0.0));
  const GeometryLayout& from = p.layout;
  auto move = [&](int a, int b) {
    if (a >= 0) g[static_cast<std::size_t>(b)] = p.geometry[static_cast<std::size_t>(a)];
  };
  for (int i = 0; i < layout.cables; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (layout.winches) move(from.winch(i, k), layout.winch(i, k));
      if (layout.attachments) move(from.attachment(i, k), layout.attachment(i, k));
    }
    if (layout.densities) move(from.density(i), layout.density(i));
  }
  for (int k = 0; k < 3 && layout.centerOfMass; ++k)
    move(from.centerOfMassEntry(k), layout.centerOfMassEntry(k));
  p.geometry = std::move(g);
  p.layout = layout;
  return p;
}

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
// The H_p column of a geometry entry (GeometryLayout) of p, -1 for an absent one.
template <typename S>
int geometryColumn(const CableParametersOf<S>& p, int entry) {
  return entry < 0 ? -1 : static_cast<int>(2 * p.L0.size() + p.load.size()) + entry;
}
// The H_p column of cable i's linear density, -1 when p does not vary it.
template <typename S>
int densityColumn(const CableParametersOf<S>& p, int i) {
  return geometryColumn(p, p.layout.density(i));
}

}  // namespace cdpr
