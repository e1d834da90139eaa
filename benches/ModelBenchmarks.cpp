// Speed of the model and of the vertex enumeration (goals: nitrile 16 vertices < 1 ms, CoGiRo
// 256 vertices < 50 ms on the 2-core machine). Run: build/benches/cdpr_benchmarks
#include <benchmark/benchmark.h>

#include "TestData.hpp"
#include "certify/BranchCover.hpp"
#include "certify/BranchTube.hpp"
#include "certify/Krawczyk.hpp"
#include "certify/MonotoneCell.hpp"
#include "certify/PoseCell.hpp"
#include "kinematics/Continuation.hpp"
#include "kinematics/DirectKinematics.hpp"
#include "model/IrvineCable.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

using test::problemOf;

void IrvineEndPoint(benchmark::State& state) {
  double Fx = 11.1, Fz = -20.0;
  for (auto _ : state) {
    const auto p = irvineEndPoint(Fx, Fz, 1.39, 141.4, 2.177);
    benchmark::DoNotOptimize(p);
    Fx += 1e-12;
  }
}
BENCHMARK(IrvineEndPoint);

void SquareSystemLinearize(benchmark::State& state, const char* name) {
  const ExtremaProblem p = problemOf(name);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u = system.toScaled(p.nominal.configuration);
  Eigen::VectorXd H;
  Eigen::MatrixXd Hu, Hp;
  for (auto _ : state) {
    system.linearize(u, p.nominal.parameters, H, Hu, &Hp);
    benchmark::DoNotOptimize(Hu.data());
  }
}
BENCHMARK_CAPTURE(SquareSystemLinearize, planar, "paper-nitrile-1kg");
BENCHMARK_CAPTURE(SquareSystemLinearize, spatial, "cogiro8-dyneema-E");

// One DK solve: damped Newton from the nominal solution to E = 0.8 E on every cable.
void DirectKinematicsSolve(benchmark::State& state, const char* name) {
  const ExtremaProblem p = problemOf(name);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  CableParameters soft = p.nominal.parameters;
  for (auto& E : soft.E) E *= 0.8;
  for (auto _ : state) {
    Eigen::VectorXd u = u0;
    const NewtonReport r = solveDirectKinematics(system, soft, u);
    if (!r.converged) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK_CAPTURE(DirectKinematicsSolve, planar, "paper-nitrile-1kg")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DirectKinematicsSolve, spatial, "cogiro8-dyneema-E")
    ->Unit(benchmark::kMicrosecond);

// One certified-step continuation over the same change.
void ContinuationMove(benchmark::State& state, const char* name) {
  const ExtremaProblem p = problemOf(name);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  CableParameters soft = p.nominal.parameters;
  soft.E[0] *= 0.8;
  for (auto _ : state) {
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, soft);
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK_CAPTURE(ContinuationMove, planar, "paper-nitrile-1kg")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ContinuationMove, spatial, "cogiro8-dyneema-E")->Unit(benchmark::kMicrosecond);

void VertexEnumeration(benchmark::State& state, const char* name) {
  const ExtremaProblem p = problemOf(name);
  for (auto _ : state) {
    const ExtremaResult r = enumerateVertices(p);
    benchmark::DoNotOptimize(r.extrema.data());
  }
  state.counters["vertices"] = static_cast<double>(1 << p.box.size());
}
BENCHMARK_CAPTURE(VertexEnumeration, nitrile16, "paper-nitrile-1kg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VertexEnumeration, nylon16, "paper-nylon-1kg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VertexEnumeration, aramid16, "paper-aramid-1kg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VertexEnumeration, aramidL0_1cm, "paper-aramid-L0-0.01-100kg")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VertexEnumeration, aramidL0_2cm, "paper-aramid-L0-0.02-100kg")
    ->Unit(benchmark::kMillisecond);
// 32 vertices, each with its family member (reached by continuation, kept once reached).
BENCHMARK_CAPTURE(VertexEnumeration, ikFamily32, "paper-nitrile-ik-family")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VertexEnumeration, cogiro256, "cogiro8-dyneema-E")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VertexEnumeration, cogiroL0_1mm, "cogiro8-dyneema-L0-1mm")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VertexEnumeration, cogiroL0_2mm, "cogiro8-dyneema-L0-2mm")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VertexEnumeration, winches256, "paper-nitrile-winches-1mm")
    ->Unit(benchmark::kMillisecond);
// CoGiRo's 16 parameters, E 5 % and L0 +-1 mm: 65536 vertices, one run taking seconds.
BENCHMARK_CAPTURE(VertexEnumeration, cogiroE5L0_1mm, "cogiro8-dyneema-E5-L0-1mm")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(VertexEnumeration, cogiroE10L0_1mm, "cogiro8-dyneema-E10-L0-1mm")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// The vertices of E with L0 +-5 mm (256): the price of that box's proof is measured against it.
BENCHMARK_CAPTURE(VertexEnumeration, nitrileEL0_5mm, "paper-nitrile-E-L0-5mm")
    ->Unit(benchmark::kMillisecond);

