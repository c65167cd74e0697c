// Unit tests of the general vehicle model: layout, sign conventions (docs/model.md §2), structure of K and D, validation.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <string>
#include <vector>

#include "approx.hpp"
#include "trackdyn/vehicle/builders.hpp"
#include "trackdyn/vehicle/statics.hpp"
#include "trackdyn/vehicle/vehicle_model.hpp"
#include "vehicle_fixtures.hpp"

using trackdyn::InputError;
using trackdyn::test::WithinAbs;
using trackdyn::test::WithinRel;
using namespace trackdyn::vehicle;

namespace {
// Exact small-integer arithmetic on positions and unit displacements: only round-off of a few operations.
constexpr double kRoundOff = 1e-14;
// Eigenvalues of K computed by a symmetric eigensolver are exact to about n * eps * ||K||.
constexpr double kEigenRelative = 1e-10;

Body wheelset(const std::string& name, double x, double roll_inertia = 0.0) {
  Body b;
  b.name = name;
  b.mass = 1000.0;
  b.roll_inertia = roll_inertia;
  b.x = x;
  b.is_wheelset = true;
  b.radius = 0.45;
  return b;
}
}  // namespace

TEST_CASE("dofs follow the description, wheelsets are numbered from the front", "[unit][vehicle]") {
  VehicleDescription d;
  d.name = "test";
  d.rail_distance = 1.5;
  Body frame;
  frame.name = "frame";
  frame.mass = 2000.0;
  frame.pitch_inertia = 1500.0;
  frame.x = 11.0;
  d.bodies.push_back(wheelset("rear", 10.0, 500.0));  // listed first but behind
  d.bodies.push_back(frame);
  d.bodies.push_back(wheelset("front", 12.0));
  d.suspensions.push_back({"p1", "frame", "front", 12.0, 0.0, 1e6, 1e4});
  d.suspensions.push_back({"p2", "frame", "rear", 10.0, 0.0, 1e6, 1e4});
  VehicleModel m(d);

  const std::vector<std::string> names = {"rear.bounce", "rear.roll", "frame.bounce", "frame.pitch",
                                          "front.bounce"};
  CHECK(m.dof_names() == names);
  REQUIRE(m.num_wheelsets() == 2);
  CHECK(m.body_name(m.wheelset_body(0)) == "front");
  CHECK(m.body_name(m.wheelset_body(1)) == "rear");
  // Shifted so that the front wheelset is at x = 0.
  CHECK(m.wheelset_x(0) == 0.0);
  CHECK_THAT(m.wheelset_x(1), WithinAbs(-2.0, kRoundOff));
  CHECK_THAT(m.body_dofs(m.body_index("frame")).x, WithinAbs(-1.0, kRoundOff));
  CHECK(m.dof_index("frame.pitch") == 3);
  CHECK(m.dof_index("front.roll") == -1);
  CHECK(m.mass()[1] == 500.0);
  CHECK(m.mass()[3] == 1500.0);
  CHECK(m.wheelset_radius(0) == 0.45);
}

TEST_CASE("sign conventions: roll lowers the right side, pitch raises the front", "[unit][vehicle]") {
  const VehicleModel m(make_car(trackdyn::test::spec_car(1000.0, 3.0e5)));
  const int ws = 0;
  const BodyDofs& w = m.body_dofs(m.wheelset_body(ws));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_dofs());
  const double phi = 1e-3;
  q[w.roll] = phi;
  // z = z0 + y phi with y(right) = +rail_distance/2 (docs/model.md §2).
  CHECK_THAT(m.wheel_displacement(q, ws, 1), WithinRel(0.75 * phi, kRoundOff));
  CHECK_THAT(m.wheel_displacement(q, ws, 0), WithinRel(-0.75 * phi, kRoundOff));

  const int car = m.body_index("carbody");
  const BodyDofs& c = m.body_dofs(car);
  q.setZero();
  const double theta = 2e-3;
  q[c.pitch] = theta;
  // z = z0 - (x - x_c) theta: the front (x > x_c) rises (z < 0), the rear goes down.
  CHECK_THAT(m.point_displacement(q, car, c.x + 5.0, 0.0), WithinRel(-5.0 * theta, kRoundOff));
  CHECK_THAT(m.point_displacement(q, car, c.x - 5.0, 0.0), WithinRel(5.0 * theta, kRoundOff));
  q.setZero();
  q[c.roll] = phi;
  CHECK(m.point_displacement(q, car, c.x, 1.0) > 0.0);

  // The car body pitched nose-up extends the front secondary spring (tension, negative) and compresses the rear.
  q.setZero();
  q[c.pitch] = theta;
  int front = -1, rear = -1;
  for (int s = 0; s < m.num_suspensions(); ++s) {
    if (m.suspension_name(s) == "secondary1.left") front = s;
    if (m.suspension_name(s) == "secondary2.left") rear = s;
  }
  REQUIRE(front >= 0);
  REQUIRE(rear >= 0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.num_dofs());
  CHECK_THAT(m.suspension_force(q, zero, front), WithinRel(-0.4e6 * 8.75 * theta, kRoundOff));
  CHECK_THAT(m.suspension_force(q, zero, rear), WithinRel(0.4e6 * 8.75 * theta, kRoundOff));
}

