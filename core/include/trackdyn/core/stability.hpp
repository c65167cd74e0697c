#pragma once
// The largest stable step of the explicit rk4 integrator (docs/model.md §3 "Integration"), from the extreme eigenvalues of
// the right-hand side's Jacobian tested against rk4's own stability region.
//
// The eigenvalues: Arnoldi Ritz values (Spectra's GenEigsSolver, largest magnitude) on Jacobian-vector products,
// which are forward differences of the right-hand side about a linearisation state in which every element sits at
// its stiffest admissible tangent (linearisation_state below): every bed point closed (voids too), every curved
// pad on its steepest segment, the Hertz contact replaced by the linear contact of its tangent at
// kContactOverload x the static wheel load. The Jacobian is piecewise constant about that state, so the
// difference is exact to rounding.
//
// The region: R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24; a step h is stable for an eigenvalue lambda when
// |R(h' lambda)| <= 1 for every 0 < h' <= h (Hairer & Wanner, Solving ODEs II, §IV.2: the region reaches
// 2.7853 on the negative real axis and 2 sqrt 2 = 2.8284 on the imaginary axis).
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "trackdyn/contact/support.hpp"
#include "trackdyn/core/case.hpp"
#include "trackdyn/core/model.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/scenario.hpp"

namespace trackdyn::core {

/// The largest h rho of the local estimates (highest modes, element rates), used only where the Arnoldi
/// iteration does not converge: a margin below the region's 2.785 on the real axis.
inline constexpr double kRk4StabilityLimit = 2.5;

/// The largest accepted step is this fraction of the region's limit at the Ritz values (h_region). It covers what
/// the linearisation does not see exactly: the Jacobian moves with the wheels and the loads, and for a lightly
/// damped top mode the region's reach depends steeply on its damping (2.83 on the imaginary axis, up to 2.95 near
/// 100 degrees). Measured on 15 cases (VALIDATION.md), the region's limit itself is 0.966-1.000 x the measured one.
inline constexpr double kStepMargin = 0.95;

/// The wheel load, as a multiple of the static load, at which the Hertz tangent is taken for the estimate. The
/// Hertz tangent grows like F^(1/3): at 2 x it is 1.26 x the static tangent, the contact frequency 1.12 x.
inline constexpr double kContactOverload = 2.0;

/// rk4's reach on the negative real axis: the real root of x^3 - 4x^2 + 12x - 24 = 0 (|R(-x)| = 1).
inline constexpr double kRk4RealAxis = 2.785293563405282;

/// |R(z)| of rk4's stability polynomial R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24.
double rk4_amplification(std::complex<double> z);

/// The largest h >= 0 with |R(h' lambda)| <= 1 for all 0 < h' <= h [s], for an eigenvalue lambda [1/s]; +inf for
/// lambda = 0. A real part > 0 (an eigenvalue of an unstable linearisation, or rounding on an undamped mode) is
/// taken as 0: the integrator cannot be blamed for the growth of the exact solution.
double rk4_stable_step(std::complex<double> lambda);

/// The switching bound of one support point's interface node (a USP with c_u > 0 on ballast that can lift,
/// contact/support.hpp): the largest rk4 step [s] at which the node's own law, with the sleeper held pressed
/// (z_s > g), relaxes to its closed equilibrium from every start, open ones (the node above the gap) included.
/// Each branch alone is linear and stable up to 2.785 / rate (closed (k_u + k_b)/(c_u + c_b), open k_u/c_u), but
/// rk4's inner stages overshoot a relaxation once h rate > 1.3 (the fourth stage's 1 + z + z^2/2 + z^3/4 changes
/// sign), so they straddle the lift-off; above the bound the step map has a second, spurious fixed point with the
/// node held open (no ballast force) and the USP compressed. The bound is found by bisection on that scalar map
/// (41 starts from 3 (z* - g) above the gap to near z*, 400 steps each): h (k_u + k_b)/(c_u + c_b) = 1.77 for the
/// bridge stack of cases/transition.toml (ku 100, kb 900 kN/mm, cu 10, cb 60 kNs/m), 2.78 (the region itself)
/// on undamped ballast. +inf without a node state, for bilateral ballast, or where the region's limit of the
/// stiffer branch comes first.
double rk4_switching_step(const contact::SupportPoint& p);

/// One Ritz value of the Jacobian and the largest rk4 step it allows.
struct RitzValue {
  std::complex<double> lambda;  ///< [1/s]
  double h_stable = 0;          ///< rk4_stable_step(lambda) [s]
  std::string block;            ///< the state block (left_rail, sleepers, ...) holding most of its Ritz vector
};

/// A local estimate: a substructure's highest mode or an element's stiffest rate, for naming what sets the limit.
struct LocalRate {
  double rho = 0;  ///< [1/s]
  std::string source;
};

struct StabilityEstimate {
  double rho = 0;          ///< |lambda| of the eigenvalue that sets h_max [1/s]
  std::complex<double> lambda;  ///< that eigenvalue [1/s]
  std::string block;       ///< the block holding most of its Ritz vector ("" when a local estimate sets h_max)
  std::string element;     ///< the local estimate nearest |lambda| (e.g. "railpad damper on the rail")
  std::string source;      ///< both, in words, for messages
  std::string linear_source;  ///< what sets h_linear, in words (= source unless the switching bound sets h_max)
  double omega_max = 0;    ///< highest modal frequency of the substructures [rad/s]
  double h_rho = 0, h_omega = 0;  ///< the case's step times rho and omega_max
  double h_region = 0;     ///< the largest h inside rk4's region for every Ritz value [s]
  double h_max = 0;        ///< the largest accepted rk4 step [s]: min(h_linear, h_switch)
  double h_linear = 0;     ///< kStepMargin x h_region (the local estimate's limit where Arnoldi fails) [s]
  double h_switch = std::numeric_limits<double>::infinity();  ///< min rk4_switching_step over the bed points [s]
  std::vector<RitzValue> ritz;     ///< the converged Ritz values, largest magnitude first
  std::vector<LocalRate> local;    ///< every local estimate
  int products = 0;        ///< Jacobian-vector products (right-hand-side calls) spent
  bool converged = false;  ///< the Arnoldi iteration converged (otherwise the local estimates set h_max)
};

/// The linearisation state of the estimate and the scenario it goes with (the contact override): rails and sleepers
/// translated rigidly so that every bed point is closed by a margin and every curved pad sits in the middle of its
/// steepest segment; support nodes at their static position; the vehicle at rest at zero.
struct Linearised {
  Scenario scenario;
  State x;
};
Linearised linearisation_state(const Model& m, const Scenario& scenario);

/// The extreme eigenvalues of the linearised system and the largest stable rk4 step (module comment).
StabilityEstimate estimate_stability(const Model& m, const Scenario& scenario, double time_step);

/// The one step rule that `check` and `run` share: a fixed rk4 step of a dynamic analysis above
/// estimate_stability's h_max is an input error naming the eigenvalue, the block and element that set it, and
/// the largest stable step. Adaptive integrators choose their own steps and pass.
void require_stable_step(const Case& c, const Model& m, const Scenario& scenario);
/// The same with an estimate already made (check prints it first).
void require_stable_step(const Case& c, const StabilityEstimate& est);

}  // namespace trackdyn::core
