// Every backend of the registry (but the reference) on the paper's cases: the 6 pose extrema from
// the nominal point through the solver interface, each re-checked and judged against the
// certified answer (computed once per case, outside the timing). Counters: time per extremum,
// evaluations per extremum, extrema found globally. Names: Backend/<backend>/<case>.
#include <benchmark/benchmark.h>

#include <map>

#include "TestData.hpp"
#include "arena/Comparison.hpp"
#include "solvers/Recheck.hpp"
#include "solvers/registry/Registry.hpp"

namespace cdpr {
namespace {

const ExtremaProblem& problemNamed(const std::string& name) {
  static std::map<std::string, ExtremaProblem> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, test::problemOf(name)).first;
  return it->second;
}

const Certification& certifiedOf(const std::string& name) {
  static std::map<std::string, Certification> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    CertifyOptions options;
    options.alpha = problemNamed(name).alpha;
    it = cache.emplace(name, test::certify(problemNamed(name), options)).first;
  }
  return it->second;
}

void Backend(benchmark::State& state, const Solver* backend, const std::string& caseName) {
  const ExtremaProblem& p = problemNamed(caseName);
  const Certification& certified = certifiedOf(caseName);
  ExtremaQuery query;
  query.problem = &p;
  for (const CertifiedExtremum& e : certified.extrema)
    query.targets.push_back({e.quantity, e.maximize});
  long globals = 0, evaluations = 0;
  for (auto _ : state) {
    const ExtremaAnswer answer = solveExtrema(*backend, query);
    globals = 0;
    evaluations = answer.evaluations;
    for (std::size_t t = 0; t < answer.solutions.size(); ++t) {
      ComparisonRow row;
      row.target = query.targets[t];
      row.solution = answer.solutions[t];
      judge(row, certified.extrema[t], p.alpha);
      globals += row.verdict == Verdict::Global;
    }
  }
  const double extrema = static_cast<double>(certified.extrema.size());
  state.counters["per_extremum"] = benchmark::Counter(
      extrema, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["evals"] = static_cast<double>(evaluations) / extrema;
  state.counters["global"] = static_cast<double>(globals);
}

const bool registered = [] {
  for (const Solver* backend : allSolvers()) {
    if (!backend->available() || backend->capabilities().certified) continue;
    for (const char* material : {"nitrile", "nylon", "aramid"}) {
      const std::string caseName = std::string("paper-") + material + "-1kg";
      benchmark::RegisterBenchmark(
          ("Backend/" + backend->name() + "/" + material).c_str(),
          [backend, caseName](benchmark::State& s) { Backend(s, backend, caseName); })
          ->Unit(benchmark::kMillisecond);
    }
  }
  return true;
}();

}  // namespace
}  // namespace cdpr
