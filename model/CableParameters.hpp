// The parameters of the model that an uncertainty box can vary, templated on the scalar: doubles
// at a point, intervals over a box (certify/IntervalSystem.hpp). Per cable its rest length and
// modulus; for the platform a load beyond the robot's own (a change of its mass, an external
// wrench), which enters the equilibrium alone.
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
};
using CableParameters = CableParametersOf<double>;

// The columns of H_p at p: L0 and E of every cable, then the load's when p has one.
template <typename S>
int parameterColumns(const CableParametersOf<S>& p) {
  return static_cast<int>(2 * p.L0.size() + p.load.size());
}

// The load as the model's assembly takes it: null when there is none.
template <typename S>
const S* loadOf(const CableParametersOf<S>& p) {
  return p.load.empty() ? nullptr : p.load.data();
}

// The kinds, in the column order of H_p (SquareSystem::linearize): L0_1..L0_n, then E_1..E_n,
// then (when the parameters have one) the load: the mass change, then the wrench's components.
enum class CableParameter { L0, E };
constexpr int parameterColumn(CableParameter kind, int cable, int cables) {
  return (kind == CableParameter::L0 ? 0 : cables) + cable;
}
constexpr int kLoadMass = 1;  // load entries before the wrench's
constexpr int loadColumn(int entry, int cables) { return 2 * cables + entry; }

}  // namespace cdpr
