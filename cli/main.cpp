// cdprbound: extremal positioning errors of cable-driven parallel robots with sagging cables.
// Exit status: 0 success, 1 a computation failed, 2 bad input (one line on stderr).
#include <CLI/CLI.hpp>
#include <iostream>
#include <limits>

#include "cli/Commands.hpp"
#include "problem/InputError.hpp"
#include "model/ModelError.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cdprbound: worst-case positioning errors of cable robots with sagging cables"};
  app.require_subcommand(1);
  bool json = false;
  std::string caseFile, backend = "vertex";
  std::vector<std::string> at;
  std::optional<double> alpha;
  double x = 0, z = 0, L0 = 0, EA = 0, w = 0;

  auto addCase = [&](CLI::App* cmd) {
    cmd->add_option("--case", caseFile, "case file (data/cases/*.json)")->required();
    cmd->add_flag("--json", json, "print one JSON document on stdout");
  };
  auto* ik = app.add_subcommand("ik", "nominal lengths and forces at the case's pose");
  addCase(ik);
  auto* dk = app.add_subcommand("dk", "pose and forces on the robot's branch");
  addCase(dk);
  dk->add_option("--at", at, "parameters KIND=v1,...,vn (KIND E or L0), one value per cable");
  auto* extrema = app.add_subcommand("extrema", "min and max of every pose coordinate's error");
  addCase(extrema);
  extrema->add_option("--backend", backend, "backend name (see: cdprbound backends)");
  extrema->add_option("--alpha", alpha, "accuracy asked of the extrema [m, rad]");
  cdpr::RunOptions run;
  auto addRun = [&](CLI::App* cmd) {
    cmd->add_option("--start", run.start, "nominal (default), vertex or random:N (multi-start)");
    cmd->add_option("--opt", run.opts, "key=value passed to the backend (repeatable)");
    cmd->add_option("--max-iterations", run.maxIterations, "per extremum (default 200)");
    cmd->add_option("--time-limit", run.seconds, "seconds per extremum and start (default 10)");
  };
  addRun(extrema);
  std::string compareBackends;
  auto* compare = app.add_subcommand("compare", "every backend against the certified answer");
  addCase(compare);
  compare->add_option("--backends", compareBackends, "comma-separated names (default: all)");
  std::string compareQuantities = "pose";
  compare->add_option("--quantities", compareQuantities, "pose (default), tensions or both");
  addRun(compare);
  cdpr::CertifyRequest certifyRequest;
  auto* certify = app.add_subcommand("certify", "interval-certified extrema (pose, tensions)");
  addCase(certify);
  certify->add_option("--alpha", certifyRequest.alpha, "accuracy of the pose extrema [m, rad]");
  certify->add_option("--tension-alpha", certifyRequest.tensionAlpha,
                      "accuracy of the tension extrema [N] (default 1e-3)");
  certify->add_option("--quantities", certifyRequest.quantities,
                      "what to certify: pose, tensions or pose,tensions (default pose)");
  certify->add_option("--max-boxes", certifyRequest.maxBoxes,
                      "boxes per extremum before giving up (default 20000)");
  certify->add_option("--time-limit", certifyRequest.seconds,
                      "seconds per extremum before giving up (default 120)");
  cdpr::BenchRequest benchRequest;
  auto* bench = app.add_subcommand("bench", "a whole suite through every backend, with reports");
  bench->add_option("--suite", benchRequest.suiteFile, "suite file (data/suites/*.json)")
      ->required();
  bench->add_option("--backends", benchRequest.backends, "comma-separated names (default: all)");
  bench->add_option("--out", benchRequest.out, "output directory (default bench-out)");
  bench->add_flag("--resume", benchRequest.resume, "continue an interrupted run");
  addRun(bench);
  auto* cable = app.add_subcommand("cable", "one Irvine cable: the forces at B for an end point");
  cable->add_option("--x", x, "horizontal distance from A to B [m]")->required();
  cable->add_option("--z", z, "height of B above A [m]")->required();
  cable->add_option("--L0", L0, "unstretched length [m]")->required();
  cable->add_option("--EA", EA, "axial stiffness [N]")->required();
  cable->add_option("--w", w, "weight per metre [N/m]")->required();
  cable->add_flag("--json", json, "print one JSON document on stdout");
  auto* backends = app.add_subcommand("backends", "the backend names this build has");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cdprbound: error: " << e.what() << " (see cdprbound --help)\n";
    return 2;
  }

  try {
    if (*ik) return cdpr::runInverseKinematics(caseFile, json);
    if (*dk) return cdpr::runDirectKinematics(caseFile, at, json);
    if (*extrema) return cdpr::runExtrema(caseFile, backend, alpha, run, json);
    if (*compare) return cdpr::runCompare(caseFile, compareBackends, compareQuantities, run, json);
    if (*certify) {
      certifyRequest.caseFile = caseFile;
      certifyRequest.json = json;
      return cdpr::runCertify(certifyRequest);
    }
    if (*bench) {
      benchRequest.run = run;
      return cdpr::runBench(benchRequest);
    }
    if (*cable) return cdpr::runCable(x, z, L0, EA, w, json);
    if (*backends) return cdpr::runBackends();
  } catch (const cdpr::InputError& e) {
    std::cerr << "cdprbound: error: " << e.what() << "\n";
    return 2;
  } catch (const cdpr::ModelError& e) {
    return cdpr::reportFailure(json, app.get_subcommands().front()->get_name(), e.what());
  } catch (const std::exception& e) {
    std::cerr << "cdprbound: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
