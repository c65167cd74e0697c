// The coupled right-hand side allocates nothing (STYLE: "It does not allocate; a test proves it"): the global
// operator new of this test program counts its calls around RHS evaluations on a case with every block the
// functor handles — beam sleepers in two runs of one type separated by a run of rigid sleepers, USP with
// interface-node states, a hanging sleeper, a rail dip, a wheel flat and a four-axle car. A second test checks
// the batched (per run of sleepers) bookkeeping against the modal equations written out sleeper by sleeper and
// mode by mode from the model's matrices and the exact beam modes.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "approx.hpp"
#include "sim_support.hpp"

#include "allocation_counter.hpp"

using trackdyn::test::g_allocations;

namespace {

using trackdyn::test::close;

/// Sums of a few hundred products of O(1) terms: the batched and the sleeper-by-sleeper forms differ only by
/// the order of summation, i.e. by a few ulp of the largest term (each acceleration is compared relative to the
/// largest term that enters it).
constexpr double kRoundOffRel = 1e-11;
/// The rail modes at the wheels come from the interpolated ModeTable in the RHS and from the exact beam here:
/// ModeTable::kTargetRelativeError = 1e-8 of each mode's maximum, so the wheel terms agree to ~1e-8 of the
/// contact force per mode.
constexpr double kTableRel = 1e-7;

std::string alloc_case() {
  return std::string(R"(title = "rhs allocation"
[simulation]
speed = "250 km/h"
start = "13.5 m"
end = "20 m"
time_step = "10 us"
)") + trackdyn::test::kRailTable +
         R"(max_frequency = "3 kHz"
damping_ratio = 0.01
[sleeper]
model = "beam"
max_frequency = "2 kHz"
bed_points = 10
[track]
end_clearance = "1 m"
[[section]]
name = "embankment"
sleepers = 15
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[[section]]
name = "rigid"
sleepers = 10
spacing = "0.6 m"
pad = { stiffness = "150 kN/mm", damping = "20 kNs/m" }
ballast = { stiffness = "200 kN/mm", damping = "50 kNs/m" }
sleeper = { model = "rigid", mass = "280 kg", support = "rail-seats" }
[[section]]
name = "bridge"
sleepers = 15
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "900 kN/mm", damping = "60 kNs/m" }
usp = { stiffness = "100 kN/mm", damping = "10 kNs/m" }
[[void]]
sleepers = "12..13"
gap = "1 mm"
[[irregularity]]
rails = "left"
shape = "cosine"
x = "14 m"
length = "0.4 m"
depth = "0.5 mm"
[[wheel_defect]]
wheelset = 2
wheel = "both"
shape = "flat"
length = "50 mm"
depth = "0.4 mm"
angle = "0.1 rad"
[vehicle]
type = "car"
carbody = { mass = "30 t", pitch_inertia = "1.2e6 kg m^2" }
bogie = { mass = "2.6 t", pitch_inertia = "1.6e3 kg m^2", spacing = "8 m" }
wheelset = { mass = "1.8 t", spacing = "2.5 m", radius = "0.46 m", roll_inertia = "1000 kg m^2" }
primary = { stiffness = "1.2 MN/m", damping = "20 kNs/m" }
secondary = { stiffness = "0.8 MN/m", damping = "40 kNs/m" }
)";
}

/// The static state with a deterministic velocity field on top, so that every damper contributes.
trackdyn::core::State test_state(const trackdyn::core::Model& m, const trackdyn::core::Scenario& scenario,
                                 trackdyn::core::Workspace& ws) {
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
  const trackdyn::core::StateLayout& L = m.layout;
  for (int r = 0; r < 2; ++r)
    for (int n = 0; n < m.rail.size(); ++n) x[L.rail_v(r) + n] = 1e-3 * std::sin(0.7 * n + r);
  for (int n = 0; n < L.n_sleeper(); ++n) x[L.sleeper_v() + n] = 1e-3 * std::cos(1.3 * n);
  for (int n = 0; n < L.n_vehicle(); ++n) x[L.vehicle_v() + n] = 1e-3 * std::sin(2.1 * n);
  return x;
}

}  // namespace

TEST_CASE("One right-hand-side call allocates nothing", "[unit]") {
  const trackdyn::core::BuiltModel built = trackdyn::test::build(alloc_case());
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  REQUIRE(m.sleeper_types.size() == 2);
  REQUIRE(m.layout.n_nodes() > 0);
  REQUIRE(m.num_wheelsets() == 4);
  trackdyn::core::Workspace ws(m);
  REQUIRE(ws.sleeper_runs.size() == 3);
  const trackdyn::core::State x = test_state(m, scenario, ws);
  trackdyn::core::State dxdt(x.size());
  const trackdyn::core::Rhs rhs(m, scenario, ws);
  rhs(x, dxdt, 0.0);  // not counted: first touch
  const long before = g_allocations.load();
  rhs(x, dxdt, 0.0);
  const long after_one = g_allocations.load();
  // the case really loads every block: contact closed, some bed point open under the void, nodes moving
  const bool all_in_contact = ws.contact_force.minCoeff() > 0.0;
  const bool some_open = ws.bed_force.minCoeff() == 0.0;
  const double node_rate = dxdt.segment(m.layout.nodes(), m.layout.n_nodes()).cwiseAbs().maxCoeff();
  const long before_many = g_allocations.load();
  for (int k = 1; k <= 100; ++k) rhs(x, dxdt, 1e-4 * k);  // the wheels move over pads, the dip and the flat
  const long after = g_allocations.load();
  CHECK(after_one == before);
  CHECK(after == before_many);
  CHECK(dxdt.allFinite());
  CHECK(all_in_contact);
  CHECK(some_open);
  CHECK(node_rate > 0.0);
}

