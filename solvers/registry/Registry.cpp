#include "solvers/registry/Registry.hpp"

#include <memory>

#include "model/ModelError.hpp"
#include "solvers/certified/CertifiedSolver.hpp"
#include "solvers/vertex/VertexSolver.hpp"
#ifdef CDPR_WITH_IPOPT
#include "solvers/ipopt/IpoptBackend.hpp"
#endif
#ifdef CDPR_WITH_NLOPT
#include "solvers/nlopt/NloptBackends.hpp"
#endif
#ifdef CDPR_WITH_CERES
#include "solvers/ceres/CeresBackend.hpp"
#endif

namespace cdpr {

namespace {

// A backend whose library was not found when this build was configured.
class UnavailableSolver : public Solver {
 public:
  UnavailableSolver(std::string name, std::string description)
      : Solver(std::move(name), std::move(description), localOptimiser(true)) {}
  bool available() const override { return false; }
  ExtremaAnswer solve(const ExtremaQuery&) const override {
    throw ModelError("backend " + name() + " is not in this build");
  }
};

std::vector<std::unique_ptr<Solver>> makeAll() {
  std::vector<std::unique_ptr<Solver>> all;
  all.push_back(makeVertexSolver());
  all.push_back(makeCertifiedSolver());
#ifdef CDPR_WITH_IPOPT
  all.push_back(makeIpoptSolver());
#else
  all.push_back(std::make_unique<UnavailableSolver>("ipopt", "Ipopt interior point, full space"));
#endif
#ifdef CDPR_WITH_NLOPT
  for (auto& s : makeNloptSolvers()) all.push_back(std::move(s));
#else
  for (const char* name :
       {"nlopt-slsqp", "nlopt-lbfgs", "nlopt-mma", "nlopt-cobyla", "nlopt-direct"})
    all.push_back(std::make_unique<UnavailableSolver>(name, "NLopt"));
#endif
#ifdef CDPR_WITH_CERES
  all.push_back(makeCeresSolver());
#else
  all.push_back(std::make_unique<UnavailableSolver>("ceres", "Ceres bounded least squares"));
#endif
  return all;
}

const std::vector<std::unique_ptr<Solver>>& owned() {
  static const std::vector<std::unique_ptr<Solver>> all = makeAll();
  return all;
}

}  // namespace

const std::vector<const Solver*>& allSolvers() {
  static const std::vector<const Solver*> list = [] {
    std::vector<const Solver*> l;
    for (const auto& s : owned()) l.push_back(s.get());
    return l;
  }();
  return list;
}

const Solver* findSolver(const std::string& name) {
  for (const Solver* s : allSolvers())
    if (s->name() == name) return s;
  return nullptr;
}

const Solver& referenceSolver() {
  for (const Solver* s : allSolvers())
    if (s->capabilities().certified) return *s;
  throw ModelError("no certified backend in this build");
}

const Solver& candidateSolver() { return *owned().front(); }  // makeAll makes it first

}  // namespace cdpr
