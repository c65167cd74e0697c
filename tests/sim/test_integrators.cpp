// rk4, dopri5 and rkf78 against each other (docs/model.md §3 "Integration"): three schemes of different order and step
// control, sharing only the right-hand side, must give the same sampled response on a case without loss of
// contact. Each is converged far below the 1e-6 asked (rk4 at 2.5 us: its local error ~ (h omega)^5 with
// h omega_max ~ 0.24 at 1.5 kHz rail modes; the adaptive ones at tolerances 1e-11 on the scaled state), so a
// difference above 1e-6 of the force scale means a defect in sampling, step control or scaling, not truncation.
// The static correction is on: its wheel-pad cross terms taper smoothly to 0 at their range, so the right-hand
// side stays C1 as the wheel passes sleepers (with the former sharp cut the force jumped there and rk4 differed
// by 6.4e-6 of the static force between 2.5 and 1.25 us on this case; with the taper 2.2e-8).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "approx.hpp"
#include "sim_support.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/simulation.hpp"

namespace {

namespace fs = std::filesystem;

/// Agreement asked by the issue, relative to the static wheel load (force) or the largest rail deflection.
constexpr double kAgreement = 1e-6;

std::string integrator_case(const std::string& integrator) {
  std::ostringstream s;
  s << "title = \"integrators\"\n[simulation]\nspeed = \"100 km/h\"\nstart = \"4 m\"\nend = \"8 m\"\n"
    << "integrator = \"" << integrator << "\"\ntime_step = \"2.5 us\"\noutput_rate = \"4 kHz\"\n"
    << "abs_tolerance = 1e-11\nrel_tolerance = 1e-11\n"
    << trackdyn::test::kRailTable << "max_frequency = \"1.5 kHz\"\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"270 kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\nend_clearance = \"1 m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = 20\nspacing = \"0.6 m\"\n"
    << "pad = { stiffness = \"200 kN/mm\", damping = \"30 kNs/m\" }\n"
    << "ballast = { stiffness = \"150 kN/mm\", damping = \"80 kNs/m\" }\n"
    << "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"1.8 t\", radius = \"0.46 m\", load = \"120 kN\" }\n"
    // A dip well below the loss-of-contact threshold: the response is dynamic but the contact stays closed.
    << "[[irregularity]]\nrails = \"both\"\nshape = \"cosine\"\nx = \"5.5 m\"\nlength = \"0.5 m\"\n"
    << "depth = \"0.3 mm\"\n";
  return s.str();
}

struct Series {
  std::vector<double> force, rail;
  trackdyn::core::RunSummary summary;
};

Series run(const std::string& integrator) {
  const fs::path out =
      fs::temp_directory_path() / ("trackdyn_integrators_" + std::to_string(getpid()) + "_" + integrator + ".h5");
  const trackdyn::core::Case c = trackdyn::core::read_case_string(integrator_case(integrator), "integrators");
  trackdyn::core::RunOptions o;
  o.output = out.string();
  Series s;
  s.summary = trackdyn::core::run_case(c, o);
  s.force = trackdyn::core::read_dataset(o.output, "/contact/force");
  s.rail = trackdyn::core::read_dataset(o.output, "/rail/displacement_under_wheel");
  fs::remove(out);
  return s;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

}  // namespace

TEST_CASE("rk4, dopri5 and rkf78 agree within 1e-6 without loss of contact", "[verification]") {
  const Series rk4 = run("rk4");
  const double f_scale = rk4.summary.static_force[0];
  const double u_scale = rk4.summary.max_rail_displacement;
  REQUIRE(rk4.summary.min_force[0] > 0.2 * f_scale);  // contact closed throughout, and the dip does something:
  REQUIRE(rk4.summary.max_force[0] > 1.1 * f_scale);  // over 10 % dynamic increment
  for (const std::string name : {"dopri5", "rkf78"}) {
    const Series other = run(name);
    const double df = max_abs_diff(rk4.force, other.force) / f_scale;
    const double du = max_abs_diff(rk4.rail, other.rail) / u_scale;
    std::cout << "[test_integrators] " << name << " vs rk4: contact force " << df << ", rail deflection " << du
              << " (relative), " << other.summary.steps << " accepted steps vs " << rk4.summary.steps << "\n";
    CHECK(df <= kAgreement);
    CHECK(du <= kAgreement);
    // (The summary extremes are not compared: they are taken at the step ends, 2.5 us apart for rk4 and ~15 us
    // for dopri5, so they differ by how finely each scheme's steps sample the peak, ~3e-4 here, not by error.)
  }
}

TEST_CASE("the adaptive integrators sample at t_k = k / rate", "[unit]") {
  const fs::path out = fs::temp_directory_path() / ("trackdyn_integrators_" + std::to_string(getpid()) + "_t.h5");
  trackdyn::core::Case c = trackdyn::core::read_case_string(integrator_case("rkf78"), "integrators");
  c.simulation.abs_tolerance = c.simulation.rel_tolerance = 1e-7;
  for (const auto integrator : {trackdyn::core::Integrator::dopri5, trackdyn::core::Integrator::rkf78}) {
    c.simulation.integrator = integrator;
    trackdyn::core::RunOptions o;
    o.output = out.string();
    trackdyn::core::run_case(c, o);
    const std::vector<double> t = trackdyn::core::read_dataset(o.output, "/time");
    const double duration = 4.0 / (100.0 / 3.6);
    REQUIRE(t.size() == static_cast<std::size_t>(std::floor(duration * 4000.0)) + 1);
    for (std::size_t k = 0; k < t.size(); ++k) REQUIRE(t[k] == static_cast<double>(k) / 4000.0);  // exact
    fs::remove(out);
  }
}
