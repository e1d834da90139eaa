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
  lastStep = o.lastStep;
}

CableParameters interpolate(const CableParameters& from, const CableParameters& to, double t) {
  if (t == 1.0) return to;
  CableParameters p = from;
  for (std::size_t i = 0; i < p.L0.size(); ++i) {
    p.L0[i] = from.L0[i] + t * (to.L0[i] - from.L0[i]);
    p.E[i] = 1.0 / (1.0 / from.E[i] + t * (1.0 / to.E[i] - 1.0 / from.E[i]));
  }
  return p;
}

namespace {

// dp/dt of the path at t, in the column order of H_p (L0 then E).
Eigen::VectorXd parameterVelocity(const CableParameters& from, const CableParameters& to,
                                  const CableParameters& at) {
  const int n = static_cast<int>(from.L0.size());
  Eigen::VectorXd dp(2 * n);
  for (int i = 0; i < n; ++i) {
    dp[i] = to.L0[i] - from.L0[i];
    dp[n + i] = -at.E[i] * at.E[i] * (1.0 / to.E[i] - 1.0 / from.E[i]);
  }
  return dp;
}

// The frame T of the Kantorovich norm |T^-1 du|_inf: each unknown measured by how much the step
// is expected to change it. A cable's force is measured along and across its own direction: the
// step changes mostly its magnitude, and across-cable changes of a stiff cable's force, which
// the step hardly makes, would otherwise dominate the curvature. A floor keeps unknowns that the
// step hardly moves measured.
NormFrame normFrame(const SquareSystem& system, const Eigen::VectorXd& u,
                    const Eigen::VectorXd& step, double floorFraction) {
  const int dof = system.dof(), n = system.cableCount();
  Eigen::VectorXd along(n), across(n);
  std::vector<Eigen::Matrix2d> rotations(n);
  for (int c = 0; c < n; ++c) {
    const Eigen::Vector2d e = u.segment<2>(dof + 2 * c).normalized();
    rotations[c] << e.x(), -e.y(), e.y(), e.x();
    const Eigen::Vector2d local = rotations[c].transpose() * step.segment<2>(dof + 2 * c);
    along[c] = std::abs(local.x());
    across[c] = std::abs(local.y());
  }
  const double largest =
      std::max({step.head(dof).cwiseAbs().maxCoeff(), along.maxCoeff(), across.maxCoeff()});
  const double floor = std::max(floorFraction * largest, 1e-12);
  NormFrame T;
  T.poseWeights = step.head(dof).cwiseAbs().cwiseMax(floor);
  for (int c = 0; c < n; ++c)
    T.forceBlocks.push_back(
        rotations[c] *
        Eigen::Vector2d(std::max(along[c], floor), std::max(across[c], floor)).asDiagonal());
  return T;
}

// Simplified Newton iterations u <- u - H_u(u0)^-1 H(u) from u = u0; true when converged (the
// residual and the last step below the Newton tolerances) with every Fx_i still positive.
bool chordCorrector(const SquareSystem& system, const CableParameters& p,
                    const Eigen::PartialPivLU<Eigen::MatrixXd>& lu, Eigen::VectorXd& u,
                    const NewtonOptions& options, ContinuationStats& stats) {
  constexpr int kMaxChordIterations = 12;
  Eigen::VectorXd H, step;
  Eigen::VectorXd x = u;
  for (int it = 0; it < kMaxChordIterations; ++it) {
    system.residual(x, p, H);
    ++stats.newtonIterations;
    const double r = H.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(r)) return false;
    if (r <= options.residualTolerance * 1e-2) break;
    step = lu.solve(H);
    x -= step;
    if (step.lpNorm<Eigen::Infinity>() <= options.stepTolerance) {
      system.residual(x, p, H);
      if (H.lpNorm<Eigen::Infinity>() > options.residualTolerance) return false;
      break;
    }
    if (it + 1 == kMaxChordIterations) return false;
  }
  for (int i : system.positiveVariables())
    if (!(x[i] > 0)) return false;
  u = x;
  return true;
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
  Eigen::VectorXd u = start, H, u0, H0, tangent;
  Eigen::MatrixXd Hu, Hp, J0;
  NormFrame frame;
  int preferredFrame = 0;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  double t = 0, dt = options.initialStep;
  std::string lastRejection = "no step was tried";

