// NLopt (2.7) formulations of one extremum:
//   nlopt-slsqp   full space: unknowns u and box coordinates together, H(u; p) = 0 as equality
//                 constraints with the model's exact Jacobian, Fx >= 0 as bounds (SLSQP may
//                 report success at an infeasible point: the re-check decides);
//   nlopt-lbfgs,  reduced space: box coordinates only, u(p) by the project's continuation,
//   nlopt-mma     gradient by the implicit function theorem (BranchEvaluator);
//   nlopt-cobyla  reduced space, derivative-free;
//   nlopt-direct  reduced space, global (DIRECT-L), derivative-free.
// The box coordinates are scaled to [0, 1]. Options: xtol_rel, ftol_rel (numbers).
#pragma once

#include <memory>
#include <vector>

#include "solvers/Solver.hpp"

namespace cdpr {

std::vector<std::unique_ptr<Solver>> makeNloptSolvers();

}  // namespace cdpr
