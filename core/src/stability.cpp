#include "trackdyn/core/stability.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

#include "trackdyn/core/units.hpp"
#include "trackdyn/vehicle/statics.hpp"

namespace trackdyn::core {

StabilityEstimate estimate_stability(const Model& m, const Scenario& scenario, double h) {
  StabilityEstimate e;
  auto consider = [&](double rho, const std::string& what) {
    if (rho > e.rho) {
      e.rho = rho;
      e.source = what;
    }
  };
  // the substructures' highest modes, then every element's stiffest admissible tangent
  for (const auto& sub : m.substructures) {
    const StiffestRate r = sub->highest_rate(m);
    e.omega_max = std::max(e.omega_max, r.rho);
    consider(r.rho, r.source);
  }
  for (const auto& el : m.elements) {
    const StiffestRate r = el->stiffest_rate(m, scenario);
    consider(r.rho, r.source);
  }
  e.h_rho = h * e.rho;
  e.h_omega = h * e.omega_max;
  e.h_max = e.rho > 0 ? kRk4StabilityLimit / e.rho : std::numeric_limits<double>::infinity();
  return e;
}

namespace {
std::string three_digits(double v) {
  std::ostringstream os;
  os << std::setprecision(3) << v;
  return os.str();
}
}  // namespace

void require_stable_step(const Case& c, const Model& m, const Scenario& scenario) {
  if (c.simulation.analysis != Analysis::dynamic || c.simulation.integrator != Integrator::rk4) return;
  const StabilityEstimate est = estimate_stability(m, scenario, c.simulation.time_step);
  if (est.h_rho <= kRk4StabilityLimit) return;
  const double h_max = est.h_max;
  throw InputError({{c.path, 0, 0, "simulation.time_step",
                     "rk4 step too large: h*rho = " + three_digits(est.h_rho) + " > " +
                         units::format_number(kRk4StabilityLimit) + " (set by the " + est.source +
                         "); use at most " + units::format_number(std::floor(h_max * 1e8) / 100) + " us"}});
}

}  // namespace trackdyn::core