TEST_CASE("The batched right-hand side matches the modal equations sleeper by sleeper", "[unit]") {
  const trackdyn::core::BuiltModel built = trackdyn::test::build(alloc_case());
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  const trackdyn::core::StateLayout& L = m.layout;
  trackdyn::core::Workspace ws(m);
  const trackdyn::core::State x = test_state(m, scenario, ws);
  trackdyn::core::State dxdt(x.size());
  const double t = 3e-3;
  trackdyn::core::Rhs(m, scenario, ws)(x, dxdt, t);

  // Sleepers: v' = weight + psi_seat^T F_p - B^T F_b - c v - omega^2 q, each sleeper on its own, from the
  // model's per-type matrices (not the transposed copies the RHS uses); seat displacements = psi_seat q.
  int bed = 0;
  for (int i = 0; i < m.num_sleepers(); ++i) {
    const trackdyn::core::SleeperSite& site = m.sleepers[i];
    const trackdyn::core::SleeperType& type = m.sleeper_types[site.type];
    const int n = type.size();
    const Eigen::VectorXd q = x.segment(L.sleeper_q() + site.q_offset, n);
    const Eigen::VectorXd v = x.segment(L.sleeper_v() + site.q_offset, n);
    const Eigen::Index nb = type.bed.rows();
    for (int r = 0; r < 2; ++r) {
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += type.seat(r, k) * q[k];
      CHECK(close(ws.sleeper_seat_u[2 * i + r], s, kRoundOffRel, kRoundOffRel * q.cwiseAbs().maxCoeff()));
    }
    for (int k = 0; k < n; ++k) {
      double a = type.gravity[k] - type.coeff.c[k] * v[k] - type.coeff.omega2[k] * q[k];
      double scale = std::abs(type.gravity[k]) + std::abs(type.coeff.c[k] * v[k]) +
                     std::abs(type.coeff.omega2[k] * q[k]);
      for (int r = 0; r < 2; ++r) {
        a += type.seat(r, k) * ws.pad_force[2 * i + r];
        scale += std::abs(type.seat(r, k) * ws.pad_force[2 * i + r]);
      }
      for (Eigen::Index b = 0; b < nb; ++b) {
        a -= type.bed(b, k) * ws.bed_force[bed + b];
        scale += std::abs(type.bed(b, k) * ws.bed_force[bed + b]);
      }
      CHECK(close(dxdt[L.sleeper_v() + site.q_offset + k], a, 0.0, kRoundOffRel * scale));
    }
    bed += static_cast<int>(nb);
  }

  // Rails: v'_n = weight_n - Σ_i w_n(x_i) F_p,i + Σ_wheels w_n(x_w) F - c_n v_n - omega_n^2 q_n, with the exact
  // modes at the sleepers and the wheels (FreeFreeBeam::evaluate).
  const int nr = m.rail.size();
  Eigen::MatrixXd seat_w(nr, m.num_sleepers());
  Eigen::VectorXd wbuf(nr);
  for (int i = 0; i < m.num_sleepers(); ++i) {
    m.rail.beam->evaluate(m.sleepers[i].x, wbuf.data(), nullptr, nullptr, nullptr);
    seat_w.col(i) = wbuf;
  }
  Eigen::MatrixXd wheel_w(nr, m.num_wheelsets());
  for (int k = 0; k < m.num_wheelsets(); ++k) {
    m.rail.beam->evaluate(scenario.wheelset_position(m, k, t), wbuf.data(), nullptr, nullptr, nullptr);
    wheel_w.col(k) = wbuf;
  }
  double max_force = ws.contact_force.cwiseAbs().maxCoeff();
  for (int r = 0; r < 2; ++r) {
    for (int n = 0; n < nr; ++n) {
      const double q = x[L.rail_q(r) + n], v = x[L.rail_v(r) + n];
      double a = m.rail.gravity[n] - m.rail.coeff.c[n] * v - m.rail.coeff.omega2[n] * q;
      double scale = std::abs(m.rail.gravity[n]) + std::abs(m.rail.coeff.c[n] * v) +
                     std::abs(m.rail.coeff.omega2[n] * q);
      for (int i = 0; i < m.num_sleepers(); ++i) {
        a -= seat_w(n, i) * ws.pad_force[2 * i + r];
        scale += std::abs(seat_w(n, i) * ws.pad_force[2 * i + r]);
      }
      double wmax = 0.0;
      for (int k = 0; k < m.num_wheelsets(); ++k) {
        a += wheel_w(n, k) * ws.contact_force[2 * k + r];
        scale += std::abs(wheel_w(n, k) * ws.contact_force[2 * k + r]);
        wmax = std::max(wmax, std::abs(wheel_w(n, k)));
      }
      const double tol = kRoundOffRel * scale + kTableRel * wmax * max_force * m.num_wheelsets();
      CHECK(close(dxdt[L.rail_v(r) + n], a, 0.0, tol));
      CHECK(dxdt[L.rail_q(r) + n] == v);
    }
  }
}