  auto computeTangent = [&](const CableParameters& p) {
    system.linearize(u, p, H, Hu, &Hp);
    lu.compute(Hu);
    if (!(lu.rcond() > options.newton.singularRcond))
      throw BranchLost("the Jacobian is singular on the branch at t = " + std::to_string(t));
    tangent = -lu.solve(Hp * parameterVelocity(from, to, p));
  };
  computeTangent(from);

  // dt is the step planned; the last one is cut to what remains of the path.
  while (t < 1.0) {
    const double step = std::min(dt, 1.0 - t);
    if (step < options.minimumStep) {
      const auto [cable, fx] = slackest(system, u);
      std::ostringstream s;
      s << "the continuation step fell below " << options.minimumStep << " at t = " << t << " ("
        << lastRejection << "; smallest Fx: cable " << cable + 1 << ", "
        << fx * system.scaling().force << " N)";
      throw BranchLost(s.str());
    }
    const double tNew = t + step >= 1.0 ? 1.0 : t + step;
    const CableParameters p = interpolate(from, to, tNew);
    u0 = u + (tNew - t) * tangent;
    auto reject = [&](const std::string& why) {
      lastRejection = why;
      ++stats.rejectedSteps;
      dt = 0.5 * step;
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
    // Any norm gives a valid test: try the frames, the one that last passed first, and keep
    // the first that passes (or the best).
    const Eigen::MatrixXd inverse = lu.inverse();
    const ContractedHessians hessians = contractHessians(system.cableHessians(u0, p), inverse);
    KantorovichTest test;
    test.h = std::numeric_limits<double>::infinity();
    const int frames = static_cast<int>(options.frameFloors.size());
    for (int f = 0; f < frames && !test.passed(); ++f) {
      const int which = (preferredFrame + f) % frames;
      NormFrame T = normFrame(system, u0, (tNew - t) * tangent, options.frameFloors[which]);
      const KantorovichTest trial = kantorovichTest(
          T.toFrame(inverse), H0, options.lipschitzSafety * newtonLipschitzEstimate(hessians, T));
      if (trial.h < test.h) {
        test = trial;
        frame = std::move(T);
        if (test.passed()) preferredFrame = which;
      }
    }
    if (!test.passed()) {
      std::ostringstream s;
      s << "Kantorovich test failed, h = " << test.h;
      reject(s.str());
      continue;
    }
    // Corrector: the chord method with H_u(u0), already factored; the Kantorovich theorem
    // covers it as well as Newton's method. Newton takes over if it is slow.
    Eigen::VectorXd candidate = u0;
    if (!chordCorrector(system, p, lu, candidate, options.newton, stats)) {
      const NewtonReport report = solveDirectKinematics(system, p, candidate, options.newton);
      stats.newtonIterations += report.iterations;
      if (!report.converged) {
        reject("Newton did not converge: " + report.message);
        continue;
      }
    }
    if (frame.toFrame(Eigen::VectorXd(candidate - u0)).lpNorm<Eigen::Infinity>() >
        test.existenceRadius() * (1 + 1e-6) + 1e-14) {
      reject("Newton left the Kantorovich ball");
      continue;
    }
    if (const auto [cable, fx] = slackest(system, candidate); fx <= 0) {
      throw BranchLost("cable " + std::to_string(cable + 1) +
                       " goes slack at t = " + std::to_string(tNew) +
                       " (Fx = " + std::to_string(fx * system.scaling().force) + " N)");
    }
    u = candidate;
    t = tNew;
    ++stats.acceptedSteps;
    stats.largestH = std::max(stats.largestH, test.h);
    if (step == dt) dt *= 2.0;
    if (t < 1.0) computeTangent(p);
  }
  stats.lastStep = dt;
  if (statsOut) statsOut->add(stats);
  return u;
}

}  // namespace cdpr
