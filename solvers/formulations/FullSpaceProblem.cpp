#include "solvers/formulations/FullSpaceProblem.hpp"

#include <cmath>
#include <limits>

#include "kinematics/Continuation.hpp"
#include "model/CableTerms.hpp"

namespace cdpr {

FullSpaceProblem::FullSpaceProblem(const ExtremumQuery& query, ExtremumSolution& counts)
    : q_(query),
      s_(counts),
      problem_(*query.problem),
      system_(problem_.robot, problem_.nominal.scaling),
      N_(system_.size()),
      np_(problem_.box.size()),
      sign_(query.maximize ? -1.0 : 1.0) {}

void FullSpaceProblem::bounds(std::vector<double>& lower, std::vector<double>& upper) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  lower.assign(variables(), -inf);
  upper.assign(variables(), inf);
  for (int j : system_.positiveVariables()) lower[j] = kPullingForce;  // cables pull
  for (int j = 0; j < np_; ++j) {
    lower[N_ + j] = 0;
    upper[N_ + j] = 1;
  }
}

std::vector<double> FullSpaceProblem::start() {
  const CableParameters p0 = problem_.box.at(problem_.nominal.parameters, q_.start);
  ++s_.evaluations.branch;
  const Eigen::VectorXd u0 = continueBranch(
      system_, system_.toScaled(problem_.nominal.configuration), problem_.nominal.parameters, p0);
  std::vector<double> x(u0.data(), u0.data() + N_);
  const std::vector<double> y = problem_.box.toUnit(q_.start);
  x.insert(x.end(), y.begin(), y.end());
  return x;
}

void FullSpaceProblem::split(const double* x, Eigen::VectorXd& u, CableParameters& p) const {
  u = Eigen::Map<const Eigen::VectorXd>(x, N_);
  p = problem_.box.at(problem_.nominal.parameters, problem_.box.fromUnit(x + N_));
}

double FullSpaceProblem::objective(const double* x, double* gradient, bool valueWanted) {
  Eigen::VectorXd u, du, dp;
  CableParameters p;
  split(x, u, p);
  if (valueWanted) ++s_.evaluations.objective;
  const double v = quantityAt(system_, q_.quantity, u, p, problem_.nominal.configuration.pose,
                              gradient ? &du : nullptr, gradient ? &dp : nullptr);
  if (gradient) {
    ++s_.evaluations.gradient;
    for (int j = 0; j < N_; ++j) gradient[j] = sign_ * du[j];
    for (int j = 0; j < np_; ++j)
      gradient[N_ + j] = sign_ * dp[problem_.box.column(j)] * problem_.box[j].width();
  }
  return sign_ * v;
}

void FullSpaceProblem::constraintValues(const double* x, double* g) {
  Eigen::VectorXd u, h;
  CableParameters p;
  split(x, u, p);
  ++s_.evaluations.constraints;
  system_.residual(u, p, h);
  for (int i = 0; i < N_; ++i) g[i] = h[i];
}

void FullSpaceProblem::constraintJacobian(const double* x, double* jacobian) {
  Eigen::VectorXd u, h;
  CableParameters p;
  split(x, u, p);
  ++s_.evaluations.jacobian;
  Eigen::MatrixXd Hu, Hp;
  system_.linearize(u, p, h, Hu, &Hp);
  const int cols = variables();
  for (int i = 0; i < N_; ++i) {
    for (int j = 0; j < N_; ++j) jacobian[i * cols + j] = Hu(i, j);
    for (int j = 0; j < np_; ++j)
      jacobian[i * cols + N_ + j] = Hp(i, problem_.box.column(j)) * problem_.box[j].width();
  }
}