TEST_CASE("a contact force pushes the wheel up; a downward load moves the body down", "[unit][vehicle]") {
  const VehicleModel m(make_car(trackdyn::test::spec_car()));
  const int n = m.num_dofs();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qd = Eigen::VectorXd::Zero(n), qdd(n);
  Eigen::VectorXd forces = Eigen::VectorXd::Zero(2 * m.num_wheelsets());
  const double f = 1e4;
  forces[2 * 2 + 1] = f;  // wheelset 2 (0-based), right wheel
  m.accelerations(q.data(), qd.data(), forces.data(), qdd.data(), false);
  const BodyDofs& w = m.body_dofs(m.wheelset_body(2));
  CHECK_THAT(qdd[w.bounce], WithinRel(-f / 1.8e3, kRoundOff));            // up
  CHECK_THAT(qdd[w.roll], WithinRel(-0.75 * f / 1000.0, kRoundOff));     // right side up
  for (int i = 0; i < n; ++i)
    if (i != w.bounce && i != w.roll) CHECK(qdd[i] == 0.0);

  // Gravity alone accelerates every body down at g.
  forces.setZero();
  m.accelerations(q.data(), qd.data(), forces.data(), qdd.data(), true);
  for (int b = 0; b < m.num_bodies(); ++b) CHECK_THAT(qdd[m.body_dofs(b).bounce], WithinRel(kGravity, kRoundOff));

  // A dead load on the car body, gravity off: on rigid rails the car body sinks by P (1/(2 k_s) + 1/(4 k_p)).
  auto p = trackdyn::test::spec_car();
  p.carbody_load = 50e3;
  const VehicleModel loaded(make_car(p));
  const RigidRailStatics s = solve_on_rigid_rails(loaded, false);
  const double expected = 50e3 * (1.0 / (2.0 * 0.8e6) + 1.0 / (4.0 * 1.2e6));
  CHECK_THAT(s.displacement[loaded.dof_index("carbody.bounce")], WithinRel(expected, 1e-12));
}

