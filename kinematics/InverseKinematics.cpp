#include "kinematics/InverseKinematics.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <sstream>

#include "kinematics/DirectKinematics.hpp"
#include "model/CableTerms.hpp"
#include "model/InverseKinematicsSystem.hpp"
#include "model/ModelError.hpp"

namespace cdpr {
namespace {

// A straight, inextensible cable: its chord, what one newton of tension along it gives, and the
// half of its weight that the platform carries.
struct StraightCable {
  double length;               // chord |B - A| [m]
  double horizontal;           // horizontal part of the chord [m]
  double vertical;             // B_z - A_z [m]
  Eigen::VectorXd unitWrench;  // wrench on the platform per newton of tension
  Eigen::VectorXd halfWeight;  // wrench on the platform of w L / 2 hanging at B
};

template <int Dof>
std::vector<StraightCable> straightCables(const Robot& robot, const Eigen::VectorXd& pose) {
  std::vector<StraightCable> cables;
  const auto placement = placePlatform<Dof>(robot, pose.data());
  const Vec3<double>& P = placement.P;
  for (int i = 0; i < robot.cableCount(); ++i) {
    const Vec3<double> rb = rotate(placement.R, robot.attachments[i]);
    const Eigen::Vector3d d =
        Eigen::Vector3d(P[0] + rb[0], P[1] + rb[1], P[2] + rb[2]) - robot.winches[i];
    StraightCable c;
    c.length = d.norm();
    c.horizontal = std::hypot(d.x(), d.y());
    c.vertical = d.z();
    if (!(c.horizontal > kVerticalCableTolerance)) throwVerticalCable(i);
    // A unit tension pulls B towards A.
    const Eigen::Vector3d u = -d / c.length;
    const auto unit = wrenchAtAttachment<Dof>(placement, rb, Vec3<double>{u.x(), u.y(), u.z()});
    const auto half = wrenchAtAttachment<Dof>(
        placement, rb, Vec3<double>{0, 0, -0.5 * robot.weightPerLength(i) * c.length});
    c.unitWrench = Eigen::Map<const Eigen::VectorXd>(unit.data(), Dof);
    c.halfWeight = Eigen::Map<const Eigen::VectorXd>(half.data(), Dof);
    cables.push_back(c);
  }
  return cables;
}

std::vector<StraightCable> straightCables(const Robot& robot, const Eigen::VectorXd& pose) {
  return robot.dof() == 3 ? straightCables<3>(robot, pose) : straightCables<6>(robot, pose);
}

Eigen::VectorXd appliedWrenchVector(const Robot& robot) {
  if (robot.dof() == 3) {
    const auto w = appliedWrench<3>(robot);
    return Eigen::Map<const Eigen::VectorXd>(w.data(), 3);
  }
  const auto w = appliedWrench<6>(robot);
  return Eigen::Map<const Eigen::VectorXd>(w.data(), 6);
}

std::string cableName(int i) { return "cable " + std::to_string(i + 1); }

// Tensions of the rigid model: equilibrium plus the closure, both linear in the tensions. Each
// cable's weight hangs half on the platform, as in the sagging model.
Eigen::VectorXd rigidTensions(const Robot& robot, const std::vector<StraightCable>& cables,
                              const std::vector<ClosureCondition>& closure) {
  const int n = robot.cableCount(), dof = robot.dof();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs(n);
  rhs.head(dof) = -appliedWrenchVector(robot);
  for (int i = 0; i < n; ++i) {
    M.block(0, i, dof, 1) = cables[i].unitWrench;
    rhs.head(dof) -= cables[i].halfWeight;
  }
  for (std::size_t c = 0; c < closure.size(); ++c) {
    const auto& cond = closure[c];
    const auto& cable = cables[cond.cable];
    const int r = dof + static_cast<int>(c);
    const double w = robot.weightPerLength(cond.cable);
    switch (cond.kind) {
      case ClosureKind::Fx:
        M(r, cond.cable) = cable.horizontal / cable.length;
        rhs[r] = cond.value;
        break;
      case ClosureKind::Fz:  // the cable's weight is shared equally by both ends
        M(r, cond.cable) = cable.vertical / cable.length;
        rhs[r] = cond.value - 0.5 * w * cable.length;
        break;
      case ClosureKind::TensionA:
      case ClosureKind::TensionB:
        M(r, cond.cable) = 1.0;
        rhs[r] = cond.value;
        break;
      case ClosureKind::L0: {
        const double EA = robot.cables[cond.cable].stiffness();
        if (!std::isfinite(EA))
          throw ModelError("an L0 closure on " + cableName(cond.cable) + " needs a finite E");
        M(r, cond.cable) = 1.0;
        rhs[r] = EA * (cable.length / cond.value - 1.0);
        break;
      }
    }
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  if (!lu.isInvertible())
    throw ModelError("the closure does not determine the cable tensions at this pose");
  return lu.solve(rhs);
}

void requirePositive(const Eigen::VectorXd& t) {
  for (int i = 0; i < t.size(); ++i)
    if (!(t[i] > 0)) {
      std::ostringstream s;
      s << "at this pose the closure needs a non-positive tension in " << cableName(i)
        << " (rigid model: " << t[i] << " N): cables only pull";
      throw ModelError(s.str());
    }
}

std::vector<double> moduli(const Robot& robot) {
  std::vector<double> E;
  for (const auto& c : robot.cables) E.push_back(c.youngModulus);
  return E;
}

Scaling scalingFor(const Robot& robot, const Eigen::VectorXd& tensions) {
  return {robot.characteristicLength(), tensions.mean()};
}

}  // namespace

NominalSolution solveInverseKinematics(const Robot& robot, const Eigen::VectorXd& pose,
                                       const std::vector<ClosureCondition>& closure) {
  const int n = robot.cableCount();
  if (static_cast<int>(closure.size()) != robot.redundancy())
    throw ModelError("the closure has " + std::to_string(closure.size()) +
                     " conditions; the robot's redundancy is " +
                     std::to_string(robot.redundancy()));
  const auto cables = straightCables(robot, pose);
  const Eigen::VectorXd t = rigidTensions(robot, cables, closure);
  requirePositive(t);

  NominalSolution sol;
  sol.scaling = scalingFor(robot, t);
  const InverseKinematicsSystem ik(robot, pose, closure, moduli(robot), sol.scaling);
  Eigen::VectorXd v(3 * n);
  for (int i = 0; i < n; ++i) {
    const auto& c = cables[i];
    const double EA = robot.cables[i].stiffness();
    const double L0 = c.length / (1.0 + t[i] / EA);  // elastic stretch of a straight cable
    v[2 * i] = t[i] * c.horizontal / c.length / sol.scaling.force;
    v[2 * i + 1] =
        (t[i] * c.vertical / c.length + 0.5 * robot.weightPerLength(i) * L0) / sol.scaling.force;
    v[2 * n + i] = L0 / sol.scaling.length;
  }
  for (const auto& cond : closure)
    if (cond.kind == ClosureKind::L0) v[2 * n + cond.cable] = cond.value / sol.scaling.length;

  const NewtonSystem newton{
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& H) { ik.residual(x, H); },
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& H, Eigen::MatrixXd& J) {
        ik.linearize(x, H, J);
      },
      ik.positiveVariables()};
  const Eigen::VectorXd start = v;
  sol.report = dampedNewton(newton, v);
  if (!sol.report.converged) {
    // The usual cause: a cable whose horizontal force the iterations drove towards 0 (the pose
    // and closure leave it slack, or hanging on its own weight). Name the one that lost most of
    // its rigid-cable start.
    int weakest = 0;
    for (int i = 1; i < n; ++i)
      if (v[2 * i] / start[2 * i] < v[2 * weakest] / start[2 * weakest]) weakest = i;
    throw ModelError("inverse kinematics failed: " + sol.report.message + "; cable " +
                     std::to_string(weakest + 1) + "'s horizontal force went down to " +
                     messageNumber(v[2 * weakest] * sol.scaling.force) +
                     " N: it may be slack at this pose with this closure");
  }

