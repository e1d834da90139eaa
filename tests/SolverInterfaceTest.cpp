// The solver interface itself: the registry, the options each backend checks, the starts, the
// thread helper, and the re-check of every answer, the vertex enumeration's included.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>

#include "TestData.hpp"
#include "parallel/ParallelFor.hpp"
#include "solvers/PoseExtrema.hpp"
#include "solvers/Recheck.hpp"
#include "solvers/Starts.hpp"
#include "solvers/certified/CertifiedSolver.hpp"
#include "solvers/registry/Registry.hpp"

namespace cdpr {
namespace {

TEST(Registry, ListsEveryBackendOnceWithItsCapabilities) {
  std::set<std::string> names;
  for (const Solver* s : allSolvers()) {
    EXPECT_TRUE(names.insert(s->name()).second) << s->name();
    EXPECT_FALSE(s->description().empty()) << s->name();
    EXPECT_EQ(findSolver(s->name()), s);
  }
  EXPECT_EQ(findSolver("no-such-backend"), nullptr);
  EXPECT_TRUE(referenceSolver().capabilities().certified);
  EXPECT_EQ(referenceSolver().name(), "certified");
  EXPECT_TRUE(candidateSolver().capabilities().poseOnly);
  EXPECT_EQ(candidateSolver().name(), "vertex");
  EXPECT_TRUE(findSolver("nlopt-direct")->capabilities().global);
  EXPECT_FALSE(findSolver("nlopt-cobyla")->capabilities().derivatives);
  EXPECT_TRUE(findSolver("ipopt")->capabilities().derivatives);
}

TEST(Options, EachBackendChecksItsOwn) {
  const Solver& ipopt = *findSolver("ipopt");
  const OptionValues v = ipopt.parseOptions({{"tol", "1e-9"}, {"hessian", "limited-memory"}});
  EXPECT_EQ(v.number("tol", 1.0), 1e-9);
  EXPECT_EQ(v.number("mu_init", 0.5), 0.5);  // the backend's default when not given
  EXPECT_EQ(v.choice("hessian", "exact"), "limited-memory");
  auto refused = [&](const Solver& s, const std::map<std::string, std::string>& given,
                     const std::string& words) {
    try {
      s.parseOptions(given);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted " << given.begin()->first << "=" << given.begin()->second;
  };
  refused(ipopt, {{"xtol_rel", "1e-9"}}, "backend ipopt has no option \"xtol_rel\"");
  refused(ipopt, {{"hessian", "bfgs"}}, "one of exact, limited-memory");
  refused(ipopt, {{"tol", "small"}}, "must be a number");
  refused(ipopt, {{"tol", "-1"}}, "must be positive");
  refused(ipopt, {{"tol", "1e400"}}, "must be a number");
  refused(candidateSolver(), {{"tol", "1"}}, "(it takes none)");
  EXPECT_EQ(referenceSolver().parseOptions({{"max_boxes", "50"}}).number("max_boxes", 0), 50);
}

TEST(Options, ACoverBudgetGivenStaysFixedAndTheDefaultOneGrows) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  RunSettings run;
  const CertifyOptions byDefault = certifyOptionsOf(p, run);
  EXPECT_EQ(byDefault.cover.maxBoxes, 4096);
  EXPECT_EQ(byDefault.cover.triesPerCell, 2);
  run.options = referenceSolver().parseOptions({{"cover_boxes", "65536"}});
  const CertifyOptions given = certifyOptionsOf(p, run);
  EXPECT_EQ(given.cover.maxBoxes, 65536);
  EXPECT_EQ(given.cover.triesPerCell, 0);
}

TEST(Starts, RulesAndPoints) {
  EXPECT_EQ(parseStartRule("nominal").kind, StartRule::Kind::Nominal);
  EXPECT_EQ(parseStartRule("vertex").kind, StartRule::Kind::Vertex);
  const StartRule r = parseStartRule("random:5");
  EXPECT_EQ(r.kind, StartRule::Kind::Random);
  EXPECT_EQ(r.count, 5);
  for (const char* bad : {"random:0", "random:1.5", "random:x", "random:", "sideways"})
    EXPECT_THROW(parseStartRule(bad), std::invalid_argument) << bad;

  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const auto nominal = startingPoints(p, parseStartRule("nominal"), {});
  ASSERT_EQ(nominal.size(), 1u);
  EXPECT_EQ(nominal[0], p.box.nominalPoint());
  const Eigen::VectorXd vertex = p.box.vertex({1, -1, -1, 1});
  EXPECT_EQ(startingPoints(p, parseStartRule("vertex"), vertex)[0], vertex);
  // Without a candidate, --start vertex starts from the nominal point.
  EXPECT_EQ(startingPoints(p, parseStartRule("vertex"), {})[0], p.box.nominalPoint());
  const auto random = startingPoints(p, r, {});
  ASSERT_EQ(random.size(), 5u);
  for (const Eigen::VectorXd& x : random)
    for (int j = 0; j < p.box.size(); ++j) {
      EXPECT_GE(x[j], p.box[j].lower);
      EXPECT_LE(x[j], p.box[j].upper);
    }
  EXPECT_NE(random[0], random[1]);
  EXPECT_EQ(startingPoints(p, r, {})[3], random[3]);  // seeded: the same every run
}

TEST(ParallelFor, RunsEveryIndexOnceAndForwardsTheFirstException) {
  std::vector<std::atomic<int>> seen(100);
  parallelFor(seen.size(), [&](std::size_t k) { ++seen[k]; });
  for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
  EXPECT_THROW(parallelFor(50,
                           [](std::size_t k) {
                             if (k == 7) throw std::runtime_error("job 7 failed");
                           }),
               std::runtime_error);
  try {
    parallelFor(3, [](std::size_t) { throw std::logic_error("every job fails"); });
    ADD_FAILURE() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "every job fails");
  }
}

TEST(SolveExtrema, ReChecksTheVertexEnumerationAndKeepsItsValues) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  ExtremaQuery q;
  q.problem = &p;
  q.targets = extremaTargets(p.robot, true, true);
  const Solver& vertex = candidateSolver();
  const ExtremaAnswer a = solveExtrema(vertex, q);
  ASSERT_EQ(a.solutions.size(), q.targets.size());
  EXPECT_EQ(a.evaluations, 16);
  for (std::size_t t = 0; t < q.targets.size(); ++t) {
    const ExtremumSolution& s = a.solutions[t];
    EXPECT_TRUE(s.checked);
    if (q.targets[t].quantity.kind != QuantityKind::PoseError) {
      // The enumeration answers pose errors only: a failure that says so, never a number.
      EXPECT_EQ(s.status, SolveStatus::Failed);
      EXPECT_FALSE(s.hasPoint);
      EXPECT_NE(s.message.find("pose errors only"), std::string::npos);
      continue;
    }
    EXPECT_TRUE(s.feasible) << s.recheck;
    // The re-check's continuation from the nominal agrees with the Gray-code path's value.
    EXPECT_NEAR(s.checkedValue, s.value, 1e-12);
  }
  // model.md section 5: min dx = -0.0303122 at the vertex (1, -1, -1, 1).
  ExtremaQuery pose = q;
  pose.targets = extremaTargets(p.robot, true, false);
  const ExtremaResult r = poseExtremaOf(vertex, p, pose, solveExtrema(vertex, pose));
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.extrema[0].min.value, -0.0303122, 1e-7);
  EXPECT_EQ(r.extrema[0].min.vertex, (std::vector<int>{1, -1, -1, 1}));
}

}  // namespace
}  // namespace cdpr