TEST_CASE("K and D are symmetric PSD; a free car keeps its rigid-body modes", "[unit][vehicle]") {
  // Null space by hand: the suspension of a car is statically determinate on its wheelsets, so every spring
  // element is unstretched exactly when each bogie follows its two wheelsets and the car body its two bogie
  // pivots. Free parameters: the 4 wheelset bounces; wheelset roll is held by a non-rolling bogie through the
  // left/right primary halves; when every body rolls, all rolls must be equal (one more parameter).
  struct Case {
    double wheelset_roll, carbody_roll, bogie_roll;
    int null_space;
  };
  for (const Case c : {Case{0.0, 0.0, 0.0, 4}, Case{1000.0, 0.0, 0.0, 4}, Case{1000.0, 3e5, 2e3, 5}}) {
    auto p = trackdyn::test::spec_car(c.wheelset_roll, c.carbody_roll);
    p.bogie.roll_inertia = c.bogie_roll;
    const VehicleModel m(make_car(p));
    for (const Eigen::MatrixXd* a : {&m.stiffness(), &m.damping()}) {
      CHECK(((*a) - a->transpose()).cwiseAbs().maxCoeff() == 0.0);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(*a);
      const double top = es.eigenvalues().cwiseAbs().maxCoeff();
      CHECK(es.eigenvalues().minCoeff() >= -kEigenRelative * top);
      const auto zero = (es.eigenvalues().array().abs() <= kEigenRelative * top).count();
      CHECK(zero == c.null_space);
    }
    // The rigid bounce z_b = 1 and the rigid pitch z_b = -x_b theta, pitch = theta, are in the null space.
    Eigen::VectorXd bounce = Eigen::VectorXd::Zero(m.num_dofs()), pitch = bounce;
    for (int b = 0; b < m.num_bodies(); ++b) {
      const BodyDofs& d = m.body_dofs(b);
      bounce[d.bounce] = 1.0;
      pitch[d.bounce] = -d.x;
      if (d.pitch >= 0) pitch[d.pitch] = 1.0;
    }
    const double scale = m.stiffness().cwiseAbs().maxCoeff();
    CHECK((m.stiffness() * bounce).cwiseAbs().maxCoeff() <= kEigenRelative * scale);
    CHECK((m.stiffness() * pitch).cwiseAbs().maxCoeff() <= kEigenRelative * scale * 30.0);  // |x| <= 22.5 m
    if (c.null_space == 5) {  // every body rolls: the rigid roll, all roll = 1, is free as well
      Eigen::VectorXd roll = Eigen::VectorXd::Zero(m.num_dofs());
      for (int b = 0; b < m.num_bodies(); ++b) roll[m.body_dofs(b).roll] = 1.0;
      CHECK((m.stiffness() * roll).cwiseAbs().maxCoeff() <= kEigenRelative * scale);
    }
  }
}

TEST_CASE("wheel matrix, wheel displacement and wheel force agree", "[unit][vehicle]") {
  const VehicleModel m(make_car(trackdyn::test::spec_car()));
  const int n = m.num_dofs();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = 1e-3 * (i + 1) * (i % 2 ? -1.0 : 1.0);
  const Eigen::VectorXd z = m.wheel_matrix() * q;
  Eigen::VectorXd forces(2 * m.num_wheelsets());
  for (int k = 0; k < forces.size(); ++k) forces[k] = 1e4 * (k + 1);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (int w = 0; w < m.num_wheelsets(); ++w)
    for (int r = 0; r < 2; ++r) {
      CHECK_THAT(m.wheel_displacement(q, w, r), WithinAbs(z[2 * w + r], kRoundOff));
      m.add_wheel_force(w, r, forces[2 * w + r], f.data());
    }
  const Eigen::VectorXd expected = -m.wheel_matrix().transpose() * forces;
  CHECK((f - expected).cwiseAbs().maxCoeff() <= kRoundOff * forces.cwiseAbs().maxCoeff());
}

TEST_CASE("invalid descriptions report every problem", "[input][vehicle]") {
  VehicleDescription d;
  d.rail_distance = -1.0;
  Body b;
  b.name = "carbody";
  b.mass = -5.0;
  d.bodies.push_back(b);
  d.bodies.push_back(b);  // duplicate name
  Body w = wheelset("ws", 0.0);
  w.radius = 0.0;
  w.pitch_inertia = 3.0;
  d.bodies.push_back(w);
  d.suspensions.push_back({"s", "carbody", "nobody", 0.0, 0.0, -1.0, 0.0});
  try {
    VehicleModel m(d);
    FAIL("no InputError");
  } catch (const InputError& e) {
    std::vector<std::string> keys;
    for (const auto& p : e.problems()) keys.push_back(p.key);
    auto has = [&](const std::string& k) { return std::find(keys.begin(), keys.end(), k) != keys.end(); };
    CHECK(has("rail_distance"));
    CHECK(has("body.carbody.mass"));
    CHECK(has("body.carbody.name"));
    CHECK(has("wheelset.ws.radius"));
    CHECK(has("wheelset.ws.pitch_inertia"));
    CHECK(has("suspension.s.between"));
    CHECK(has("suspension.s.stiffness"));
    CHECK(std::string(e.what()).find("expected > 0 kg, got -5") != std::string::npos);
  }
  VehicleDescription no_wheelset;
  no_wheelset.bodies.push_back(b);
  no_wheelset.bodies.back().mass = 1.0;
  CHECK_THROWS_AS(VehicleModel(no_wheelset), InputError);
}