// One Krawczyk proof (with its tightening) of the nominal solution at the nominal parameters.
void KrawczykProof(benchmark::State& state, const char* name) {
  const ExtremaProblem p = problemOf(name);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u = system.toScaled(p.nominal.configuration);
  const IntervalParameters P = pointParameters(p.nominal.parameters);
  for (auto _ : state) {
    const auto r = encloseSolutions(system, u, P);
    if (!r) state.SkipWithError("not proven");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK_CAPTURE(KrawczykProof, planar, "paper-nitrile-1kg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(KrawczykProof, spatial, "cogiro8-dyneema-E")->Unit(benchmark::kMillisecond);

// One tube proof of the branch over a box of E (every cable in [(1 - r) E, E]), around the
// solution at the box's centre, and the enclosure of du/dp on it.
void BranchTubeProof(benchmark::State& state, const char* name, double r) {
  const ExtremaProblem p = problemOf(name);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  IntervalParameters P = pointParameters(p.nominal.parameters);
  for (auto& E : P.E) E = Interval((1 - r) * E.lo, E.lo);
  const Eigen::VectorXd uMid = continueBranch(system, u0, p.nominal.parameters, midpoint(P));
  for (auto _ : state) {
    const auto tube = proveTube(system, P, uMid);
    if (!tube) state.SkipWithError("not proven");
    const auto Y = sensitivityEnclosure(*tube, P);
    if (!Y) state.SkipWithError("sensitivity not proven");
    benchmark::DoNotOptimize(Y);
  }
}
BENCHMARK_CAPTURE(BranchTubeProof, nitrile2pct, "paper-nitrile-1kg", 0.02)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BranchTubeProof, aramid5pct, "paper-aramid-1kg", 0.05)
    ->Unit(benchmark::kMillisecond);

// The central part (that fraction of every side) of a case's box, and the branch at its centre.
struct CentralBox {
  CentralBox(const char* name, double fraction)
      : problem(problemOf(name)),
        system(problem.robot, problem.nominal.scaling),
        P(parametersOf(problem, problem.box.centralSides<Interval>(fraction))),
        u(continueBranch(system, system.toScaled(problem.nominal.configuration),
                         problem.nominal.parameters, midpoint(P))) {}
  const ExtremaProblem problem;
  const SquareSystem system;
  const IntervalParameters P;
  const Eigen::VectorXd u;
};

// The two proofs of the branch over the central part (that fraction of every side) of a case's
// length box, and the pose-only cell's du/dp: where both prove, and where only the cell does.
void CentralBoxProof(benchmark::State& state, const char* name, double fraction, bool poseOnly) {
  const CentralBox c(name, fraction);
  const SquareSystem& system = c.system;
  const IntervalParameters& P = c.P;
  const Eigen::VectorXd& u = c.u;
  for (auto _ : state) {
    if (poseOnly) {
      const auto cell = provePoseCell(system, P, u);
      if (!cell) state.SkipWithError("not proven");
      const auto Y = poseSensitivity(system, *cell, P);
      if (!Y) state.SkipWithError("sensitivity not proven");
      benchmark::DoNotOptimize(Y);
    } else {
      const auto tube = proveTube(system, P, u);
      if (!tube) state.SkipWithError("not proven");
      benchmark::DoNotOptimize(tube);
    }
  }
}
BENCHMARK_CAPTURE(CentralBoxProof, cogiroL0tube10pct, "cogiro8-dyneema-L0-2mm", 0.1, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(CentralBoxProof, cogiroL0pose10pct, "cogiro8-dyneema-L0-2mm", 0.1, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(CentralBoxProof, cogiroL0pose30pct, "cogiro8-dyneema-L0-2mm", 0.3, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(CentralBoxProof, cogiroL0pose45pct, "cogiro8-dyneema-L0-2mm", 0.45, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(CentralBoxProof, aramidL0pose1pct, "paper-aramid-L0-0.01-100kg", 0.01, true)
    ->Unit(benchmark::kMillisecond);

// The monotone pose cell on the central part of a case's box: the branch proven where the forces
// range over orders of magnitude (against VertexEnumeration/aramidL0_1cm, its price).
void MonotoneCellProof(benchmark::State& state, const char* name, double fraction) {
  const CentralBox c(name, fraction);
  const SquareSystem& system = c.system;
  const IntervalParameters& P = c.P;
  const Eigen::VectorXd& u = c.u;
  for (auto _ : state) {
    const auto cell = proveMonotoneCell(system, P, u);
    if (!cell) state.SkipWithError("not proven");
    benchmark::DoNotOptimize(cell);
  }
}
// The paper's Table III box, aramid at 100 kg with every L0 +-1 cm, whole.
BENCHMARK_CAPTURE(MonotoneCellProof, tableIII_1cm, "paper-aramid-L0-0.01-100kg", 1.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The same at +-2 cm, whole and the central half of every side.
BENCHMARK_CAPTURE(MonotoneCellProof, tableIII_2cm, "paper-aramid-L0-0.02-100kg", 1.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(MonotoneCellProof, tableIII_2cm_half, "paper-aramid-L0-0.02-100kg", 0.5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The certified extrema of every pose coordinate (6 for the planar cases): cover, searches and
// all, with the statistics of the last run.
void Certification(benchmark::State& state, const char* name) {
  const ExtremaProblem p = problemOf(name);
  CertifyOptions options;
  options.alpha = p.alpha;
  cdpr::Certification c;
  const std::vector<Target> targets = extremaTargets(p.robot, true, false);
  for (auto _ : state) {
    // The seeds are part of the certification's time, as in `cdprbound certify`.
    const std::vector<Eigen::VectorXd> seeds = vertexSeeds(p, targets);
    c = certifyExtrema(p, targets, options, seeds);
    for (const auto& e : c.extrema)
      if (!e.certified) state.SkipWithError(("not certified: " + e.reason).c_str());
  }
  long boxes = 0, monotone = 0, pruned = 0, bisections = 0;
  for (const auto& e : c.extrema) {
    boxes += e.search.stats.boxes;
    monotone += e.search.stats.monotoneFixes;
    pruned += e.search.stats.pruned;
    bisections += e.search.stats.bisections;
  }
  state.counters["tubes_tried"] = static_cast<double>(c.cover.tubesTried);
  state.counters["cells"] = static_cast<double>(c.cover.cells.size());
  state.counters["boxes"] = static_cast<double>(boxes);
  state.counters["monotone"] = static_cast<double>(monotone);
  state.counters["pruned"] = static_cast<double>(pruned);
  state.counters["bisections"] = static_cast<double>(bisections);
}
BENCHMARK_CAPTURE(Certification, nitrile, "paper-nitrile-1kg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, nylon, "paper-nylon-1kg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, aramid, "paper-aramid-1kg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, nitrileL0_001, "paper-nitrile-L0-0.01-1kg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, nitrileL0_002, "paper-nitrile-L0-0.02-1kg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Each uncertainty kind beyond E and L0 alone on the paper's robot, then a mixture of them.
BENCHMARK_CAPTURE(Certification, load, "paper-nitrile-load")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, winches, "paper-nitrile-winches-1mm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, attachments, "paper-nitrile-attachments-1mm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, centreOfMass, "paper-nitrile-com-2mm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, density, "paper-nitrile-mu-5pct")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, geometry, "paper-nitrile-geometry")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Regions of nominal states: E over rest lengths up to 1 cm longer; E and +-1 mm encoder errors
// over rest lengths +-5 mm (12 coordinates); a box of E and L0 alone for comparison, the cover
// being made over the same kind of box.
BENCHMARK_CAPTURE(Certification, region1cm, "paper-nitrile-region-1cm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, regionWithL0, "paper-nitrile-region-L0")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Certification, nitrileEL0_5mm, "paper-nitrile-E-L0-5mm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The paper's Table III box, aramid at 100 kg with every L0 +-1 cm: one monotone cell, its pieces
// narrowed by the searches (against VertexEnumeration/aramidL0_1cm).
BENCHMARK_CAPTURE(Certification, tableIII_1cm, "paper-aramid-L0-0.01-100kg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
// The same at +-2 cm, where both lower cables hang on their weight over part of the box (against
// VertexEnumeration/aramidL0_2cm).
BENCHMARK_CAPTURE(Certification, tableIII_2cm, "paper-aramid-L0-0.02-100kg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
// CoGiRo's Dyneema cables with every L0 +-1 mm, proven in the pose alone (against
// VertexEnumeration/cogiroL0_1mm).
BENCHMARK_CAPTURE(Certification, cogiroL0_1mm, "cogiro8-dyneema-L0-1mm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The same with every L0 +-2 mm, thousands of cells, within the default budget that grows with the
// cells proven (against VertexEnumeration/cogiroL0_2mm); one run takes seconds.
BENCHMARK_CAPTURE(Certification, cogiroL0_2mm, "cogiro8-dyneema-L0-2mm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
// CoGiRo's moduli and lengths together, 16 parameters (against VertexEnumeration/cogiroE5L0_1mm;
// its seeds are the gradient's vertices, not the enumeration's).
BENCHMARK_CAPTURE(Certification, cogiroE5L0_1mm, "cogiro8-dyneema-E5-L0-1mm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The same with E 10 %, hundreds of cells: one run takes seconds.
BENCHMARK_CAPTURE(Certification, cogiroE10L0_1mm, "cogiro8-dyneema-E10-L0-1mm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
// The IK family with Fz_1 in [-20, -19] N under E in [0.8 E, E]: each cell's lengths enclosed by
// a proof of the IK system; against the box at its start member alone (paper-nitrile-1kg).
BENCHMARK_CAPTURE(Certification, ikFamily1N, "paper-nitrile-ik-family-1N")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace cdpr
