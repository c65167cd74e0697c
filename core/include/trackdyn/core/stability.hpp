#pragma once
// Step-size check for the explicit rk4 integrator (SPEC §3 "Integration"): an estimate of the largest
// eigenvalue magnitude rho of the linearised system. rk4's stability region reaches |h lambda| ~ 2.8 on both the
// imaginary and the negative real axis (Hairer & Wanner, Solving ODEs II, §IV.2), so h rho <= 2.5 keeps a margin.
#include <string>

#include "trackdyn/core/case.hpp"
#include "trackdyn/core/model.hpp"
#include "trackdyn/core/scenario.hpp"

namespace trackdyn::core {

/// The largest h rho accepted for rk4 (SPEC §3).
inline constexpr double kRk4StabilityLimit = 2.5;

struct StabilityEstimate {
  double rho = 0;        ///< [1/s]
  std::string source;    ///< which element sets rho
  double omega_max = 0;  ///< highest modal frequency [rad/s]
  double h_rho = 0, h_omega = 0;
  double h_max = 0;      ///< the largest rk4 step the estimate accepts [s] (what time_step = "auto" starts from)
};

/// Bounds from: the highest rail and sleeper modes; the interface-node rates (k_u + k_b)/(c_u + c_b); the
/// contact linearised at the static wheel load on an unsprung half-wheelset; a pad on the sleeper's modal mass.
StabilityEstimate estimate_stability(const Model& m, const Scenario& scenario, double time_step);

/// The one step rule that `check` and `run` share: a fixed rk4 step of a dynamic analysis with h rho above
/// kRk4StabilityLimit is an input error naming the limiting element and the largest accepted step. Adaptive
/// integrators choose their own steps and pass.
void require_stable_step(const Case& c, const Model& m, const Scenario& scenario);

}  // namespace trackdyn::core