  sol.configuration.pose = pose;
  sol.configuration.forces.resize(n, 2);
  sol.parameters.E = moduli(robot);
  sol.parameters.L0.resize(n);
  setFromUnknowns(sol, v);
  return sol;
}

Eigen::VectorXd inverseKinematicsUnknowns(const NominalSolution& s) {
  const int n = static_cast<int>(s.parameters.L0.size());
  Eigen::VectorXd v(3 * n);
  for (int i = 0; i < n; ++i) {
    v[2 * i] = s.configuration.forces(i, 0) / s.scaling.force;
    v[2 * i + 1] = s.configuration.forces(i, 1) / s.scaling.force;
    v[2 * n + i] = s.parameters.L0[i] / s.scaling.length;
  }
  return v;
}

void setFromUnknowns(NominalSolution& s, const Eigen::VectorXd& v) {
  const int n = static_cast<int>(s.parameters.L0.size());
  for (int i = 0; i < n; ++i) {
    s.configuration.forces(i, 0) = v[2 * i] * s.scaling.force;
    s.configuration.forces(i, 1) = v[2 * i + 1] * s.scaling.force;
    s.parameters.L0[i] = v[2 * n + i] * s.scaling.length;
  }
}

namespace {

// The IK along the segment t in [0, 1] from (from's pose, closure) to (pose, closure with its
// values at `to`), by continuation in t: steps from the whole way, halved down to kSmallestStep
// of it; a step whose Newton fails, or that changes a rest length by more than kJump of it (a
// jump to another solution), is halved. Returns the t reached and the unknowns there.
struct SegmentEnd {
  double t = 0;
  Eigen::VectorXd v;
  NewtonReport report;
};

SegmentEnd followSegment(const Robot& robot, const NominalSolution& from,
                         const std::vector<ClosureCondition>& closure, const Eigen::VectorXd& pose,
                         const std::vector<ClosureCondition>& to) {
  constexpr double kSmallestStep = 1.0 / (1 << 20);
  constexpr double kJump = 0.1;
  const int n = robot.cableCount();
  const Scaling& scaling = from.scaling;
  SegmentEnd end;
  end.v = inverseKinematicsUnknowns(from);
  double step = 1;
  while (end.t < 1 && step >= kSmallestStep) {
    const double next = std::min(1.0, end.t + step);
    std::vector<ClosureCondition> at = closure;
    for (std::size_t e = 0; e < at.size(); ++e)
      at[e].value =
          next == 1 ? to[e].value : closure[e].value + next * (to[e].value - closure[e].value);
    const Eigen::VectorXd p =
        next == 1
            ? pose
            : Eigen::VectorXd(from.configuration.pose + next * (pose - from.configuration.pose));
    const InverseKinematicsSystem ik(robot, p, at, from.parameters.E, scaling);
    const NewtonSystem newton{
        [&](const Eigen::VectorXd& x, Eigen::VectorXd& H) { ik.residual(x, H); },
        [&](const Eigen::VectorXd& x, Eigen::VectorXd& H, Eigen::MatrixXd& J) {
          ik.linearize(x, H, J);
        },
        ik.positiveVariables()};
    Eigen::VectorXd trial = end.v;
    end.report = dampedNewton(newton, trial);
    const double change =
        ((trial.tail(n) - end.v.tail(n)).array() / end.v.tail(n).array()).abs().maxCoeff();
    if (!end.report.converged || !(change <= kJump)) {
      if (end.report.converged) end.report.message = "a step jumped to another solution";
      step *= 0.5;
      continue;
    }
    end.v = trial;
    end.t = next;
    step *= 2;
  }
  return end;
}

NominalSolution solutionAt(const NominalSolution& from, const Eigen::VectorXd& pose,
                           const SegmentEnd& end) {
  NominalSolution sol = from;
  sol.report = end.report;
  sol.configuration.pose = pose;
  setFromUnknowns(sol, end.v);
  return sol;
}

}  // namespace

