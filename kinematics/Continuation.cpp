#include "kinematics/Continuation.hpp"

#include <Eigen/LU>
#include <algorithm>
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

namespace {

// The offsets of a path's end in the path's layout: each of its sections (the load, the
// geometry) present when either end has it, zero where an end has not (the robot's own values).
CableParameters inPathLayout(CableParameters p, const CableParameters& other) {
  p.load.resize(std::max(p.load.size(), other.load.size()), 0.0);
  const GeometryLayout layout = p.layout.merged(other.layout);
  return inLayout(std::move(p), layout);
}

}  // namespace

CableParameters interpolate(const CableParameters& from, const CableParameters& to, double t) {
  if (t == 1.0) return inPathLayout(to, from);  // the end as given
  const CableParameters a = inPathLayout(from, to), b = inPathLayout(to, from);
  CableParameters p = a;
  for (std::size_t i = 0; i < p.L0.size(); ++i) {
    p.L0[i] = a.L0[i] + t * (b.L0[i] - a.L0[i]);
    p.E[i] = 1.0 / (1.0 / a.E[i] + t * (1.0 / b.E[i] - 1.0 / a.E[i]));
  }
  for (int k = 0; k < offsetCount(p); ++k)
    offsetAt(p, k) = offsetAt(a, k) + t * (offsetAt(b, k) - offsetAt(a, k));
  return p;
}

