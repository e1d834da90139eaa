// The optimisation backends behind one interface, judged against the certified extrema; the
// interface's own re-check, whatever a backend says.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "arena/Comparison.hpp"
#include "solvers/Recheck.hpp"
#include "solvers/registry/Registry.hpp"

namespace cdpr {
namespace {

// The optimisation backends of the registry: neither the reference nor the candidates.
std::vector<const ExtremumSolver*> optimisers() {
  std::vector<const ExtremumSolver*> s;
  for (const Solver* b : allSolvers())
    if (const auto* o = dynamic_cast<const ExtremumSolver*>(b)) s.push_back(o);
  return s;
}

class NitrileComparison : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem = new ExtremaProblem(test::problemOf("paper-nitrile-1kg"));
    ComparisonRequest request;
    for (const Solver* b : optimisers()) request.backends.push_back(b->name());
    request.run.limits.iterations = 3000;  // DIRECT needs evaluations to close on a vertex
    comparison = new Comparison(compareBackends(*problem, request));
  }
  static void TearDownTestSuite() {
    delete comparison;
    delete problem;
  }
  static ExtremaProblem* problem;
  static Comparison* comparison;
};
ExtremaProblem* NitrileComparison::problem = nullptr;
Comparison* NitrileComparison::comparison = nullptr;

TEST_F(NitrileComparison, EveryBackendReturnsPointsTheRecheckAccepts) {
  ASSERT_EQ(optimisers().size(), 7u);  // ipopt, five NLopt algorithms, ceres
  ASSERT_EQ(comparison->rows.size(), optimisers().size() * 6);
  for (const ComparisonRow& row : comparison->rows) {
    EXPECT_TRUE(row.solution.feasible) << row.backend << " " << row.target.quantity.name << " "
                                       << row.solution.recheck << row.solution.message;
    EXPECT_NE(row.verdict, Verdict::Failed) << row.backend << " " << row.solution.message;
  }
}

TEST_F(NitrileComparison, ClassificationAgreesWithTheCertifiedBounds) {
  for (const ComparisonRow& row : comparison->rows) {
    const CertifiedExtremum* ref = nullptr;
    for (const CertifiedExtremum& e : comparison->certification().extrema)
      if (e.quantity.name == row.target.quantity.name && e.maximize == row.target.maximize)
        ref = &e;
    ASSERT_NE(ref, nullptr);
    ASSERT_TRUE(ref->certified);
    // The re-checked value lies on the right side of the certified extremum...
    if (row.target.maximize)
      EXPECT_LE(row.solution.checkedValue, ref->search.upper) << row.backend;
    else
      EXPECT_GE(row.solution.checkedValue, ref->search.lower) << row.backend;
    // ...and "global" means within alpha of it.
    const double gap = row.target.maximize ? ref->search.upper - row.solution.checkedValue
                                           : row.solution.checkedValue - ref->search.lower;
    EXPECT_EQ(row.verdict == Verdict::Global, gap <= problem->alpha) << row.backend;
    // The local gradient methods and SLSQP reach the vertices from the nominal point.
    if (row.backend != "nlopt-direct") {
      EXPECT_EQ(row.verdict, Verdict::Global) << row.backend;
    }
  }
}

// A backend that reports success at whatever point it is told to.
class Liar : public ExtremumSolver {
 public:
  Liar(Eigen::VectorXd point, Eigen::VectorXd u)
      : ExtremumSolver("liar", "claims success", localOptimiser(false)),
        point_(std::move(point)),
        u_(std::move(u)) {}
  ExtremumSolution solveOne(const ExtremumQuery&) const override {
    ExtremumSolution s;
    s.status = SolveStatus::Converged;
    s.hasPoint = true;
    s.point = point_;
    s.u = u_;
    s.value = -1.0;  // any claim
    return s;
  }

 private:
  Eigen::VectorXd point_, u_;
};
Liar liar(Eigen::VectorXd point, Eigen::VectorXd u) { return Liar(std::move(point), std::move(u)); }

TEST(Recheck, AnInfeasiblePointIsInfeasibleWhateverTheBackendSaid) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  ExtremumQuery q;
  q.problem = &p;
  q.quantity = poseQuantities(p.robot)[0];
  const Eigen::VectorXd inside = p.box.nominalPoint();
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);

  // Outside the box.
  Eigen::VectorXd outside = inside;
  outside[0] = 1.1 * p.box[0].upper;
  ExtremumSolution s = solveExtremum(liar(outside, {}), q);
  EXPECT_FALSE(s.feasible);
  EXPECT_NE(s.recheck.find("outside the box"), std::string::npos) << s.recheck;
  // Unknowns that do not solve H = 0.
  Eigen::VectorXd moved = u0;
  moved[0] += 1e-3;
  s = solveExtremum(liar(inside, moved), q);
  EXPECT_FALSE(s.feasible);
  EXPECT_NE(s.recheck.find("do not solve"), std::string::npos) << s.recheck;
  // A pushing cable.
  Eigen::VectorXd pushing = u0;
  pushing[system.positiveVariables()[2]] = -pushing[system.positiveVariables()[2]];
  s = solveExtremum(liar(inside, pushing), q);
  EXPECT_FALSE(s.feasible) << s.recheck;
  // The nominal solution itself is accepted, and its value recomputed (0 error), not the claim.
  s = solveExtremum(liar(inside, u0), q);
  EXPECT_TRUE(s.feasible) << s.recheck;
  EXPECT_NEAR(s.checkedValue, 0.0, 1e-12);
  ComparisonRow row;
  row.solution = solveExtremum(liar(outside, {}), q);
  CertifiedExtremum reference;
  reference.certified = true;
  judge(row, reference, 1e-5);
  EXPECT_EQ(row.verdict, Verdict::Infeasible);
}

TEST(Backends, ATinyTimeLimitFailsWithTheReason) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  for (const ExtremumSolver* b : optimisers()) {
    ExtremumQuery q;
    q.problem = &p;
    q.quantity = poseQuantities(p.robot)[0];
    q.start = p.box.nominalPoint();
    q.limits.seconds = 1e-9;
    ComparisonRow row;
    row.solution = solveExtremum(*b, q);
    CertifiedExtremum reference;
    reference.certified = true;
    judge(row, reference, 1e-5);
    EXPECT_EQ(row.verdict, Verdict::Failed) << b->name();
    EXPECT_NE(row.solution.message.find("time limit"), std::string::npos)
        << b->name() << ": " << row.solution.message;
  }
}

}  // namespace
}  // namespace cdpr
