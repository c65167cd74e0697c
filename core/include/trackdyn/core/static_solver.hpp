#pragma once
// Static equilibrium (docs/model.md §3 "Initial state"): all accelerations and node rates zero with every velocity zero,
// including gaps and Hertz contact, by a semismooth Newton method with a backtracking line search. The residual is
// the right-hand side itself (the same functor the integrator uses, so statics and dynamics cannot disagree); the
// Jacobian is assembled from every substructure's and element's tangent (tangent.hpp) and solved by its structure
// (the sparse unknowns eliminated onto the rail modes). The nonsmooth points (contact opening, gaps) are handled as
// an active set: converged when the force residual is <= tol x total weight and the set of closed contacts stopped
// changing.
#include <string>

#include "trackdyn/core/rhs.hpp"

namespace trackdyn::core {

struct StaticOptions {
  double tolerance = 1e-10;   ///< residual <= tolerance x total weight [-]
  int max_iterations = 60;
  /// The reference method: the Jacobian by forward differences of the right-hand side over every unknown,
  /// factored densely (n right-hand sides and an n^3 LU per iteration: tests and bench comparisons only).
  bool finite_difference_jacobian = false;
};

struct StaticResult {
  int iterations = 0;
  double residual = 0;        ///< largest force residual [N]
  double weight = 0;          ///< reference weight [N]
};

/// Solves for the static state at time t (the vehicle where it is at t), starting from x (velocities are set to
/// zero). Throws NumericalError naming the block with the largest residual when it fails.
StaticResult solve_static(const Model& m, const Scenario& scenario, Workspace& ws, State& x, double t,
                          const StaticOptions& options = {});

class Tangent;
/// J = d(rates)/d(unknowns) at x from every substructure's and element's add_tangent (ws holds the right-hand side
/// at x; J is cleared first).
void assemble_tangent(const Model& m, const Scenario& s, const Workspace& ws, const State& x, double t, Tangent& J);

/// The reference weight of the convergence test: every mass's weight plus the dead loads [N] (at least 1 N).
double total_weight(const Model& m, const Scenario& scenario);

}  // namespace trackdyn::core
