#include "solvers/formulations/FullSpaceProblem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "kinematics/Continuation.hpp"
#include "model/CableTerms.hpp"
#include "problem/Reference.hpp"

namespace cdpr {

FullSpaceProblem::FullSpaceProblem(const ExtremumQuery& query, ExtremumSolution& counts)
    : q_(query),
      s_(counts),
      problem_(*query.problem),
      system_(problem_.robot, problem_.nominal.scaling),
      N_(system_.size()),
      np_(problem_.box.size()),
      region_(problem_.box.hasLengthRegion()),
      Y_(region_ ? 2 * N_ : N_),
      sign_(query.maximize ? -1.0 : 1.0) {}

bool FullSpaceProblem::fromReference() const {
  return measuredFromReference(problem_, q_.quantity);
}

Eigen::VectorXd FullSpaceProblem::measuredFrom(const Point& at) const {
  return fromReference() ? system_.fromScaled(at.uRef).pose : problem_.nominal.configuration.pose;
}

bool FullSpaceProblem::moves(int b, bool reference) const {
  return !reference || problem_.box[b].region;
}

void FullSpaceProblem::bounds(std::vector<double>& lower, std::vector<double>& upper) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  lower.assign(variables(), -inf);
  upper.assign(variables(), inf);
  for (int first = 0; first < Y_; first += N_)
    for (int j : system_.positiveVariables()) lower[first + j] = kPullingForce;  // cables pull
  for (int j = 0; j < np_; ++j) {
    lower[Y_ + j] = 0;
    upper[Y_ + j] = 1;
  }
}

std::vector<double> FullSpaceProblem::start() {
  const CableParameters p0 = problem_.box.at(problem_.nominal.parameters, q_.start);
  ++s_.evaluations.branch;
  const Eigen::VectorXd u0 = continueBranch(
      system_, system_.toScaled(problem_.nominal.configuration), problem_.nominal.parameters, p0);
  std::vector<double> x(u0.data(), u0.data() + N_);
  if (region_) {
    ++s_.evaluations.branch;
    const Reference r = referenceAt(problem_, system_, q_.start);
    x.insert(x.end(), r.u.data(), r.u.data() + N_);
  }
  const std::vector<double> y = problem_.box.toUnit(q_.start);
  x.insert(x.end(), y.begin(), y.end());
  return x;
}

FullSpaceProblem::Point FullSpaceProblem::split(const double* x) const {
  Point at;
  const Eigen::VectorXd point = problem_.box.fromUnit(x + Y_);
  at.u = Eigen::Map<const Eigen::VectorXd>(x, N_);
  at.p = problem_.box.at(problem_.nominal.parameters, point);
  at.slope = problem_.box.familySlope(point);
  if (region_) {
    at.uRef = Eigen::Map<const Eigen::VectorXd>(x + N_, N_);
    at.pRef = problem_.box.at(problem_.nominal.parameters, problem_.box.referencePoint(point));
  }
  return at;
}

double FullSpaceProblem::objective(const double* x, double* gradient, bool valueWanted) {
  const Point at = split(x);
  Eigen::VectorXd du, dp;
  if (valueWanted) ++s_.evaluations.objective;
  const double v = quantityAt(system_, q_.quantity, at.u, at.p, measuredFrom(at),
                              gradient ? &du : nullptr, gradient ? &dp : nullptr);
  if (gradient) {
    ++s_.evaluations.gradient;
    for (int j = 0; j < Y_; ++j) gradient[j] = j < N_ ? sign_ * du[j] : 0.0;
    if (fromReference()) gradient[N_ + q_.quantity.index] = -sign_ * du[q_.quantity.index];
    const std::vector<double> dy = problem_.box.toCoordinates(dp, at.slope);
    for (int j = 0; j < np_; ++j) gradient[Y_ + j] = sign_ * dy[j] * problem_.box[j].width();
  }
  return sign_ * v;
}

void FullSpaceProblem::constraintValues(const double* x, double* g) {
  const Point at = split(x);
  Eigen::VectorXd h;
  ++s_.evaluations.constraints;
  system_.residual(at.u, at.p, h);
  for (int i = 0; i < N_; ++i) g[i] = h[i];
  if (!region_) return;
  system_.residual(at.uRef, at.pRef, h);
  for (int i = 0; i < N_; ++i) g[N_ + i] = h[i];
}

