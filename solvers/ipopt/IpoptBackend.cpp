#include "solvers/ipopt/IpoptBackend.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <cmath>
#include <mutex>

#include "runtime/StopClock.hpp"
#include "solvers/formulations/FullSpaceProblem.hpp"

namespace cdpr {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// The full-space description (FullSpaceProblem) as an Ipopt NLP, dense derivatives.
class ExtremumNlp : public Ipopt::TNLP {
 public:
  ExtremumNlp(const ExtremumQuery& q, ExtremumSolution& s)
      : q_(q), s_(s), nlp_(q, s), clock_(q.limits.seconds) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.variables();
    m = nlp_.constraints();
    nnz_jac_g = m * n;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::vector<double> lower, upper;
    nlp_.bounds(lower, upper);
    for (Index j = 0; j < n; ++j) {  // Ipopt's infinity is 1e19
      x_l[j] = std::max(lower[j], -2e19);
      x_u[j] = std::min(upper[j], 2e19);
    }
    for (Index i = 0; i < m; ++i) g_l[i] = g_u[i] = 0.0;
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    const std::vector<double> x0 = nlp_.start();
    std::copy(x0.begin(), x0.begin() + n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    obj = nlp_.objective(x, nullptr);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    nlp_.objective(x, grad, false);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    nlp_.constraintValues(x, g);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (Index i = 0, e = 0; i < m; ++i)
        for (Index j = 0; j < n; ++j, ++e) {
          iRow[e] = i;
          jCol[e] = j;
        }
      return true;
    }
    nlp_.constraintJacobian(x, values);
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
    const Eigen::MatrixXd h = nlp_.lagrangianHessian(x, obj_factor, lambda);
    for (Index r = 0, e = 0; r < n; ++r)
      for (Index c = 0; c <= r; ++c, ++e) values[e] = h(r, c);
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    s_.iterations = iter;
    timedOut_ = clock_.expired();
    return !timedOut_;  // false stops Ipopt: its only way to a wall-time limit
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    nlp_.finish(x, s_);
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
        s_.message = timedOut_ ? clock_.reached() : "stopped";
        break;
      default:
        s_.status = SolveStatus::Failed;
        s_.message = "Ipopt stopped with status " + s_.code;
    }
  }

 private:
  const ExtremumQuery& q_;
  ExtremumSolution& s_;
  FullSpaceProblem nlp_;
  const StopClock clock_;
  bool timedOut_ = false;
};

std::mutex& ipoptMutex() {
  static std::mutex m;
  return m;
}

class IpoptSolver : public ExtremumSolver {
 public:
  IpoptSolver()
      : ExtremumSolver(
            "ipopt",
            "Ipopt interior point, full space (u and p, H = 0 as equality "
            "constraints), exact Hessian",
            localOptimiser(true),
            {{"tol"}, {"acceptable_tol"}, {"mu_init"}, {"hessian", {"exact", "limited-memory"}}}) {}
  ExtremumSolution solveOne(const ExtremumQuery& q) const override;
};

ExtremumSolution IpoptSolver::solveOne(const ExtremumQuery& q) const {
  ExtremumSolution s;
  // Over an IK family the Lagrangian's Hessian is not assembled (FullSpaceProblem::exactHessian).
  const bool exactAvailable = FullSpaceProblem::exactHessianFor(*q.problem);
  const std::string hessian =
      q.options.choice("hessian", exactAvailable ? "exact" : "limited-memory");
  if (hessian == "exact" && !exactAvailable) {
    s.status = SolveStatus::Failed;
    s.message = "the exact Hessian is not assembled over an IK family: use hessian=limited-memory";
    return s;
  }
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
  app->Options()->SetNumericValue("tol", q.options.number("tol", 1e-12));
  app->Options()->SetNumericValue("acceptable_tol", q.options.number("acceptable_tol", 1e-6));
  // The start is feasible, on the branch: a small barrier parameter suits it (aramid: 7 rather
  // than 10 iterations per extremum).
  app->Options()->SetNumericValue("mu_init", q.options.number("mu_init", 1e-3));
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  // MUMPS's default work space (10 times its estimate) costs more in page faults than these
  // small systems take to solve: measured 5.5-7.7 ms per extremum with it, 3.9-4.4 ms without.
  app->Options()->SetIntegerValue("mumps_mem_percent", 100);
  app->Options()->SetStringValue("hessian_approximation", hessian);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  if (s.code.empty()) {  // finalize_solution was not reached
    s.status = SolveStatus::Failed;
    s.code = std::to_string(static_cast<int>(status));
    s.message = "Ipopt returned " + s.code + " without a solution";
  }
  return s;
}

}  // namespace

std::unique_ptr<Solver> makeIpoptSolver() { return std::make_unique<IpoptSolver>(); }

}  // namespace cdpr
