#include "solvers/ipopt/IpoptBackend.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>
#include <mutex>

#include "kinematics/Continuation.hpp"

namespace cdpr {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// The extremum as an Ipopt NLP: x = (u, unit box coordinates), g(x) = H(u; p).
class ExtremumNlp : public Ipopt::TNLP {
 public:
  ExtremumNlp(const ExtremumQuery& q, ExtremumSolution& s)
      : q_(q),
        s_(s),
        problem_(*q.problem),
        system_(problem_.robot, problem_.nominal.scaling),
        N_(system_.size()),
        np_(problem_.box.size()),
        sign_(q.maximize ? -1.0 : 1.0),
        started_(std::chrono::steady_clock::now()) {
    for (int j = 0; j < np_; ++j) {
      const UncertainParameter& b = problem_.box[j];
      lower_.push_back(b.lower);
      width_.push_back(b.upper - b.lower);
      column_.push_back((b.kind == ParameterKind::L0 ? 0 : system_.cableCount()) + b.cable);
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = N_ + np_;
    m = N_;
    nnz_jac_g = N_ * n;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = j < N_ ? -2e19 : 0.0;
      x_u[j] = j < N_ ? 2e19 : 1.0;
    }
    for (int j : system_.positiveVariables()) x_l[j] = 1e-9;  // cables pull
    for (Index i = 0; i < m; ++i) g_l[i] = g_u[i] = 0.0;
    return true;
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    // On the branch at the starting point: a feasible start.
    const CableParameters p0 = problem_.box.at(problem_.nominal.parameters, q_.start);
    ++s_.evaluations.branch;
    const Eigen::VectorXd u0 = continueBranch(
        system_, system_.toScaled(problem_.nominal.configuration), problem_.nominal.parameters, p0);
    for (int j = 0; j < N_; ++j) x[j] = u0[j];
    for (int j = 0; j < np_; ++j)
      x[N_ + j] = width_[j] > 0 ? (q_.start[j] - lower_[j]) / width_[j] : 0.0;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    ++s_.evaluations.objective;
    obj = sign_ * value(x, nullptr, nullptr);
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    ++s_.evaluations.gradient;
    Eigen::VectorXd du, dp;
    value(x, &du, &dp);
    for (int j = 0; j < N_; ++j) grad[j] = sign_ * du[j];
    for (int j = 0; j < np_; ++j) grad[N_ + j] = sign_ * dp[column_[j]] * width_[j];
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    ++s_.evaluations.constraints;
    Eigen::VectorXd u, h;
    CableParameters p;
    split(x, u, p);
    system_.residual(u, p, h);
    for (int i = 0; i < N_; ++i) g[i] = h[i];
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (int i = 0, e = 0; i < N_; ++i)
        for (Index j = 0; j < n; ++j, ++e) {
          iRow[e] = i;
          jCol[e] = j;
        }
      return true;
    }
    ++s_.evaluations.jacobian;
    Eigen::VectorXd u, h;
    CableParameters p;
    split(x, u, p);
    Eigen::MatrixXd Hu, Hp;
    system_.linearize(u, p, h, Hu, &Hp);
    for (int i = 0, e = 0; i < N_; ++i) {
      for (int j = 0; j < N_; ++j) values[e++] = Hu(i, j);
      for (int j = 0; j < np_; ++j) values[e++] = Hp(i, column_[j]) * width_[j];
    }
    return true;
  }

  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      for (Index r = 0, e = 0; r < n; ++r)
        for (Index c = 0; c <= r; ++c, ++e) {
          iRow[e] = r;
          jCol[e] = c;
        }
      return true;
    }
    ++s_.evaluations.hessian;
    Eigen::VectorXd u;
    CableParameters p;
    split(x, u, p);
    // The model's second derivatives, cable by cable in its local variables (pose, Fx, Fz, L0,
    // E), gathered into the Lagrangian in Ipopt's variables (u, then the unit box coordinates).
    const CableHessians ch = system_.cableHessians(u, p, true);
    const int K = ch.locals, dof = system_.dof();
    Eigen::MatrixXd lagrangian = sign_ * obj_factor * objectiveHessian(u, p);
    for (int c = 0; c < ch.cables; ++c) {
      int variable[10];
      double scale[10];
      for (int j = 0; j < K; ++j) {
        scale[j] = 1.0;
        if (j < dof)
          variable[j] = j;
        else if (j < dof + 2)
          variable[j] = dof + 2 * c + (j - dof);
        else
          variable[j] =
              boxVariable(j == dof + 2 ? ParameterKind::L0 : ParameterKind::E, c, scale[j]);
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
    for (Index r = 0, e = 0; r < n; ++r)
      for (Index c = 0; c <= r; ++c, ++e) values[e] = lagrangian(r, c);
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    s_.iterations = iter;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    timedOut_ = elapsed > q_.limits.seconds;
    return !timedOut_;  // false stops Ipopt: its only way to a wall-time limit
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    Eigen::VectorXd u;
    CableParameters p;
    split(x, u, p);
    s_.u = u;
    s_.point.resize(np_);
    for (int j = 0; j < np_; ++j) s_.point[j] = lower_[j] + x[N_ + j] * width_[j];
    s_.value = quantityAt(system_, q_.quantity, u, p, problem_.nominal.configuration.pose);
    s_.code = std::to_string(static_cast<int>(status));
    s_.hasPoint = true;
    switch (status) {
      case Ipopt::SUCCESS:
      case Ipopt::STOP_AT_ACCEPTABLE_POINT:
        s_.status = SolveStatus::Converged;
        break;
      case Ipopt::MAXITER_EXCEEDED:
        s_.status = SolveStatus::IterationLimit;
        s_.message = "iteration limit reached (" + std::to_string(q_.limits.iterations) + ")";
        break;
      case Ipopt::USER_REQUESTED_STOP:
        s_.status = timedOut_ ? SolveStatus::TimeLimit : SolveStatus::Failed;
        s_.message = timedOut_ ? "time limit reached" : "stopped";
        break;
      default:
        s_.status = SolveStatus::Failed;
        s_.message = "Ipopt stopped with status " + s_.code;
    }
  }

 private:
  void split(const Number* x, Eigen::VectorXd& u, CableParameters& p) const {
    u = Eigen::Map<const Eigen::VectorXd>(x, N_);
    Eigen::VectorXd point(np_);
    for (int j = 0; j < np_; ++j) point[j] = lower_[j] + x[N_ + j] * width_[j];
    p = problem_.box.at(problem_.nominal.parameters, point);
  }

  double value(const Number* x, Eigen::VectorXd* du, Eigen::VectorXd* dp) const {
    Eigen::VectorXd u;
    CableParameters p;
    split(x, u, p);
    return quantityAt(system_, q_.quantity, u, p, problem_.nominal.configuration.pose, du, dp);
  }

  // Second derivatives of the quantity in (u, p full): zero for a pose error; for a tension
  // T = |(Fx, Fv)|, (I - f f^T / T^2) / T in (Fx, Fv), Fv = Fz (- w L0 at A).
  Eigen::MatrixXd objectiveHessian(const Eigen::VectorXd& u, const CableParameters& p) const {
    const int n = system_.cableCount();
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(N_ + 2 * n, N_ + 2 * n);
    if (q_.quantity.kind == QuantityKind::PoseError) return reduceToBox(h);
    const int i = q_.quantity.index, cx = system_.dof() + 2 * i;
    const double Fs = system_.scaling().force, w = system_.robot().weightPerLength(i);
    const bool atA = q_.quantity.kind == QuantityKind::TensionA;
    const double Fx = u[cx] * Fs, Fv = u[cx + 1] * Fs - (atA ? w * p.L0[i] : 0.0);
    const double T = std::hypot(Fx, Fv);
    const double f[2] = {Fx, Fv};
    // d(Fx, Fv)/d(variables): u[cx] -> Fs, u[cx + 1] -> Fs, L0_i -> -w (at A).
    std::vector<std::pair<int, double>> dFx{{cx, Fs}}, dFv{{cx + 1, Fs}};
    if (atA) dFv.push_back({N_ + i, -w});
    const std::vector<std::pair<int, double>>* d[2] = {&dFx, &dFv};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const double hab = ((a == b ? 1.0 : 0.0) - f[a] * f[b] / (T * T)) / T;
        for (const auto& [va, ca] : *d[a])
          for (const auto& [vb, cb] : *d[b]) h(va, vb) += hab * ca * cb;
      }
    return reduceToBox(h);
  }

  // From (u, L0_1..n, E_1..n) to Ipopt's variables (u, unit box coordinates).
  Eigen::MatrixXd reduceToBox(const Eigen::MatrixXd& full) const {
    Eigen::MatrixXd r(N_ + np_, N_ + np_);
    auto index = [&](int v) { return v < N_ ? v : N_ + column_[v - N_]; };
    auto scale = [&](int v) { return v < N_ ? 1.0 : width_[v - N_]; };
    for (int a = 0; a < N_ + np_; ++a)
      for (int b = 0; b < N_ + np_; ++b) r(a, b) = full(index(a), index(b)) * scale(a) * scale(b);
    return r;
  }

  // Ipopt's variable of the box coordinate (kind, cable), with its scale; -1 when not in the box.
  int boxVariable(ParameterKind kind, int cable, double& scale) const {
    for (int j = 0; j < np_; ++j)
      if (problem_.box[j].kind == kind && problem_.box[j].cable == cable) {
        scale = width_[j];
        return N_ + j;
      }
    return -1;
  }

  const ExtremumQuery& q_;
  ExtremumSolution& s_;
  const ExtremaProblem& problem_;
  SquareSystem system_;
  int N_, np_;
  double sign_;
  std::vector<double> lower_, width_;
  std::vector<int> column_;
  std::chrono::steady_clock::time_point started_;
  bool timedOut_ = false;
};

