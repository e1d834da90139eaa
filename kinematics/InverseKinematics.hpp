// Inverse kinematics (model.md section 3): the unstretched lengths and forces that hold the
// platform at a given pose, for a redundant robot completed by closure conditions.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/DampedNewton.hpp"
#include "model/Closure.hpp"
#include "model/Robot.hpp"
#include "model/SquareSystem.hpp"

namespace cdpr {

// The robot's solution at the nominal pose: every other configuration is reached from it.
struct NominalSolution {
  Configuration configuration;  // the pose asked for, and the forces at B [N]
  CableParameters parameters;   // L0 from the IK [m], E of the robot's cables [Pa]
  Scaling scaling;              // used by every system built around this solution
  NewtonReport report;
};

// A solution's unknowns in the IK system's order and scaling (InverseKinematicsSystem: forces /
// Fs, lengths / Ls), and the solution with its forces and lengths taken from such unknowns.
Eigen::VectorXd inverseKinematicsUnknowns(const NominalSolution& s);
void setFromUnknowns(NominalSolution& s, const Eigen::VectorXd& v);

// Starts from the rigid model (straight cables, the tension distribution that the closure fixes,
// elastic stretch), then solves the full elastic sagging system with every Fx_i > 0 and L0_i > 0.
// Throws ModelError when the closure is ill-posed, a tension would be negative or Newton fails.
NominalSolution solveInverseKinematics(const Robot& robot, const Eigen::VectorXd& pose,
                                       const std::vector<ClosureCondition>& closure);

// The IK family of a redundant robot at one pose (model.md section 6): the solution at the
// closure whose entry `entry` has the value `to`, reached from `from` (the solution at `closure`,
// the same pose) by continuation in that value, never by a cold start (which can land on a
// spurious solution: a cable hanging far below the platform). Each step is solved by damped
// Newton from the last solution, every Fx > 0 and L0 > 0 kept; a step whose Newton fails, or that
// changes a rest length by more than a tenth (a jump to another solution), is halved. Throws
// ModelError when the steps become too small: the family ends there (a cable goes slack).
NominalSolution continueClosure(const Robot& robot, const NominalSolution& from,
                                std::vector<ClosureCondition> closure, int entry, double to);

// The IK solution at another pose with the same closure, reached from `from` (the solution at its
// own pose and `closure`) by continuation along the straight segment between the poses, as
// continueClosure does: the neighbouring poses of a map. Throws ModelError when the steps become
// too small (the pose leaves the workspace of this branch on the way).
NominalSolution continuePose(const Robot& robot, const NominalSolution& from,
                             const std::vector<ClosureCondition>& closure,
                             const Eigen::VectorXd& pose);

// The nominal solution when the lengths are given instead (no IK): the forces come from a
// direct-kinematics solve started from the rigid model at the given pose.
NominalSolution solveWithGivenLengths(const Robot& robot, const Eigen::VectorXd& pose,
                                      const std::vector<double>& L0);

}  // namespace cdpr
