#include "trackdyn/core/stability.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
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
  const double rail_max = std::sqrt(m.rail.coeff.omega2.maxCoeff());
  e.omega_max = rail_max;
  consider(rail_max, "highest rail mode");
  for (const SleeperType& t : m.sleeper_types) {
    const double w = std::sqrt(t.coeff.omega2.maxCoeff());
    e.omega_max = std::max(e.omega_max, w);
    consider(w, "highest sleeper mode");
  }
  for (const SleeperSite& s : m.sleepers) {
    for (const contact::SupportPoint& p : s.bed)
      if (p.node_is_state()) consider((p.k_usp + p.k_ballast) / (p.c_usp + p.c_ballast), "USP interface node");
    const SleeperType& t = m.sleeper_types[s.type];
    // pad on the sleeper's rail seat: modal stiffness k w^2 summed over the sleeper's modes ~ k * sum w_seat^2;
    // a force curve counts with its steepest segment (the largest tangent stiffness it can reach).
    double kseat = s.pad.stiffness > 0 ? s.pad.stiffness : 0.0;
    if (s.pad.curve) {
      const std::vector<double>& xs = s.pad.curve->x();
      for (std::size_t i = 0; i + 1 < xs.size(); ++i) kseat = std::max(kseat, s.pad.curve->slope(xs[i]));
    }
    consider(std::sqrt(kseat * t.seat.row(0).squaredNorm()), "railpad on the sleeper");
  }
  if (m.vehicle && m.num_wheelsets() > 0) {
    const Eigen::VectorXd loads = vehicle::static_wheel_loads(*m.vehicle, scenario.gravity);
    for (int k = 0; k < m.num_wheelsets(); ++k) {
      const double f = std::max(loads[2 * k], 1.0);
      const contact::WheelRailContact& law = scenario.contact(m, k);
      const double kc = law.model == contact::ContactModel::kHertz
                            ? 1.5 * std::cbrt(law.hertz.constant * law.hertz.constant * f)
                            : law.linear.stiffness;
      const double k_series = kc / (1.0 + kc * m.rail.residual_flexibility);
      const double mw = m.vehicle->mass()[m.vehicle->body_dofs(m.vehicle->wheelset_body(k)).bounce];
      consider(std::sqrt(k_series / (0.5 * mw)), "wheel on the contact spring");
    }
  }
  e.h_rho = h * e.rho;
  e.h_omega = h * e.omega_max;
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
  const double h_max = kRk4StabilityLimit / est.rho;
  throw InputError({{c.path, 0, 0, "simulation.time_step",
                     "rk4 step too large: h*rho = " + three_digits(est.h_rho) + " > " +
                         units::format_number(kRk4StabilityLimit) + " (set by the " + est.source +
                         "); use at most " + units::format_number(std::floor(h_max * 1e8) / 100) + " us"}});
}

}  // namespace trackdyn::core
