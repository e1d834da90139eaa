// The IK family of a redundant robot at one pose (the paper's section VI): every inverse
// kinematics solution at the pose whose varying closure entries take values in their ranges.
// Each member is reached from one start solution by continuation in the closure values, one
// entry after the other (continueClosure), never by a cold start. The pose is the same for all
// of them; their rest lengths are the nominal states a region over the family stands for.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <mutex>
#include <vector>

#include "kinematics/InverseKinematics.hpp"

namespace cdpr {

class ClosureFamily {
 public:
  // start: the IK solution at `closure`, whose values are where the family starts; varying: the
  // closure entries (0-based, in the case's order) whose values the family varies.
  ClosureFamily(Robot robot, NominalSolution start, std::vector<ClosureCondition> closure,
                std::vector<int> varying);

  // The number of varying entries, and the closure entry of the k-th.
  int size() const { return static_cast<int>(varying_.size()); }
  int entry(int k) const { return varying_[static_cast<std::size_t>(k)]; }
  const std::vector<ClosureCondition>& closure() const { return closure_; }
  const NominalSolution& start() const { return start_; }
  const Robot& robot() const { return robot_; }
  // A number no other family of this process has: what caches of its enclosures are keyed by.
  std::uint64_t serial() const { return serial_; }

  // The IK system's row of varying entry k (its closure equation), and the scale that row is
  // divided by (InverseKinematicsAssembly.hpp's closureScale).
  int closureRow(int k) const;
  double closureRowScale(int k, const Scaling& scaling) const;

  // The member whose k-th varying entry has the value values[k] ([m] for L0, [N] otherwise).
  // Throws ModelError when the family ends before (a cable goes slack on the way).
  NominalSolution at(const std::vector<double>& values) const;
  // d L0_i / d values[k] at a member, cables x size() [m per closure unit], from the IK
  // system's Jacobian (the implicit function theorem: J dv/dc = -dG/dc).
  Eigen::MatrixXd slope(const NominalSolution& member) const;

 private:
  Robot robot_;
  NominalSolution start_;
  std::vector<ClosureCondition> closure_;
  std::vector<int> varying_;
  std::uint64_t serial_;
  // Members already reached, by their values: a box's vertices and a search's repeated points
  // ask for the same members many times. Bounded; guarded, since backends run on threads.
  mutable std::mutex mutex_;
  mutable std::map<std::vector<double>, NominalSolution> reached_;
};

}  // namespace cdpr