namespace {

// dp/dt of the path at t, in the column order of H_p (L0, E, then the offsets in the path's
// layout).
Eigen::VectorXd parameterVelocity(const CableParameters& from, const CableParameters& to,
                                  const CableParameters& at) {
  const int n = static_cast<int>(from.L0.size());
  const CableParameters a = inPathLayout(from, to), b = inPathLayout(to, from);
  Eigen::VectorXd dp(parameterColumns(a));
  for (int i = 0; i < n; ++i) {
    dp[i] = b.L0[i] - a.L0[i];
    dp[n + i] = -at.E[i] * at.E[i] * (1.0 / b.E[i] - 1.0 / a.E[i]);
  }
  for (int k = 0; k < offsetCount(a); ++k) dp[2 * n + k] = offsetAt(b, k) - offsetAt(a, k);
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

// One continuation: the path's state (u at t, the tangent there, the step planned) and its
// phases: the tangent, then for each step the prediction, the Kantorovich test at it in the best
// of the norm frames, and the corrector.
class BranchFollower {
 public:
  BranchFollower(const SquareSystem& system, const Eigen::VectorXd& start,
                 const CableParameters& from, const CableParameters& to,
                 const ContinuationOptions& options)
      : system_(system), from_(from), to_(to), options_(options), u_(start) {
    dt_ = options.initialStep;
  }

  Eigen::VectorXd run(ContinuationStats* statsOut) {
    computeTangent(from_);
    // dt is the step planned; the last one is cut to what remains of the path.
    while (t_ < 1.0) {
      const double step = std::min(dt_, 1.0 - t_);
      if (step < options_.minimumStep) throw stepTooSmall();
      const std::string rejection = tryStep(step);
      if (!rejection.empty()) {
        lastRejection_ = rejection;
        ++stats_.rejectedSteps;
        dt_ = 0.5 * step;
      }
    }
    stats_.lastStep = dt_;
    if (statsOut) statsOut->add(stats_);
    return u_;
  }

 private:
  void computeTangent(const CableParameters& p) {
    Eigen::VectorXd H;
    Eigen::MatrixXd Hu;
    system_.linearize(u_, p, H, Hu);
    lu_.compute(Hu);
    if (!(lu_.rcond() > options_.newton.singularRcond))
      throw BranchLost("the Jacobian is singular on the branch at t = " + messageNumber(t_));
    tangent_ = -lu_.solve(system_.parameterDerivative(u_, p, parameterVelocity(from_, to_, p)));
  }

  BranchLost stepTooSmall() const {
    const auto [cable, fx] = slackest(system_, u_);
    std::ostringstream s;
    s << "the continuation step fell below " << options_.minimumStep << " at t = " << t_ << " ("
      << lastRejection_ << "; smallest Fx: cable " << cable + 1 << ", "
      << fx * system_.scaling().force << " N)";
    return BranchLost(s.str());
  }

  // The Kantorovich test at the prediction u0 in each norm frame, the one that last passed
  // first; the first that passes is kept (or the best). Any norm gives a valid test.
  KantorovichTest kantorovich(const Eigen::VectorXd& u0, const CableParameters& p,
                              const Eigen::VectorXd& H0, const Eigen::VectorXd& stepVector,
                              NormFrame& frame) {
    const Eigen::MatrixXd inverse = lu_.inverse();
    const ContractedHessians hessians = contractHessians(system_.cableHessians(u0, p), inverse);
    KantorovichTest test;
    test.h = std::numeric_limits<double>::infinity();
    const int frames = static_cast<int>(options_.frameFloors.size());
    for (int f = 0; f < frames && !test.passed(); ++f) {
      const int which = (preferredFrame_ + f) % frames;
      NormFrame T = normFrame(system_, u0, stepVector, options_.frameFloors[which]);
      const KantorovichTest trial = kantorovichTest(
          T.toFrame(inverse), H0, options_.lipschitzSafety * newtonLipschitzEstimate(hessians, T));
      if (trial.h < test.h) {
        test = trial;
        frame = std::move(T);
        if (test.passed()) preferredFrame_ = which;
      }
    }
    return test;
  }

  // One step of the given length: accepted (the state moves on) or the reason it was rejected.
  std::string tryStep(double step) {
    const double tNew = t_ + step >= 1.0 ? 1.0 : t_ + step;
    const CableParameters p = interpolate(from_, to_, tNew);
    const Eigen::VectorXd u0 = u_ + (tNew - t_) * tangent_;
    if (slackest(system_, u0).second <= 0) return "the prediction makes a cable slack";
    Eigen::VectorXd H0;
    Eigen::MatrixXd J0;
    system_.linearize(u0, p, H0, J0);
    lu_.compute(J0);
    if (!(lu_.rcond() > options_.newton.singularRcond))
      return "singular Jacobian at the prediction";
    NormFrame frame;
    KantorovichTest test;
    if (options_.kantorovichSteps) {
      test = kantorovich(u0, p, H0, Eigen::VectorXd((tNew - t_) * tangent_), frame);
      if (!test.passed()) {
        std::ostringstream s;
        s << "Kantorovich test failed, h = " << test.h;
        return s.str();
      }
    }
    // Corrector: the chord method with H_u(u0), already factored; the Kantorovich theorem
    // covers it as well as Newton's method. Newton takes over if it is slow.
    Eigen::VectorXd candidate = u0;
    if (!chordCorrector(system_, p, lu_, candidate, options_.newton, stats_)) {
      const NewtonReport report = solveDirectKinematics(system_, p, candidate, options_.newton);
      stats_.newtonIterations += report.iterations;
      if (!report.converged) return "Newton did not converge: " + report.message;
    }
    if (options_.kantorovichSteps &&
        frame.toFrame(Eigen::VectorXd(candidate - u0)).lpNorm<Eigen::Infinity>() >
            test.existenceRadius() * (1 + 1e-6) + 1e-14)
      return "Newton left the Kantorovich ball";
    if (const auto [cable, fx] = slackest(system_, candidate); fx <= 0) {
      throw BranchLost("cable " + std::to_string(cable + 1) +
                       " goes slack at t = " + messageNumber(tNew) +
                       " (Fx = " + messageNumber(fx * system_.scaling().force) + " N)");
    }
    u_ = candidate;
    t_ = tNew;
    ++stats_.acceptedSteps;
    if (options_.kantorovichSteps) stats_.largestH = std::max(stats_.largestH, test.h);
    if (step == dt_) dt_ *= 2.0;
    if (t_ < 1.0) computeTangent(p);
    return "";
  }

  const SquareSystem& system_;
  const CableParameters& from_;
  const CableParameters& to_;
  const ContinuationOptions& options_;
  Eigen::VectorXd u_, tangent_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double t_ = 0, dt_ = 1;
  int preferredFrame_ = 0;
  std::string lastRejection_ = "no step was tried";
  ContinuationStats stats_;
};

}  // namespace

Eigen::VectorXd continueBranch(const SquareSystem& system, const Eigen::VectorXd& start,
                               const CableParameters& from, const CableParameters& to,
                               const ContinuationOptions& options, ContinuationStats* statsOut) {
  return BranchFollower(system, start, from, to, options).run(statsOut);
}

}  // namespace cdpr
