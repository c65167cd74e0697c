// The NaN-initialised checking build (cmake -DTRACKDYN_NAN_INIT=ON, core/include/trackdyn/core/scratch.hpp): its
// buffers really start as quiet NaN (else the build checks nothing), and one right-hand-side call from a fresh
// workspace writes every force it reports, so no result depends on a value nothing has set. In the ordinary
// build the same tests check that the buffers start at 0.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "sim_support.hpp"
#include "trackdyn/core/scratch.hpp"

namespace {

/// Beam sleepers with bed points, a section with USP (interface-node states), a hanging sleeper and a car.
std::string scratch_case() {
  return std::string(R"(title = "scratch"
[simulation]
speed = "200 km/h"
start = "13.5 m"
end = "16 m"
time_step = "10 us"
)") + trackdyn::test::kRailTable +
         R"(max_frequency = "2 kHz"
damping_ratio = 0.01
[sleeper]
model = "beam"
max_frequency = "1.5 kHz"
bed_points = 6
[track]
end_clearance = "1 m"
[[section]]
name = "embankment"
sleepers = 20
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[[section]]
name = "bridge"
sleepers = 20
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "900 kN/mm", damping = "60 kNs/m" }
usp = { stiffness = "100 kN/mm", damping = "10 kNs/m" }
[[void]]
sleepers = "18..19"
gap = "1 mm"
[vehicle]
type = "car"
carbody = { mass = "30 t", pitch_inertia = "1.2e6 kg m^2" }
bogie = { mass = "2.6 t", pitch_inertia = "1.6e3 kg m^2", spacing = "8 m" }
wheelset = { mass = "1.8 t", spacing = "2.5 m", radius = "0.46 m", roll_inertia = "1000 kg m^2" }
primary = { stiffness = "1.2 MN/m", damping = "20 kNs/m" }
secondary = { stiffness = "0.8 MN/m", damping = "40 kNs/m" }
)";
}

/// The value a fresh buffer holds in this build.
bool is_initial(double v) {
#ifdef TRACKDYN_NAN_INIT
  return std::isnan(v);
#else
  return v == 0.0;
#endif
}

}  // namespace

TEST_CASE("scratch buffers and Eigen objects start as NaN in the checking build, else as 0", "[unit]") {
  std::vector<double> v;
  trackdyn::scratch_fill(v, 3);
  Eigen::VectorXd e;
  trackdyn::scratch_fill(e, 4);
  Eigen::MatrixXd m;
  trackdyn::scratch_fill(m, 2, 3);
  REQUIRE(v.size() == 3);
  REQUIRE(e.size() == 4);
  REQUIRE((m.rows() == 2 && m.cols() == 3));
  for (double x : v) CHECK(is_initial(x));
  for (double x : e) CHECK(is_initial(x));
  for (double x : m.reshaped()) CHECK(is_initial(x));
#ifdef TRACKDYN_NAN_INIT
  const Eigen::VectorXd sized(5);  // EIGEN_INITIALIZE_MATRICES_BY_NAN
  CHECK(sized.array().isNaN().all());
#endif
}

TEST_CASE("a fresh workspace holds the initial value; one right-hand side writes every force it reports",
          "[unit]") {
  const trackdyn::core::BuiltModel built = trackdyn::test::build(scratch_case());
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  REQUIRE(m.layout.n_nodes() > 0);
  trackdyn::core::Workspace ws(m);
  CHECK(is_initial(ws.pad_force[0]));
  CHECK(is_initial(ws.bed_force[0]));
  CHECK(is_initial(ws.contact_force[0]));
  CHECK(is_initial(ws.seat_uv(0, 0)));

  // The static state is computed with a workspace of its own, so the one under test is fresh for the call.
  trackdyn::core::Workspace ws_static(m);
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws_static, x, 0.0);
  trackdyn::core::State dxdt(x.size());
  const trackdyn::core::Rhs rhs(m, scenario, ws);
  rhs(x, dxdt, 0.0);
  CHECK(dxdt.allFinite());
  for (int r = 0; r < 2; ++r) {
    CHECK(ws.seat_u[r].allFinite());
    CHECK(ws.seat_v[r].allFinite());
  }
  CHECK(ws.sleeper_seat_u.allFinite());
  CHECK(ws.sleeper_seat_v.allFinite());
  CHECK(ws.pad_force.allFinite());
  CHECK(ws.pad_spring.allFinite());
  CHECK(ws.bed_force.allFinite());
  CHECK(ws.ballast_force.allFinite());
  for (const trackdyn::core::Block& b : m.layout.blocks())  // the modal forces live in the velocity rows
    if (b.kind == trackdyn::core::BlockKind::kVelocity && b.modal)
      CHECK(ws.force.segment(b.offset, b.size).allFinite());
  CHECK(ws.wheel_x.allFinite());
  CHECK(ws.contact_force.allFinite());
  CHECK(ws.delta.allFinite());
  CHECK(ws.delta_m.allFinite());
  CHECK(ws.rail_u_wheel.allFinite());
  CHECK(std::isfinite(ws.drive_power));
  CHECK(ws.contact_force.minCoeff() > 0.0);  // the wheels are on the rail: the case loads the contact path
}