double option(const ExtremumQuery& q, const std::string& key, double fallback) {
  const auto it = q.options.find(key);
  return it == q.options.end() ? fallback : std::stod(it->second);
}

std::mutex& ipoptMutex() {
  static std::mutex m;
  return m;
}

ExtremumSolution solveWithIpopt(const ExtremumQuery& q) {
  ExtremumSolution s;
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new ExtremumNlp(q, s);
  const std::lock_guard<std::mutex> lock(ipoptMutex());
  // One application, initialised once (its start-up is a large part of a small solve); every
  // option this backend sets is set again on each call.
  static Ipopt::SmartPtr<Ipopt::IpoptApplication> app = [] {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> a = IpoptApplicationFactory();
    a->Options()->SetIntegerValue("print_level", 0);
    a->Options()->SetStringValue("sb", "yes");
    a->Initialize();
    return a;
  }();
  app->Options()->SetIntegerValue("max_iter", q.limits.iterations);
  app->Options()->SetNumericValue("tol", option(q, "tol", 1e-12));
  app->Options()->SetNumericValue("acceptable_tol", option(q, "acceptable_tol", 1e-6));
  // The start is feasible, on the branch: a small barrier parameter suits it (aramid: 7 rather
  // than 10 iterations per extremum).
  app->Options()->SetNumericValue("mu_init", option(q, "mu_init", 1e-3));
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  // MUMPS's default work space (10 times its estimate) costs more in page faults than these
  // small systems take to solve: measured 5.5-7.7 ms per extremum with it, 3.9-4.4 ms without.
  app->Options()->SetIntegerValue("mumps_mem_percent", 100);
  const auto hessian = q.options.find("hessian");
  app->Options()->SetStringValue("hessian_approximation",
                                 hessian == q.options.end() ? "exact" : hessian->second);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  if (s.code.empty()) {  // finalize_solution was not reached
    s.status = SolveStatus::Failed;
    s.code = std::to_string(static_cast<int>(status));
    s.message = "Ipopt returned " + s.code + " without a solution";
  }
  return s;
}

}  // namespace

ExtremumBackend ipoptBackend() {
  return {"ipopt",
          "Ipopt interior point, full space (u and p, H = 0 as equality constraints), exact "
          "Hessian",
          {{"tol"}, {"acceptable_tol"}, {"mu_init"}, {"hessian", {"exact", "limited-memory"}}},
          solveWithIpopt};
}

}  // namespace cdpr
