// Values written on the command line, checked once, into what the library takes: backend names,
// the run settings of the backends (each backend checks its own --opt keys), comma lists, the
// quantities and `dk --at`. Every error is an InputError naming the option.
#pragma once

#include <string>
#include <vector>

#include "model/SquareSystem.hpp"
#include "solvers/Solver.hpp"

namespace cdpr {

// How the backends are run, as typed.
struct RunOptions {
  std::string start = "nominal";  // nominal, vertex, random:N
  std::vector<std::string> opts;  // key=value, checked by every backend it goes to
  int maxIterations = 200;
  double seconds = 10;  // per extremum and start
};

// The items of "a,b,c"; an empty item is refused.
std::vector<std::string> commaList(const std::string& text, const std::string& option);

// A backend of the registry that this build has.
const Solver& solverNamed(const std::string& name, const std::string& option);

// The settings, with the --opt values checked by each of the backends.
RunSettings runSettings(const RunOptions& o, const std::vector<const Solver*>& backends);

// --quantities: pose, tensions or both.
struct QuantityChoice {
  bool pose = false, tensions = false;
};
QuantityChoice parseQuantities(const std::string& text);

// Every --at KIND=v1,...,vn over the given parameters, each kind once: E or L0 (one positive value
// per cable), platform_mass (one, in kg) or external_wrench (one per component of the wrench, in
// the order Fx, Fz, My planar or Fx, Fy, Fz, Mx, My, Mz spatial; N, N m), ..., and ik_closure
// (one value per closure entry of a redundant robot, [N] or [m]), whose values go to `closure`
// (the member of the IK family they name is the caller's to find; without `closure`, refused).
void applyAt(const std::vector<std::string>& specs, const Robot& robot, CableParameters& p,
             std::vector<double>* closure = nullptr);

// A positive finite number of an option (alpha, time limits).
double positiveOption(double value, const std::string& option);

}  // namespace cdpr
