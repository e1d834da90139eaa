#include "kinematics/Continuation.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "kinematics/DirectKinematics.hpp"
#include "kinematics/Kantorovich.hpp"

namespace cdpr {

void ContinuationStats::add(const ContinuationStats& o) {
  acceptedSteps += o.acceptedSteps;
  rejectedSteps += o.rejectedSteps;
  newtonIterations += o.newtonIterations;
  largestH = std::max(largestH, o.largestH);
}

CableParameters interpolate(const CableParameters& from, const CableParameters& to, double t) {
  CableParameters p = from;
  for (std::size_t i = 0; i < p.L0.size(); ++i) {
    p.L0[i] = t == 1.0 ? to.L0[i] : from.L0[i] + t * (to.L0[i] - from.L0[i]);
    p.E[i] = t == 1.0 ? to.E[i] : from.E[i] + t * (to.E[i] - from.E[i]);
  }
  return p;
}

namespace {

Eigen::VectorXd parameterDirection(const CableParameters& from, const CableParameters& to) {
  const int n = static_cast<int>(from.L0.size());
  Eigen::VectorXd dp(2 * n);
  for (int i = 0; i < n; ++i) {
    dp[i] = to.L0[i] - from.L0[i];
    dp[n + i] = to.E[i] - from.E[i];
  }
  return dp;
}

// The slackest cable of a scaled solution: index and scaled Fx.
std::pair<int, double> slackest(const SquareSystem& system, const Eigen::VectorXd& u) {
  int worst = 0;
  double fx = std::numeric_limits<double>::infinity();
  for (int i = 0; i < system.cableCount(); ++i)
    if (u[system.dof() + 2 * i] < fx) {
      fx = u[system.dof() + 2 * i];
      worst = i;
    }
  return {worst, fx};
}

}  // namespace

Eigen::VectorXd continueBranch(const SquareSystem& system, const Eigen::VectorXd& start,
                               const CableParameters& from, const CableParameters& to,
                               const ContinuationOptions& options, ContinuationStats* statsOut) {
  ContinuationStats stats;
  const Eigen::VectorXd dp = parameterDirection(from, to);
  Eigen::VectorXd u = start, H, u0, H0, tangent;
  Eigen::MatrixXd Hu, Hp, J0, inverse;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  double t = 0, dt = options.initialStep;
  std::string lastRejection = "no step was tried";

  auto computeTangent = [&](const CableParameters& p) {
    system.linearize(u, p, H, Hu, &Hp);
    lu.compute(Hu);
    if (!(lu.rcond() > options.newton.singularRcond))
      throw BranchLost("the Jacobian is singular on the branch at t = " + std::to_string(t));
    tangent = -lu.solve(Hp * dp);
  };
  computeTangent(from);

  while (t < 1.0) {
    dt = std::min(dt, 1.0 - t);
    if (dt < options.minimumStep) {
      const auto [cable, fx] = slackest(system, u);
      std::ostringstream s;
      s << "the continuation step fell below " << options.minimumStep << " at t = " << t
        << " (" << lastRejection << "; smallest Fx: cable " << cable + 1 << ", "
        << fx * system.scaling().force << " N)";
      throw BranchLost(s.str());
    }
    const double tNew = t + dt >= 1.0 ? 1.0 : t + dt;
    const CableParameters p = interpolate(from, to, tNew);
    u0 = u + (tNew - t) * tangent;
    auto reject = [&](const std::string& why) {
      lastRejection = why;
      ++stats.rejectedSteps;
      dt *= 0.5;
    };
    if (slackest(system, u0).second <= 0) {
      reject("the prediction makes a cable slack");
      continue;
    }
    system.linearize(u0, p, H0, J0);
    lu.compute(J0);
    if (!(lu.rcond() > options.newton.singularRcond)) {
      reject("singular Jacobian at the prediction");
      continue;
    }
    inverse = lu.inverse();
    const KantorovichTest test = kantorovichTest(
        inverse, H0, options.lipschitzSafety * system.newtonLipschitzEstimate(u0, p, inverse));
    if (!test.passed()) {
      std::ostringstream s;
      s << "Kantorovich test failed, h = " << test.h;
      reject(s.str());
      continue;
    }
    Eigen::VectorXd candidate = u0;
    const NewtonReport report = solveDirectKinematics(system, p, candidate, options.newton);
    stats.newtonIterations += report.iterations;
    if (!report.converged) {
      reject("Newton did not converge: " + report.message);
      continue;
    }
    if ((candidate - u0).lpNorm<Eigen::Infinity>() > test.existenceRadius() * (1 + 1e-6) + 1e-14) {
      reject("Newton left the Kantorovich ball");
      continue;
    }
    if (slackest(system, candidate).second <= 0) {
      const auto [cable, fx] = slackest(system, candidate);
      throw BranchLost("cable " + std::to_string(cable + 1) + " goes slack at t = " +
                       std::to_string(tNew) + " (Fx = " +
                       std::to_string(fx * system.scaling().force) + " N)");
    }
    u = candidate;
    t = tNew;
    ++stats.acceptedSteps;
    stats.largestH = std::max(stats.largestH, test.h);
    dt *= 2.0;
    if (t < 1.0) computeTangent(p);
  }
  if (statsOut) statsOut->add(stats);
  return u;
}

}  // namespace cdpr
