// Energy balance and the convergence order of rk4 on a linear coupled case. Independent of the solver's
// kinematics: the balance E(t) + W_damping(t) - W_drive(t) = E(0) is a conservation law of the equations, and
// the dissipated and drive work are integrated by the same rk4 on an augmented state (so the balance error
// is the scheme's own O(h^4) global error). E = core::mechanical_energy (springs and masses); the constant dead
// load's work is added by the test.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "approx.hpp"
#include "sim_support.hpp"

namespace {

using trackdyn::core::Model;
using trackdyn::core::Rhs;
using trackdyn::core::Scenario;
using trackdyn::core::State;
using trackdyn::core::Workspace;

/// Issue target for the balance at a 2 us step.
constexpr double kEnergyTargetRel = 1e-6;
/// Order 4: halving h divides the error by 2^4 = 16; the band allows for the pre-asymptotic range and the
/// round-off floor (the balance is a difference of O(1) J quantities, about 1e-13 relative).
constexpr double kOrderRatioLow = 11.0;
constexpr double kOrderRatioHigh = 23.0;

/// A small linear case: 14 rigid sleepers (7 plain, 7 on USP whose interface nodes are states), a bogie
/// (frame pitch, two wheelsets with roll, primary suspension with damping), linear contact, linear pads,
/// bilateral ballast, rail modes to 1 kHz. Every damper of the model dissipates.
std::string linear_case() {
  return std::string(R"(title = "energy"
[simulation]
speed = "100 km/h"
gravity = false
start = "5.4 m"
end = "6.5 m"
time_step = "2 us"
output_rate = "10 kHz"
)") + trackdyn::test::kRailTable +
         R"(max_frequency = "1 kHz"
damping_ratio = 0.01
[sleeper]
model = "rigid"
mass = "270 kg"
roll_inertia = "120 kg m^2"
support = "rail-seats"
[track]
end_clearance = "1 m"
[[section]]
name = "plain"
sleepers = 7
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m", tensionless = false }
[[section]]
name = "usp"
sleepers = 7
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m", tensionless = false }
usp = { stiffness = "100 kN/mm", damping = "10 kNs/m" }
[vehicle]
type = "bogie"
bogie = { mass = "2.6 t", pitch_inertia = "1.6e3 kg m^2", load = "100 kN" }
wheelset = { mass = "1.8 t", spacing = "2.5 m", radius = "0.46 m", roll_inertia = "1000 kg m^2" }
primary = { stiffness = "1.2 MN/m", damping = "20 kNs/m" }
contact = { model = "linear", constant = "1e9 N/m" }
)";
}

/// The initial state: static equilibrium with gravity on (the whole track and bogie loaded), released with
/// gravity off, plus a 0.5 mm upward offset of the leading wheelset; the model then runs with gravity off.
State released_state(const Model& m, const Scenario& scenario) {
  Workspace ws(m);
  State x = State::Zero(m.layout.size());
  Scenario loaded = scenario;
  loaded.gravity = true;
  trackdyn::core::solve_static(m, loaded, ws, x, 0.0);
  const int bounce = m.vehicle->dof_index("wheelset1.bounce");
  REQUIRE(bounce >= 0);
  x[m.layout.vehicle_q() + bounce] -= 0.5e-3;  // z down: -0.5 mm is up
  return x;
}

struct Balance {
  double e0 = 0, e1 = 0, w_damp = 0, w_drive = 0, w_load = 0;
  double error() const { return std::abs(e1 + w_damp - w_drive - w_load - e0) / e0; }
};

/// Integrates [x, W_damping, W_drive] with rk4 over n steps of h.
Balance run_balance(const Model& m, const Scenario& scenario, const State& x0, double h, long n) {
  Workspace ws(m);
  const Rhs rhs(m, scenario, ws);
  const int nx = static_cast<int>(x0.size());
  State x(nx), dx(nx);
  auto system = [&](const State& y, State& dy, double t) {
    x = y.head(nx);
    rhs(x, dx, t);
    dy.head(nx) = dx;
    dy[nx] = trackdyn::core::dissipated_power(m, scenario, ws, x);
    dy[nx + 1] = ws.drive_power;
  };
  State y = State::Zero(nx + 2);
  y.head(nx) = x0;
  Balance b;
  rhs(x0, dx, 0.0);
  b.e0 = trackdyn::core::mechanical_energy(m, scenario, ws, x0);
  trackdyn::test::Stepper stepper;
  for (long k = 0; k < n; ++k) stepper.do_step(system, y, k * h, h);
  x = y.head(nx);
  rhs(x, dx, n * h);
  b.e1 = trackdyn::core::mechanical_energy(m, scenario, ws, x);
  b.w_damp = y[nx];
  b.w_drive = y[nx + 1];
  // Work of the constant dead loads (applied with gravity off, docs/model.md §2): f_load . (q(T) - q(0)).
  // core::mechanical_energy holds springs and masses only, so the balance adds it here.
  const auto dq = x.segment(m.layout.vehicle_q(), m.layout.n_vehicle()) -
                  x0.segment(m.layout.vehicle_q(), m.layout.n_vehicle());
  b.w_load = m.vehicle->gravity_force(false).dot(dq);
  return b;
}