void FullSpaceProblem::constraintJacobian(const double* x, double* jacobian) {
  const Point at = split(x);
  ++s_.evaluations.jacobian;
  const int cols = variables();
  std::fill(jacobian, jacobian + static_cast<std::size_t>(constraints()) * cols, 0.0);
  // Rows of one system: its unknowns' block, and the box coordinates that move its parameters.
  auto rows = [&](const Eigen::VectorXd& u, const CableParameters& p, int first, bool reference) {
    Eigen::VectorXd h;
    Eigen::MatrixXd Hu, Hp;
    system_.linearize(u, p, h, Hu, &Hp);
    for (int i = 0; i < N_; ++i) {
      double* row = jacobian + static_cast<std::size_t>(first + i) * cols;
      for (int j = 0; j < N_; ++j) row[first + j] = Hu(i, j);
      const Eigen::VectorXd byColumn = Hp.row(i).transpose();
      const std::vector<double> dy = problem_.box.toCoordinates(byColumn, at.slope);
      for (int j = 0; j < np_; ++j)
        if (moves(j, reference)) row[Y_ + j] = dy[j] * problem_.box[j].width();
    }
  };
  rows(at.u, at.p, 0, false);
  if (region_) rows(at.uRef, at.pRef, N_, true);
}

Eigen::MatrixXd FullSpaceProblem::lagrangianHessian(const double* x, double sigma,
                                                    const double* lambda) {
  if (!exactHessian()) throw std::logic_error("the exact Hessian asked over an IK family");
  ++s_.evaluations.hessian;
  const Point at = split(x);
  Eigen::MatrixXd lagrangian = sign_ * sigma * objectiveHessian(at.u, at.p);
  addConstraintHessian(at.u, at.p, lambda, 0, false, lagrangian);
  if (region_) addConstraintHessian(at.uRef, at.pRef, lambda + N_, N_, true, lagrangian);
  return lagrangian;
}

void FullSpaceProblem::addConstraintHessian(const Eigen::VectorXd& u, const CableParameters& p,
                                            const double* lambda, int first, bool reference,
                                            Eigen::MatrixXd& lagrangian) const {
  // The model's second derivatives, cable by cable in its local variables (pose, Fx, Fz, then
  // its parameters), gathered in the variables x: a parameter local reaches every box
  // coordinate that moves it (a region's length and an uncertain one share a cable's L0).
  const CableHessians ch = system_.cableHessians(u, p, true);
  const int K = ch.locals, dof = system_.dof();
  std::vector<std::vector<std::pair<int, double>>> variables(K);
  for (int c = 0; c < ch.cables; ++c) {
    for (int j = 0; j < K; ++j) {
      variables[j].clear();
      if (j < dof) {
        variables[j].push_back({first + j, 1.0});
      } else if (j < dof + 2) {
        variables[j].push_back({first + dof + 2 * c + (j - dof), 1.0});
      } else {
        const int column = ch.columnOf(c, j);
        for (int b = 0; b < np_; ++b)
          if (column >= 0 && problem_.box.column(b) == column && moves(b, reference))
            variables[j].push_back({Y_ + b, problem_.box[b].width()});
      }
    }
    for (int o = 0; o < ch.outputs; ++o) {
      const int e = c * ch.outputs + o;
      const double l = lambda[ch.row[e]];
      const double* block = &ch.hessian[static_cast<std::size_t>(e * K * K)];
      for (int a = 0; a < K; ++a)
        for (const auto& [va, sa] : variables[a])
          for (int b = 0; b < K; ++b)
            for (const auto& [vb, sb] : variables[b])
              lagrangian(va, vb) += l * block[a * K + b] * sa * sb;
    }
  }
}

// Second derivatives of the quantity in (u, p full): zero for a pose error; for a tension
// T = |(Fx, Fv)|, (I - f f^T / T^2) / T in (Fx, Fv), Fv = Fz (- w L0 at A).
Eigen::MatrixXd FullSpaceProblem::reduceToBox(const Eigen::MatrixXd& full) const {
  // The quantity does not depend on the reference's unknowns but linearly (a pose error).
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(variables(), variables());
  const ParameterBox& box = problem_.box;
  std::vector<int> variable, index;
  std::vector<double> scale;
  for (int v = 0; v < N_; ++v) {
    variable.push_back(v);
    index.push_back(v);
    scale.push_back(1.0);
  }
  for (int b = 0; b < np_; ++b) {
    variable.push_back(Y_ + b);
    index.push_back(N_ + box.column(b));
    scale.push_back(box[b].width());
  }
  for (std::size_t a = 0; a < variable.size(); ++a)
    for (std::size_t b = 0; b < variable.size(); ++b)
      r(variable[a], variable[b]) = full(index[a], index[b]) * scale[a] * scale[b];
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
  const Point at = split(x);
  s.u = at.u;
  s.point = problem_.box.fromUnit(x + Y_);
  s.value = quantityAt(system_, q_.quantity, at.u, at.p, measuredFrom(at));
}

}  // namespace cdpr
