// cdprbound: extremal positioning errors of cable-driven parallel robots with sagging cables.
// Exit status: 0 success, 1 a computation failed, 2 bad input (one line on stderr).
#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>

#include "cli/Commands.hpp"
#include "cli/MapCommand.hpp"
#include "model/ModelError.hpp"
#include "problem/InputError.hpp"

namespace {

// Everything the sub-commands read, filled by the parser.
struct Arguments {
  bool json = false, namesOnly = false;
  std::string caseFile;
  std::vector<std::string> at;
  cdpr::RunOptions run;
  cdpr::ExtremaRequest extrema;
  cdpr::CompareRequest compare;
  cdpr::CertifyRequest certify;
  cdpr::BenchRequest bench;
  cdpr::MapCommandRequest map;
  double x = 0, z = 0, L0 = 0, EA = 0, w = 0;
  cdpr::CasprImportRequest caspr;
  std::string casprOut;
};

using Command = std::pair<CLI::App*, std::function<int()>>;

void addCase(CLI::App* cmd, Arguments& a) {
  cmd->add_option("--case", a.caseFile, "case file (data/cases/*.json)")->required();
  cmd->add_flag("--json", a.json, "print one JSON document on stdout");
}

void addRun(CLI::App* cmd, Arguments& a) {
  cmd->add_option("--start", a.run.start, "nominal (default), vertex or random:N (multi-start)");
  cmd->add_option("--opt", a.run.opts, "key=value passed to the backend (repeatable)");
  cmd->add_option("--max-iterations", a.run.maxIterations, "per extremum (default 200)");
  cmd->add_option("--time-limit", a.run.seconds,
                  "seconds per extremum, all starts together (default 10)");
}

std::vector<Command> kinematicsCommands(CLI::App& app, Arguments& a) {
  auto* ik = app.add_subcommand("ik", "nominal lengths and forces at the case's pose");
  addCase(ik, a);
  auto* dk = app.add_subcommand("dk", "pose and forces on the robot's branch");
  addCase(dk, a);
  dk->add_option("--at", a.at,
                 "parameters KIND=v1,...,vn (E, L0, platform_mass, external_wrench, winches, "
                 "attachments, center_of_mass, linear_density, ik_closure)");
  auto* cable = app.add_subcommand("cable", "one Irvine cable: the forces at B for an end point");
  cable->add_option("--x", a.x, "horizontal distance from A to B [m]")->required();
  cable->add_option("--z", a.z, "height of B above A [m]")->required();
  cable->add_option("--L0", a.L0, "unstretched length [m]")->required();
  cable->add_option("--EA", a.EA, "axial stiffness [N]")->required();
  cable->add_option("--w", a.w, "weight per metre [N/m]")->required();
  cable->add_flag("--json", a.json, "print one JSON document on stdout");
  auto* caspr = app.add_subcommand("import-caspr", "a robot file from a CASPR model (XML)");
  cdpr::CasprImportRequest& r = a.caspr;
  caspr->add_option("--bodies", r.bodiesFile, "CASPR's *_bodies.xml (one rigid link)")->required();
  caspr->add_option("--cables", r.cablesFile, "CASPR's *_cables.xml")->required();
  caspr->add_option("--cable-set", r.cableSet, "the cable set's id (default: the file's default)");
  caspr->add_option("--name", r.name, "the robot's name (default: the link's)");
  caspr->add_option("--diameter", r.diameter, "cable diameter [m]")->required();
  caspr->add_option("--linear-density", r.linearDensity, "cable mass per metre [kg/m]")->required();
  caspr->add_option("--E", r.youngModulus, "cable Young modulus [Pa]")->required();
  caspr->add_option("--out", a.casprOut, "robot file to write (default: stdout)");
  return {{caspr, [&a] { return cdpr::runImportCaspr(a.caspr, a.casprOut); }},
          {ik, [&a] { return cdpr::runInverseKinematics(a.caseFile, a.json); }},
          {dk, [&a] { return cdpr::runDirectKinematics(a.caseFile, a.at, a.json); }},
          {cable, [&a] { return cdpr::runCable(a.x, a.z, a.L0, a.EA, a.w, a.json); }}};
}

std::vector<Command> extremaCommands(CLI::App& app, Arguments& a) {
  auto* extrema = app.add_subcommand("extrema", "min and max of every pose coordinate's error");
  addCase(extrema, a);
  extrema->add_option("--backend", a.extrema.backend, "backend name (see: cdprbound backends)");
  extrema->add_option("--alpha", a.extrema.alpha, "accuracy asked of the extrema [m, rad]");
  addRun(extrema, a);
  auto* certify = app.add_subcommand("certify", "interval-certified extrema (pose, tensions)");
  addCase(certify, a);
  cdpr::CertifyRequest& c = a.certify;
  certify->add_option("--alpha", c.alpha, "accuracy of the pose extrema [m, rad]");
  certify->add_option("--tension-alpha", c.tensionAlpha,
                      "accuracy of the tension extrema [N] (default 1e-3)");
  certify->add_option("--quantities", c.quantities,
                      "what to certify: pose, tensions or pose,tensions (default pose)");
  certify->add_option("--cover-boxes", c.coverBoxes,
                      "tubes the cover of the branch may try (default 4096 and two more for "
                      "every cell it proves)");
  certify->add_option("--cover-time-limit", c.coverSeconds,
                      "seconds the cover of the branch may take (default 60)");
  certify->add_option("--max-boxes", c.maxBoxes,
                      "boxes per extremum before giving up (default 20000)");
  certify->add_option("--time-limit", c.seconds,
                      "seconds per extremum before giving up (default 120)");
  return {{extrema,
           [&a] {
             a.extrema.run = a.run;
             return cdpr::runExtrema(a.caseFile, a.extrema, a.json);
           }},
          {certify, [&a] { return cdpr::runCertify(a.caseFile, a.certify, a.json); }}};
}

std::vector<Command> arenaCommands(CLI::App& app, Arguments& a) {
  auto* compare = app.add_subcommand("compare", "every backend against the certified answer");
  addCase(compare, a);
  compare->add_option("--backends", a.compare.backends, "comma-separated names (default: all)");
  compare->add_option("--quantities", a.compare.quantities, "pose (default), tensions or both");
  addRun(compare, a);
  auto* bench = app.add_subcommand("bench", "a whole suite through every backend, with reports");
  cdpr::BenchRequest& b = a.bench;
  bench->add_option("--suite", b.suiteFile, "suite file (data/suites/*.json)")->required();
  bench->add_option("--backends", b.backends, "comma-separated names (default: all)");
  bench->add_option("--out", b.out, "output directory (default bench-out)");
  bench->add_flag("--resume", b.resume, "continue an interrupted run");
  addRun(bench, a);
  auto* map = app.add_subcommand("map", "worst-case maps over a grid of poses");
  cdpr::MapCommandRequest& m = a.map;
  map->add_option("--case", m.caseFile, "case file: robot, box, closure, the fixed pose");
  map->add_option("--grid", m.grid, "COORDINATE=LO:HI:N,... (e.g. x=-0.3:0.3:20,z=-0.4:0:20)");
  map->add_option("--quantities", m.quantities, "pose (default), tensions or pose,tensions");
  map->add_option("--backend", m.backend, "certified (default), vertex or any backend's name");
  map->add_option("--alpha", m.alpha, "accuracy of the pose extrema [m, rad]");
  map->add_option("--out", m.out, "output directory (default map-out)");
  map->add_flag("--resume", m.resume, "skip the poses the directory holds already");
  map->add_option("--shard", m.shard, "I/N: this process does share I of N (0-based)");
  map->add_option("--merge", m.merge, "join the shares in these directories into --out");
  addRun(map, a);
  auto* backends = app.add_subcommand("backends", "the backends: what each is, and if built");
  backends->add_flag("--names", a.namesOnly, "the names alone, one a line (for scripts)");
  return {{compare,
           [&a] {
             a.compare.run = a.run;
             return cdpr::runCompare(a.caseFile, a.compare, a.json);
           }},
          {bench,
           [&a] {
             a.bench.run = a.run;
             return cdpr::runBench(a.bench);
           }},
          {map,
           [&a] {
             a.map.run = a.run;
             return cdpr::runMapCommand(a.map);
           }},
          {backends, [&a] { return cdpr::runBackends(a.namesOnly); }}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cdprbound: worst-case positioning errors of cable robots with sagging cables"};
  app.require_subcommand(1);
  Arguments a;
  std::vector<Command> commands;
  for (auto add : {kinematicsCommands, extremaCommands, arenaCommands})
    for (Command& c : add(app, a)) commands.push_back(std::move(c));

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
    for (const auto& [cmd, run] : commands)
      if (*cmd) return run();
  } catch (const cdpr::InputError& e) {
    std::cerr << "cdprbound: error: " << e.what() << "\n";
    return 2;
  } catch (const cdpr::ModelError& e) {
    return cdpr::reportFailure(a.json, app.get_subcommands().front()->get_name(), e.what());
  } catch (const std::exception& e) {
    std::cerr << "cdprbound: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