NominalSolution continueClosure(const Robot& robot, const NominalSolution& from,
                                std::vector<ClosureCondition> closure, int entry, double to) {
  std::vector<ClosureCondition> target = closure;
  target.at(static_cast<std::size_t>(entry)).value = to;
  const SegmentEnd end = followSegment(robot, from, closure, from.configuration.pose, target);
  if (end.t < 1) {
    const double at = closure[entry].value + end.t * (to - closure[entry].value);
    throw ModelError(std::string("the IK family at this pose ends near ") +
                     closureKey(closure[entry].kind) + " = " + messageNumber(at) + " of cable " +
                     std::to_string(closure[entry].cable + 1) + ": " + end.report.message);
  }
  return solutionAt(from, from.configuration.pose, end);
}

NominalSolution continuePose(const Robot& robot, const NominalSolution& from,
                             const std::vector<ClosureCondition>& closure,
                             const Eigen::VectorXd& pose) {
  const SegmentEnd end = followSegment(robot, from, closure, pose, closure);
  if (end.t < 1)
    throw ModelError("the IK does not reach the pose from its neighbour (stopped at " +
                     messageNumber(100 * end.t) + " % of the way): " + end.report.message);
  return solutionAt(from, pose, end);
}

NominalSolution solveWithGivenLengths(const Robot& robot, const Eigen::VectorXd& pose,
                                      const std::vector<double>& L0) {
  const int n = robot.cableCount();
  const auto cables = straightCables(robot, pose);
  // Rigid start: the tension distribution of least norm that balances the applied wrench.
  Eigen::MatrixXd W(robot.dof(), n);
  Eigen::VectorXd load = -appliedWrenchVector(robot);
  for (int i = 0; i < n; ++i) {
    W.col(i) = cables[i].unitWrench;
    load -= cables[i].halfWeight;
  }
  Eigen::VectorXd t = W.completeOrthogonalDecomposition().solve(load);
  for (int i = 0; i < n; ++i) t[i] = std::max(t[i], 1e-3 * t.cwiseAbs().maxCoeff());

  NominalSolution sol;
  sol.scaling = scalingFor(robot, t);
  sol.parameters.L0 = L0;
  sol.parameters.E = moduli(robot);
  Configuration start;
  start.pose = pose;
  start.forces.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    start.forces(i, 0) = t[i] * cables[i].horizontal / cables[i].length;
    start.forces(i, 1) =
        t[i] * cables[i].vertical / cables[i].length + 0.5 * robot.weightPerLength(i) * L0[i];
  }
  const SquareSystem system(robot, sol.scaling);
  Eigen::VectorXd u = system.toScaled(start);
  sol.report = dampedNewton(newtonSystem(system, sol.parameters), u);
  if (!sol.report.converged)
    throw ModelError("direct kinematics at the given lengths failed: " + sol.report.message);
  sol.configuration = system.fromScaled(u);
  return sol;
}

}  // namespace cdpr
