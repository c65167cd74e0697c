// The run description (issue 10, item 3): one constant Model, several Scenarios. Where the vehicle is, whether
// gravity acts and which contact law the wheels use come from the Scenario the Rhs is given, never from the Model.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "sim_support.hpp"

namespace {

using trackdyn::core::Model;
using trackdyn::core::Rhs;
using trackdyn::core::Scenario;
using trackdyn::core::State;
using trackdyn::core::Workspace;

/// One wheelset with a dead load on rigid sleepers; Hertz contact; no static correction, so that a linear
/// contact's force is exactly k delta (no residual flexibility in series).
std::string case_text() {
  return std::string(R"(title = "scenario"
[simulation]
speed = "100 km/h"
start = "4 m"
end = "5 m"
)") + trackdyn::test::kRailTable +
         R"(max_frequency = "1 kHz"
static_correction = false
[sleeper]
model = "rigid"
mass = "270 kg"
support = "rail-seats"
[track]
end_clearance = "1 m"
[[section]]
name = "a"
sleepers = 16
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[vehicle]
type = "wheelset"
wheelset = { mass = "1.8 t", radius = "0.46 m", load = "100 kN" }
)";
}

}  // namespace

TEST_CASE("scenario: the build fills it from the case", "[unit]") {
  const auto built = trackdyn::test::build(case_text());
  CHECK(built.scenario.speed == 100.0 / 3.6);
  CHECK(built.scenario.x_start == 4.0);
  CHECK(built.scenario.gravity);
  CHECK(built.scenario.contact_override.empty());
  // A static analysis does not move the vehicle in time.
  const trackdyn::core::Case c =
      trackdyn::core::read_case_string(case_text(), "s.toml", {"simulation.analysis=\"static\""});
  CHECK(trackdyn::core::build_model(c).scenario.speed == 0.0);
}

TEST_CASE("scenario: one constant Model, the vehicle where the Scenario puts it, gravity as it says", "[unit]") {
  const auto built = trackdyn::test::build(case_text());
  const Model& m = built.model;
  Workspace ws(m);
  const State x = State::Zero(m.layout.size());
  State dxdt(x.size());
  const double t = 2e-3;

  Scenario moved = built.scenario;
  moved.x_start += 0.3;
  Rhs(m, built.scenario, ws)(x, dxdt, t);
  const double x_built = ws.wheel_x[0];
  Rhs(m, moved, ws)(x, dxdt, t);
  CHECK(x_built == built.scenario.x_start + built.scenario.speed * t + m.vehicle->wheelset_x(0));
  CHECK(ws.wheel_x[0] == moved.x_start + moved.speed * t + m.vehicle->wheelset_x(0));
  CHECK(ws.wheel_x[0] == moved.wheelset_position(m, 0, t));

  // At x = 0 the contact is closed at delta = 0 (no force), so the rails' modal accelerations are their weight
  // alone: g ∫ rho A w_0 in the rigid bounce mode with gravity, exactly zero without.
  const int rail_v0 = m.layout.rail_v(0);
  Rhs(m, built.scenario, ws)(x, dxdt, t);
  CHECK(dxdt[rail_v0] == m.rail.gravity[0]);
  Scenario weightless = built.scenario;
  weightless.gravity = false;
  Rhs(m, weightless, ws)(x, dxdt, t);
  CHECK(dxdt.segment(rail_v0, m.rail.size()).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("scenario: a contact override replaces the Model's law; the Hertz cold start needs no copy", "[unit]") {
  const auto built = trackdyn::test::build(case_text());
  const Model& m = built.model;
  REQUIRE(m.contact[0].model == trackdyn::contact::ContactModel::kHertz);
  Workspace ws(m);
  State x = State::Zero(m.layout.size());
  const int bounce = m.vehicle->dof_index("wheelset1.bounce");
  REQUIRE(bounce >= 0);
  const double delta = 1e-4;  // [m] the wheel pressed into the rail at rest (z down)
  x[m.layout.vehicle_q() + bounce] = delta;
  State dxdt(x.size());

  Rhs(m, built.scenario, ws)(x, dxdt, 0.0);
  CHECK(ws.contact_force[0] == m.contact[0].hertz.force(delta));

  constexpr double kLinear = 1e9;  // [N/m]
  Scenario linear = built.scenario;
  linear.contact_override = m.contact;
  linear.contact_override[0].model = trackdyn::contact::ContactModel::kLinear;
  linear.contact_override[0].linear.stiffness = kLinear;
  Rhs(m, linear, ws)(x, dxdt, 0.0);
  CHECK(ws.contact_force[0] == kLinear * delta);
  CHECK(ws.contact_force[1] == kLinear * delta);
  CHECK(linear.contact(m, 0).model == trackdyn::contact::ContactModel::kLinear);
  CHECK(built.scenario.contact(m, 0).model == trackdyn::contact::ContactModel::kHertz);

  // From a cold start (no wheel in contact) the static solver goes through a linear contact first, in a copy of
  // the Scenario: the Hertz equilibrium carries the whole load and the Model is the one that was built.
  State xs = State::Zero(m.layout.size());
  xs[m.layout.vehicle_q() + bounce] = -1e-3;  // lifted 1 mm: cold
  trackdyn::core::solve_static(m, built.scenario, ws, xs, 0.0);
  Rhs(m, built.scenario, ws)(xs, dxdt, 0.0);
  const double weight = m.vehicle->total_vertical_load(true);
  CHECK(std::abs(ws.contact_force[0] + ws.contact_force[1] - weight) <= 1e-8 * weight);
  CHECK(m.contact[0].model == trackdyn::contact::ContactModel::kHertz);
}