Eigen::MatrixXd FullSpaceProblem::lagrangianHessian(const double* x, double sigma,
                                                    const double* lambda) {
  ++s_.evaluations.hessian;
  Eigen::VectorXd u;
  CableParameters p;
  split(x, u, p);
  // The model's second derivatives, cable by cable in its local variables (pose, Fx, Fz, then
  // its parameters), gathered in the variables x.
  const CableHessians ch = system_.cableHessians(u, p, true);
  const int K = ch.locals, dof = system_.dof();
  Eigen::MatrixXd lagrangian = sign_ * sigma * objectiveHessian(u, p);
  std::vector<int> variable(K);
  std::vector<double> scale(K);
  for (int c = 0; c < ch.cables; ++c) {
    for (int j = 0; j < K; ++j) {
      scale[j] = 1.0;
      if (j < dof) {
        variable[j] = j;
      } else if (j < dof + 2) {
        variable[j] = dof + 2 * c + (j - dof);
      } else {
        const int b = problem_.box.coordinateOfColumn(ch.columnOf(c, j));
        variable[j] = b < 0 ? -1 : N_ + b;
        if (b >= 0) scale[j] = problem_.box[b].width();
      }
    }
    for (int o = 0; o < ch.outputs; ++o) {
      const int e = c * ch.outputs + o;
      const double l = lambda[ch.row[e]];
      const double* block = &ch.hessian[static_cast<std::size_t>(e * K * K)];
      for (int a = 0; a < K; ++a) {
        if (variable[a] < 0) continue;
        for (int b = 0; b < K; ++b)
          if (variable[b] >= 0)
            lagrangian(variable[a], variable[b]) += l * block[a * K + b] * scale[a] * scale[b];
      }
    }
  }
  return lagrangian;
}

// Second derivatives of the quantity in (u, p full): zero for a pose error; for a tension
// T = |(Fx, Fv)|, (I - f f^T / T^2) / T in (Fx, Fv), Fv = Fz (- w L0 at A).
Eigen::MatrixXd FullSpaceProblem::reduceToBox(const Eigen::MatrixXd& full) const {
  Eigen::MatrixXd r(N_ + np_, N_ + np_);
  const ParameterBox& box = problem_.box;
  auto index = [&](int v) { return v < N_ ? v : N_ + box.column(v - N_); };
  auto scale = [&](int v) { return v < N_ ? 1.0 : box[v - N_].width(); };
  for (int a = 0; a < N_ + np_; ++a)
    for (int b = 0; b < N_ + np_; ++b) r(a, b) = full(index(a), index(b)) * scale(a) * scale(b);
  return r;
}

Eigen::MatrixXd FullSpaceProblem::objectiveHessian(const Eigen::VectorXd& u,
                                                   const CableParameters& p) const {
  const int m = N_ + parameterColumns(p);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, m);
  if (q_.quantity.kind == QuantityKind::PoseError) return reduceToBox(h);
  const int i = q_.quantity.index, cx = system_.dof() + 2 * i;
  const double Fs = system_.scaling().force, g = system_.robot().gravity;
  const double w = weightPerLength(system_.robot(), i, p);
  const bool atA = q_.quantity.kind == QuantityKind::TensionA;
  const double Fx = u[cx] * Fs, Fv = u[cx + 1] * Fs - (atA ? w * p.L0[i] : 0.0);
  const double T = std::hypot(Fx, Fv);
  const double f[2] = {Fx, Fv};
  // d(Fx, Fv)/d(variables): u[cx] -> Fs, u[cx + 1] -> Fs, at A L0_i -> -w and mu_i -> -g L0_i.
  const int density = densityColumn(p, i);
  std::vector<std::pair<int, double>> dFx{{cx, Fs}}, dFv{{cx + 1, Fs}};
  if (atA) dFv.push_back({N_ + i, -w});
  if (atA && density >= 0) dFv.push_back({N_ + density, -g * p.L0[i]});
  const std::vector<std::pair<int, double>>* d[2] = {&dFx, &dFv};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double hab = ((a == b ? 1.0 : 0.0) - f[a] * f[b] / (T * T)) / T;
      for (const auto& [va, ca] : *d[a])
        for (const auto& [vb, cb] : *d[b]) h(va, vb) += hab * ca * cb;
    }
  // Fv's own second derivative at A: -g in (L0_i, mu_i), times dT/dFv.
  if (atA && density >= 0) {
    h(N_ + i, N_ + density) += -g * Fv / T;
    h(N_ + density, N_ + i) += -g * Fv / T;
  }
  return reduceToBox(h);
}

void FullSpaceProblem::finish(const double* x, ExtremumSolution& s) const {
  Eigen::VectorXd u;
  CableParameters p;
  split(x, u, p);
  s.u = u;
  s.point = problem_.box.fromUnit(x + N_);
  s.value = quantityAt(system_, q_.quantity, u, p, problem_.nominal.configuration.pose);
}

}  // namespace cdpr
