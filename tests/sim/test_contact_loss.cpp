// Loss of contact over a cosine dip: a wheel that follows eta = d (1 - cos(2 pi (x - x0)/L)) / 2 at speed V
// needs the downward acceleration V^2 eta'' = 2 pi^2 d V^2 / L^2 cos(.), largest at the dip's ends; its
// contact force F = F0 - m z'' (z down, m the unsprung mass per wheel, F0 the static wheel load) reaches 0 when
// 2 pi^2 d V^2 / L^2 > F0 / m (the quasi-static threshold). Gravity is off, so F0 = dead load / 2 exactly.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <sstream>

#include "approx.hpp"
#include "sim_support.hpp"
#include "trackdyn/core/simulation.hpp"

namespace {

constexpr double kLoad = 100e3;     // dead load on the wheelset [N]
constexpr double kMass = 1800.0;    // wheelset [kg]
constexpr double kDepth = 3e-3;     // d [m]
constexpr double kLength = 2.0;     // L [m]
constexpr double kDipStart = 6.0;   // x0 [m]
constexpr double kFlatRadius = 1.0; // wheel radius of the flat cases [m]

/// V at which 2 pi^2 d V^2 / L^2 = F0 / m.
double threshold_speed() {
  const double f0 = 0.5 * kLoad, m = 0.5 * kMass;
  return std::sqrt(f0 / m * kLength * kLength / (2.0 * M_PI * M_PI * kDepth));
}

/// A stiff, well-damped track (its deflection, ~0.1 mm, is small against the 3 mm dip; the damping keeps the
/// response to the dip's step in curvature near the quasi-static one).
/// flat = true: the same shape as a rounded wheel flat of depth d and length L (wheel.defect, docs/case-format.md) instead of
/// the rail dip. A rounded flat is eta = d (1 - cos(2 pi s / L)) / 2 over the arc s in [0, L] (contact/
/// wheel_defect.hpp), so rolling maps it onto x exactly like the dip; the wheel radius is 1 m so that the flat
/// (2 m) comes round once per 2 pi m and reaches the contact only once in the run (x in [6, 8] m: angle 3 rad
/// at the start x = 3 m).
std::string dip_case(double speed, bool flat = false) {
  std::ostringstream s;
  s.precision(17);
  s << "title = \"dip\"\n[simulation]\ngravity = false\nspeed = \"" << speed << " m/s\"\nstart = \"3 m\"\nend = \"10 m\"\n"
    << "time_step = \"10 us\"\n"
    << trackdyn::test::kRailTable << "max_frequency = \"1.5 kHz\"\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"270 kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\nend_clearance = \"1 m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = 22\nspacing = \"0.6 m\"\n"
    << "pad = { stiffness = \"500 kN/mm\", damping = \"50 kNs/m\" }\n"
    << "ballast = { stiffness = \"400 kN/mm\", damping = \"200 kNs/m\" }\n"
    << "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"" << kMass << " kg\", radius = \""
    << (flat ? kFlatRadius : 0.46) << " m\", load = \"" << kLoad << " N\" }\n";
  if (flat)
    s << "[[wheel_defect]]\nwheelset = 1\nwheel = \"both\"\nshape = \"flat\"\nrounded = true\nlength = \"" << kLength
      << " m\"\ndepth = \"" << kDepth << " m\"\nangle = \"" << (kDipStart - 3.0) / kFlatRadius << " rad\"\n";
  else
    s << "[[irregularity]]\nrails = \"both\"\nshape = \"cosine\"\nx = \"" << kDipStart << " m\"\nlength = \"" << kLength
      << " m\"\ndepth = \"" << kDepth << " m\"\n";
  s << "[summary]\nwindow = [\"5 m\", \"10 m\"]\n";
  return s.str();
}

}  // namespace

