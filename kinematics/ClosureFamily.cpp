#include "kinematics/ClosureFamily.hpp"

#include <Eigen/LU>
#include <atomic>

#include "model/InverseKinematicsAssembly.hpp"
#include "model/InverseKinematicsSystem.hpp"

namespace cdpr {

namespace {
constexpr std::size_t kMembersKept = 256;
std::atomic<std::uint64_t> families{0};
}  // namespace

ClosureFamily::ClosureFamily(Robot robot, NominalSolution start,
                             std::vector<ClosureCondition> closure, std::vector<int> varying)
    : robot_(std::move(robot)),
      start_(std::move(start)),
      closure_(std::move(closure)),
      varying_(std::move(varying)),
      serial_(++families) {}

NominalSolution ClosureFamily::at(const std::vector<double>& values) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto found = reached_.find(values); found != reached_.end()) return found->second;
  }
  NominalSolution member = start_;
  std::vector<ClosureCondition> closure = closure_;
  for (int k = 0; k < size(); ++k) {
    const int e = entry(k);
    if (values[k] == closure[e].value) continue;
    member = continueClosure(robot_, member, closure, e, values[k]);
    closure[e].value = values[k];
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  if (reached_.size() >= kMembersKept) reached_.clear();
  reached_.emplace(values, member);
  return member;
}

Eigen::MatrixXd ClosureFamily::slope(const NominalSolution& member) const {
  const int n = robot_.cableCount();
  const Scaling& scaling = member.scaling;
  const InverseKinematicsSystem ik(robot_, member.configuration.pose, closure_, member.parameters.E,
                                   scaling);
  Eigen::VectorXd v(3 * n), H;
  for (int i = 0; i < n; ++i) {
    v[2 * i] = member.configuration.forces(i, 0) / scaling.force;
    v[2 * i + 1] = member.configuration.forces(i, 1) / scaling.force;
    v[2 * n + i] = member.parameters.L0[i] / scaling.length;
  }
  Eigen::MatrixXd J;
  ik.linearize(v, H, J);
  // Closure row r reads (q(v) - c) / scale: dG/dc is -1 / scale there.
  Eigen::MatrixXd dG(3 * n, size());
  dG.setZero();
  for (int k = 0; k < size(); ++k) {
    const ClosureKind kind = closure_[static_cast<std::size_t>(entry(k))].kind;
    dG(3 * n - static_cast<int>(closure_.size()) + entry(k), k) = 1.0 / closureScale(kind, scaling);
  }
  const Eigen::MatrixXd dv = J.partialPivLu().solve(dG);
  return dv.bottomRows(n) * scaling.length;
}

}  // namespace cdpr
