#include "model/Closure.hpp"

namespace cdpr {

namespace {
struct Entry {
  ClosureKind kind;
  const char* key;
};
constexpr Entry kEntries[] = {{ClosureKind::L0, "L0"},
                              {ClosureKind::Fx, "Fx"},
                              {ClosureKind::Fz, "Fz"},
                              {ClosureKind::TensionA, "tension_A"},
                              {ClosureKind::TensionB, "tension_B"}};
}  // namespace

const char* closureKey(ClosureKind kind) {
  for (const auto& e : kEntries)
    if (e.kind == kind) return e.key;
  return "?";
}

bool parseClosureKey(const std::string& key, ClosureKind& kind) {
  for (const auto& e : kEntries)
    if (key == e.key) {
      kind = e.kind;
      return true;
    }
  return false;
}

}  // namespace cdpr