TEST_CASE("loss of contact: below and above the cosine-dip threshold", "[verification]") {
  const double vc = threshold_speed();
  for (const double factor : {0.8, 1.25}) {
    const double v = factor * vc;
    const trackdyn::core::Case c = trackdyn::core::read_case_string(dip_case(v), "dip");
    const trackdyn::core::RunSummary s = trackdyn::core::run_case(c, trackdyn::core::RunOptions{});
    INFO("V = " << v << " m/s (" << factor << " x threshold " << vc << " m/s): static " << s.static_force[0]
                << " N, min " << s.min_force[0] << " N, max " << s.max_force[0] << " N, loss of contact "
                << s.loss_of_contact[0] << " s");
    std::cout << "[test_sim] dip " << factor << " x V_c = " << v << " m/s: min/static force "
              << s.min_force[0] / s.static_force[0] << ", loss of contact " << s.loss_of_contact[0] << " s\n";
    CHECK_THAT(s.static_force[0], trackdyn::test::WithinRel(0.5 * kLoad, 1e-9));
    if (factor < 1.0) {
      CHECK(s.min_force[0] > 0.0);
      CHECK(s.loss_of_contact[0] == 0.0);
      CHECK(s.loss_of_contact[1] == 0.0);
    } else {
      CHECK(s.min_force[0] == 0.0);  // Hertz: exactly zero in flight
      CHECK(s.loss_of_contact[0] > 0.0);
      CHECK(s.loss_of_contact[1] > 0.0);
    }
  }
}

TEST_CASE("loss of contact: the force is exactly zero in flight", "[verification]") {
  const double v = 1.25 * threshold_speed();
  const auto built = trackdyn::test::build(dip_case(v));
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  trackdyn::core::Workspace ws(m);
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
  const double h = 10e-6;
  const long n = std::lround((kDipStart + kLength + 0.5 - 3.0) / v / h);
  long flight = 0, nonzero_in_flight = 0;
  trackdyn::test::integrate_rk4(m, scenario, ws, x, 0.0, h, n, [&](const trackdyn::core::State&, double) {
    for (int j = 0; j < 2; ++j)
      if (ws.delta[j] <= 0.0) {
        ++flight;
        if (ws.contact_force[j] != 0.0) ++nonzero_in_flight;
      }
  });
  INFO("steps in flight (both wheels) " << flight);
  CHECK(flight > 0);
  CHECK(nonzero_in_flight == 0);
}

TEST_CASE("loss of contact: below and above the threshold for a rounded wheel flat", "[verification]") {
  // The same threshold 2 pi^2 d V^2 / L^2 = F0 / m holds for a rounded flat of depth d and length L: the wheel's
  // centre follows eta_wheel(x) exactly as it follows the dip. Below (0.8x) in contact, above (1.25x) in flight
  // with the force exactly zero.
  const double vc = threshold_speed();
  for (const double factor : {0.8, 1.25}) {
    const double v = factor * vc;
    const auto built = trackdyn::test::build(dip_case(v, true));
    const trackdyn::core::Model& m = built.model;
    const trackdyn::core::Scenario& scenario = built.scenario;
    trackdyn::core::Workspace ws(m);
    trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
    trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
    trackdyn::core::State d(x.size());
    trackdyn::core::Rhs(m, scenario, ws)(x, d, 0.0);
    const double f0 = ws.contact_force[0];
    const double h = 10e-6;
    const long n = std::lround((kDipStart + kLength + 0.5 - 3.0) / v / h);
    long flight = 0, nonzero_in_flight = 0;
    double fmin = f0;
    trackdyn::test::integrate_rk4(m, scenario, ws, x, 0.0, h, n, [&](const trackdyn::core::State&, double) {
      fmin = std::min(fmin, ws.contact_force[0]);
      for (int j = 0; j < 2; ++j)
        if (ws.delta[j] <= 0.0) {
          ++flight;
          if (ws.contact_force[j] != 0.0) ++nonzero_in_flight;
        }
    });
    INFO("flat, V = " << v << " m/s (" << factor << " x " << vc << " m/s): static " << f0 << " N, min " << fmin
                      << " N, steps in flight " << flight);
    std::cout << "[test_sim] rounded flat " << factor << " x V_c = " << v << " m/s: min/static force " << fmin / f0
              << ", steps in flight (both wheels) " << flight << "\n";
    CHECK_THAT(f0, trackdyn::test::WithinRel(0.5 * kLoad, 1e-9));
    if (factor < 1.0) {
      CHECK(fmin > 0.0);
      CHECK(fmin < 0.5 * f0);  // the flat did pass the contact (quasi-statically min/F0 = 1 - 0.8^2 = 0.36)
      CHECK(flight == 0);
    } else {
      CHECK(fmin == 0.0);
      CHECK(flight > 0);
      CHECK(nonzero_in_flight == 0);
    }
  }
}
