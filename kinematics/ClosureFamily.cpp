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

int ClosureFamily::closureRow(int k) const {
  return 3 * robot_.cableCount() - static_cast<int>(closure_.size()) + entry(k);
}

double ClosureFamily::closureRowScale(int k, const Scaling& scaling) const {
  return closureScale(closure_[static_cast<std::size_t>(entry(k))].kind, scaling);
}

Eigen::MatrixXd ClosureFamily::slope(const NominalSolution& member) const {
  const int n = robot_.cableCount();
  const InverseKinematicsSystem ik(robot_, member.configuration.pose, closure_, member.parameters.E,
                                   member.scaling);
  Eigen::VectorXd H;
  Eigen::MatrixXd J;
  ik.linearize(inverseKinematicsUnknowns(member), H, J);
  // Closure row r reads (q(v) - c) / scale: dG/dc is -1 / scale there.
  Eigen::MatrixXd dG = Eigen::MatrixXd::Zero(3 * n, size());
  for (int k = 0; k < size(); ++k) dG(closureRow(k), k) = 1.0 / closureRowScale(k, member.scaling);
  const Eigen::MatrixXd dv = J.partialPivLu().solve(dG);
  return dv.bottomRows(n) * member.scaling.length;
}

}  // namespace cdpr