/// The balance error at h = 2 us must meet the target; its order is measured between h_order and h_order / 2,
/// chosen where the O(h^4) error is well above the round-off floor (~1e-12 relative here).
void check_balance(double speed, double duration, double h_order) {
  const auto built = trackdyn::test::build(linear_case());
  const Model& m = built.model;
  const State x0 = released_state(m, built.scenario);
  Scenario scenario = built.scenario;
  scenario.gravity = false;
  scenario.speed = speed;
  const double h = 2e-6;
  const Balance b = run_balance(m, scenario, x0, h, std::lround(duration / h));
  const Balance b1 = run_balance(m, scenario, x0, h_order, std::lround(duration / h_order));
  const Balance b2 = run_balance(m, scenario, x0, h_order / 2, 2 * std::lround(duration / h_order));
  INFO("V = " << speed << " m/s: E0 = " << b.e0 << " J, E(T) = " << b.e1 << " J, W_damping = " << b.w_damp
              << " J, W_drive = " << b.w_drive << " J, W_load = " << b.w_load << " J; balance error "
              << b.error() << " at 2 us; " << b1.error() << " at " << h_order << " s, " << b2.error()
              << " at half that (ratio " << b1.error() / b2.error() << ")");
  std::cout << "[test_sim] energy balance V = " << speed << " m/s over " << duration << " s: E0 " << b.e0
            << " J, W_damping " << b.w_damp << " J, W_drive " << b.w_drive << " J, W_load " << b.w_load
            << " J; rel error " << b.error() << " (2 us); " << b1.error() << " (" << h_order * 1e6 << " us), "
            << b2.error() << " (" << h_order * 0.5e6 << " us), ratio " << b1.error() / b2.error() << "\n";
  // The balance must be non-trivial: a good part of the energy dissipated.
  CHECK(b.w_damp > 0.02 * b.e0);
  CHECK(b.error() <= kEnergyTargetRel);
  CHECK(b1.error() / b2.error() >= kOrderRatioLow);
  CHECK(b1.error() / b2.error() <= kOrderRatioHigh);
}

}  // namespace

TEST_CASE("energy balance: released from an offset at V = 0", "[verification]") { check_balance(0.0, 0.01, 2e-6); }

TEST_CASE("energy balance: moving at 100 km/h with the drive work", "[verification]") {
  check_balance(100.0 / 3.6, 0.01, 6e-6);
}

TEST_CASE("rk4 converges at order 4 on a linear case", "[verification]") {
  const auto built = trackdyn::test::build(linear_case());
  const Model& m = built.model;
  const State x0 = released_state(m, built.scenario);
  Scenario scenario = built.scenario;
  scenario.gravity = false;
  scenario.speed = 0.0;
  const double duration = 4e-3;
  auto final_state = [&](double h) {
    Workspace ws(m);
    State x = x0;
    trackdyn::test::integrate_rk4(m, scenario, ws, x, 0.0, h, std::lround(duration / h),
                                  [](const State&, double) {});
    return x;
  };
  const State ref = final_state(0.25e-6);  // 8x finer than the finest step below: its error ~ 1/4096 of e(2us)
  const State a = final_state(4e-6);
  const State b = final_state(2e-6);
  const double ea = (a - ref).norm() / ref.norm();
  const double eb = (b - ref).norm() / ref.norm();
  INFO("relative state error " << ea << " (4 us), " << eb << " (2 us), ratio " << ea / eb);
  std::cout << "[test_sim] rk4 order: state error " << ea << " (4 us), " << eb << " (2 us), ratio " << ea / eb
            << " = 2^" << std::log2(ea / eb) << "\n";
  CHECK(ea / eb >= kOrderRatioLow);
  CHECK(ea / eb <= kOrderRatioHigh);
}
