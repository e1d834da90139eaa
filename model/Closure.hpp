// Closure conditions of the inverse kinematics of a redundant robot (model.md section 3): each
// fixes one quantity of one cable.
#pragma once

#include <string>
#include <vector>

#include "model/IrvineCable.hpp"

namespace cdpr {

enum class ClosureKind { L0, Fx, Fz, TensionA, TensionB };

struct ClosureCondition {
  int cable = 0;  // 0-based
  ClosureKind kind = ClosureKind::Fz;
  double value = 0;  // [m] for L0, [N] otherwise
};

// The key of the kind in case files ("L0", "Fx", "Fz", "tension_A", "tension_B").
const char* closureKey(ClosureKind kind);
// Parses a key; returns false when it names no closure kind.
bool parseClosureKey(const std::string& key, ClosureKind& kind);

// The closed quantity of one cable, templated for automatic differentiation.
template <typename T>
T closedQuantity(ClosureKind kind, const T& Fx, const T& Fz, const T& L0, const T& w) {
  switch (kind) {
    case ClosureKind::L0:
      return L0;
    case ClosureKind::Fx:
      return Fx;
    case ClosureKind::Fz:
      return Fz;
    case ClosureKind::TensionA:
      return tensionAtWinch(Fx, Fz, L0, w);
    case ClosureKind::TensionB:
      return tensionAtPlatform(Fx, Fz);
  }
  return L0;
}

}  // namespace cdpr
