// Each optimisation backend on the paper's cases: the 6 pose extrema from the nominal point,
// each re-checked and judged against the certified answer (computed once per case, outside the
// timing). Counters: time per extremum, evaluations per extremum, extrema found globally.
#include <benchmark/benchmark.h>

#include <map>

#include "io/CaseFile.hpp"
#include "problem/BuildProblem.hpp"
#include "solvers/Comparison.hpp"
#include "solvers/Recheck.hpp"

namespace cdpr {
namespace {

const ExtremaProblem& problemNamed(const std::string& name) {
  static std::map<std::string, ExtremaProblem> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache
             .emplace(name, buildProblem(
                                loadCase(std::string(CDPR_DATA_DIR) + "/cases/" + name + ".json")))
             .first;
  return it->second;
}

const Certification& certifiedOf(const std::string& name) {
  static std::map<std::string, Certification> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    CertifyOptions options;
    options.alpha = problemNamed(name).alpha;
    it = cache.emplace(name, certifyExtrema(problemNamed(name), options)).first;
  }
  return it->second;
}

void Backend(benchmark::State& state, const char* backendName, const char* caseName) {
  const ExtremaProblem& p = problemNamed(caseName);
  const Certification& certified = certifiedOf(caseName);
  const ExtremumBackend& backend = *findBackend(backendName)->extremum;
  long globals = 0, evaluations = 0, runs = 0;
  for (auto _ : state) {
    globals = evaluations = 0;
    for (const CertifiedExtremum& reference : certified.extrema) {
      ExtremumQuery q;
      q.problem = &p;
      q.quantity = reference.quantity;
      q.maximize = reference.maximize;
      q.start = p.box.nominalPoint();
      ComparisonRow row;
      row.maximize = reference.maximize;
      row.solution = solveExtremum(backend, q);
      classify(row, reference, p.alpha);
      globals += row.status == "global";
      evaluations += row.solution.evaluations.objective + row.solution.evaluations.branch;
    }
    ++runs;
  }
  const double extrema = static_cast<double>(certified.extrema.size());
  state.counters["per_extremum"] = benchmark::Counter(
      extrema, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["evals"] = static_cast<double>(evaluations) / extrema;
  state.counters["global"] = static_cast<double>(globals);
}

#define CDPR_BACKEND_BENCHMARKS(backend, tag)                             \
  BENCHMARK_CAPTURE(Backend, tag##_nitrile, backend, "paper-nitrile-1kg") \
      ->Unit(benchmark::kMillisecond);                                    \
  BENCHMARK_CAPTURE(Backend, tag##_nylon, backend, "paper-nylon-1kg")     \
      ->Unit(benchmark::kMillisecond);                                    \
  BENCHMARK_CAPTURE(Backend, tag##_aramid, backend, "paper-aramid-1kg")   \
      ->Unit(benchmark::kMillisecond)

CDPR_BACKEND_BENCHMARKS("ipopt", ipopt);
CDPR_BACKEND_BENCHMARKS("nlopt-slsqp", slsqp);
CDPR_BACKEND_BENCHMARKS("nlopt-lbfgs", lbfgs);
CDPR_BACKEND_BENCHMARKS("nlopt-mma", mma);
CDPR_BACKEND_BENCHMARKS("nlopt-cobyla", cobyla);
CDPR_BACKEND_BENCHMARKS("nlopt-direct", direct);
CDPR_BACKEND_BENCHMARKS("ceres", ceres);

}  // namespace
}  // namespace cdpr
