// Symmetry: a vehicle symmetric about the track centre line on a symmetric track with the same irregularity
// on both rails must load both rails alike (the equations are invariant under the mirror y -> -y).
#include <catch2/catch.hpp>
#include <cmath>

#include "approx.hpp"
#include "sim_support.hpp"

namespace {

/// Left and right are computed by the same operations on mirrored data; only round-off in the mirrored mode
/// values of the beam sleeper (~1e-16) differs, and the damped system does not amplify it.
constexpr double kMirrorRel = 1e-12;

std::string symmetric_case() {
  return std::string(R"(title = "symmetry"
[simulation]
speed = "120 km/h"
start = "5.4 m"
end = "6.4 m"
time_step = "5 us"
)") + trackdyn::test::kRailTable +
         R"(max_frequency = "1.5 kHz"
[sleeper]
model = "beam"
max_frequency = "1.5 kHz"
bed_points = 8
support = "uniform"
[track]
end_clearance = "1 m"
[[section]]
name = "a"
sleepers = 14
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[vehicle]
type = "bogie"
bogie = { mass = "2.6 t", pitch_inertia = "1.6e3 kg m^2", roll_inertia = "1.5e3 kg m^2", load = "100 kN" }
wheelset = { mass = "1.8 t", spacing = "2.5 m", radius = "0.46 m", roll_inertia = "1000 kg m^2" }
primary = { stiffness = "1.2 MN/m", damping = "20 kNs/m" }
[[irregularity]]
rails = "both"
shape = "cosine"
x = "5.6 m"
length = "0.3 m"
depth = "0.5 mm"
)";
}

}  // namespace

TEST_CASE("symmetry: left and right rails equal under a symmetric vehicle", "[verification]") {
  const auto built = trackdyn::test::build(symmetric_case());
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  trackdyn::core::Workspace ws(m);
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
  double worst_force = 0, worst_u = 0, worst_pad = 0, force_range = 0;
  const double f_static = ws.contact_force[0];
  // 12 ms at 120 km/h: 0.4 m, through the 0.3 m dip with the leading wheelset.
  trackdyn::test::integrate_rk4(m, scenario, ws, x, 0.0, 5e-6, 2400, [&](const trackdyn::core::State&, double) {
    for (int k = 0; k < m.num_wheelsets(); ++k) {
      const double f0 = ws.contact_force[2 * k], f1 = ws.contact_force[2 * k + 1];
      worst_force = std::max(worst_force, std::abs(f0 - f1) / std::max(std::abs(f0), 0.1 * f_static));
      force_range = std::max(force_range, std::abs(f0 - f_static));
      const double u0 = ws.rail_u_wheel[2 * k], u1 = ws.rail_u_wheel[2 * k + 1];
      worst_u = std::max(worst_u, std::abs(u0 - u1) / std::abs(u0));
    }
    // Pads far from the wheels carry little, so their difference is measured against the largest pad force.
    const double pad_scale = ws.pad_force.cwiseAbs().maxCoeff();
    for (int i = 0; i < m.num_sleepers(); ++i)
      worst_pad = std::max(worst_pad, std::abs(ws.pad_force[2 * i] - ws.pad_force[2 * i + 1]) / pad_scale);
  });
  INFO("largest relative left-right difference: contact force " << worst_force << ", rail under wheel "
                                                                << worst_u << ", pad force " << worst_pad
                                                                << "; dynamic force range " << force_range);
  CHECK(force_range > 0.1 * f_static);  // the dip excites the system: the check is not on a static state
  CHECK(worst_force <= kMirrorRel);
  CHECK(worst_u <= kMirrorRel);
  CHECK(worst_pad <= kMirrorRel);
}
