// Ipopt (3.11) formulation of one extremum, `ipopt`: full space, the unknowns u (scaled) and the
// box coordinates (scaled to [0, 1]) together, H(u; p) = 0 as equality constraints with the
// model's exact Jacobian, Fx >= 0 as bounds. The Hessian of the Lagrangian is exact (the model's
// second derivatives) or, with --opt hessian=limited-memory, quasi-Newton. Ipopt 3.11 has no
// wall-time option: the time limit is enforced from its intermediate callback. Ipopt is not
// safe to run from two threads at once: calls are serialised.
// Options: tol, acceptable_tol, mu_init (numbers), hessian (exact | limited-memory).
#pragma once

#include <memory>

#include "solvers/Solver.hpp"

namespace cdpr {

std::unique_ptr<Solver> makeIpoptSolver();

}  // namespace cdpr
