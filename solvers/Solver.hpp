// The one interface of every backend that answers extrema over the uncertainty box: the vertex
// enumeration, the interval certifier and the optimisation backends alike. A backend says what it
// is (name, description, capabilities), which --opt keys it takes (and checks their values
// itself), and answers a query: some targets (quantity and sense) of one problem. solveExtrema
// (Recheck.hpp) runs it and re-checks every answer, whatever the backend said.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "certify/Certifier.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/Quantity.hpp"
#include "solvers/Options.hpp"

namespace cdpr {

// What a backend is, so that callers ask for a property instead of a name.
struct Capabilities {
  bool global = false;       // searches the whole box for the global extremum
  bool certified = false;    // proves its answer: the reference of compare and bench
  bool derivatives = false;  // uses the model's derivatives
  bool poseOnly = false;     // answers pose errors only, not tensions
  bool usesStarts = false;   // starts from points (--start): the optimisers
  // Its values are the branch's own (the project's continuation or proof): reported as they are,
  // where another backend's value is replaced by the re-check's.
  bool exactValues = false;
};

// An optimiser that searches from its start for a local extremum.
inline Capabilities localOptimiser(bool usesDerivatives) {
  Capabilities c;
  c.derivatives = usesDerivatives;
  c.usesStarts = true;
  return c;
}

enum class SolveStatus { Converged, IterationLimit, TimeLimit, Failed };
const char* statusName(SolveStatus s);

struct SolveLimits {
  int iterations = 200;  // the backend's iterations (evaluations for derivative-free methods)
  double seconds = 10;   // wall time per extremum, all its starts together (Starts.hpp)
};

// Where an optimisation starts: the box's nominal point, the candidate of the query for that
// target (the vertex enumeration's), or N seeded random points of the box (the best feasible
// answer is kept).
struct StartRule {
  enum class Kind { Nominal, Vertex, Random } kind = Kind::Nominal;
  int count = 1;
};

// How a backend is run: starts, options (checked by the backend), limits.
struct RunSettings {
  StartRule start;
  OptionValues options;
  SolveLimits limits;
};

// Boxes of at most this many parameters are seeded with the vertex enumeration's candidates:
// their 2^n vertices stay cheap (4096 continuations).
constexpr int kSeedingParameters = 12;

// Some extrema of one problem.
struct ExtremaQuery {
  const ExtremaProblem* problem = nullptr;
  std::vector<Target> targets;
  RunSettings run;
  // Known points of the box, one per target or none (empty vectors where a target has none):
  // the starts of --start vertex, the certified search's seeds.
  std::vector<Eigen::VectorXd> candidates;
};

// One extremum, as the optimisation backends are asked.
struct ExtremumQuery {
  const ExtremaProblem* problem = nullptr;
  Quantity quantity;
  bool maximize = false;
  Eigen::VectorXd start;  // box coordinates (ParameterBox order)
  SolveLimits limits;
  OptionValues options;
};

// Counted by the interface's own callbacks, never taken from the backend.
struct Evaluations {
  long objective = 0, gradient = 0, constraints = 0, jacobian = 0, hessian = 0;
  long branch = 0;  // solutions of the branch (direct kinematics by continuation)
  void add(const Evaluations& o);
};

struct ExtremumSolution {
  SolveStatus status = SolveStatus::Failed;
  std::string code;     // the backend's own return code
  std::string message;  // why it failed, or what cut the search short of its starts
  bool hasPoint = false;
  Eigen::VectorXd point;  // box coordinates
  Eigen::VectorXd u;      // scaled unknowns, when the formulation carries them (full space)
  double value = 0;       // the backend's own value of the quantity there
  int iterations = 0;
  Evaluations evaluations;
  double seconds = 0;
  // The interface's re-check (Recheck.hpp): whatever the backend said.
  bool checked = false;
  bool feasible = false;
  std::string recheck;      // why not feasible
  double checkedValue = 0;  // the quantity on the robot's branch at the point
};

struct ExtremaAnswer {
  std::vector<ExtremumSolution> solutions;  // one per target, in the query's order
  double seconds = 0;                       // wall time of the whole query
  long evaluations = 0;                     // points of the box where the branch was solved
  std::shared_ptr<const Certification> certification;  // the proof, from a certified backend
};

class Solver {
 public:
  Solver(std::string name, std::string description, Capabilities capabilities,
         std::vector<OptionSpec> options = {});
  virtual ~Solver() = default;

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  const Capabilities& capabilities() const { return capabilities_; }
  const std::vector<OptionSpec>& options() const { return options_; }
  // False for a backend that this build was made without: listed, never run.
  virtual bool available() const { return true; }

  // The --opt values checked against what this backend takes; throws std::invalid_argument
  // naming the key and the problem.
  OptionValues parseOptions(const std::map<std::string, std::string>& given) const;

  // Every target of the query, not yet re-checked (solveExtrema does it). Throws only for
  // programming errors; a failure is a solution's status.
  virtual ExtremaAnswer solve(const ExtremaQuery& query) const = 0;

 private:
  std::string name_, description_;
  Capabilities capabilities_;
  std::vector<OptionSpec> options_;
};

// Optimisation backends: one extremum at a time, from every start of the rule, the best feasible
// answer kept.
class ExtremumSolver : public Solver {
 public:
  using Solver::Solver;
  // One extremum from query.start, honouring query.limits; counts what it evaluates.
  virtual ExtremumSolution solveOne(const ExtremumQuery& query) const = 0;
  ExtremaAnswer solve(const ExtremaQuery& query) const override;
};

}  // namespace cdpr
