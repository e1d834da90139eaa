// The parameters of the model that an uncertainty box can vary, one entry per cable, templated
// on the scalar: doubles at a point, intervals over a box (certify/IntervalSystem.hpp).
#pragma once

#include <vector>

namespace cdpr {

template <typename S>
struct CableParametersOf {
  std::vector<S> L0;  // unstretched lengths [m]
  std::vector<S> E;   // Young moduli [Pa]
};
using CableParameters = CableParametersOf<double>;

// The kinds, in the column order of H_p (SquareSystem::linearize): L0_1..L0_n, then E_1..E_n.
enum class CableParameter { L0, E };
constexpr int parameterColumn(CableParameter kind, int cable, int cables) {
  return (kind == CableParameter::L0 ? 0 : cables) + cable;
}

}  // namespace cdpr
