// A train of vehicles with different wheels: each wheelset gets its own vehicle's contact law and its own wheel
// radius and steel (finding 7 of issue 9: every wheel used vehicle 0's law and radius).
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>

#include "approx.hpp"
#include "sim_support.hpp"
#include "trackdyn/vehicle/statics.hpp"

namespace {

constexpr double kG = 9.81;           // [m/s^2], the model's gravity (docs/model.md §3)
constexpr double kRailE = 210e9;      // [Pa], kRailTable
constexpr double kRailG = 81e9;       // [Pa], kRailTable
constexpr double kHeadRadius = 1.0;   // rail head radius [m], set below
constexpr double kMass = 1800.0;      // wheelset mass [kg]
constexpr double kLoad = 100e3;       // dead load on each wheelset [N]

struct Wheel {
  double radius;  // [m]
  double e;       // [Pa]
  double nu;      // [-]
  /// The transverse profile radius that makes the contact circular: 1/R_p + 1/R_r = 1/R_w, so both relative
  /// curvatures are 1/(2 R_w) (Johnson §4.2), a sphere of radius R_w on a plane.
  double profile_radius() const { return 1.0 / (1.0 / radius - 1.0 / kHeadRadius); }
};
const Wheel kWheel1{0.46, 210e9, kRailE / (2.0 * kRailG) - 1.0};  // defaults: the rail's steel
const Wheel kWheel2{0.40, 190e9, 0.27};
constexpr double kLinear = 1.0e9;  // vehicle 3: linear contact [N/m]

std::string number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string train_case() {
  std::string s = R"(title = "train of three different wheelsets"
[simulation]
speed = "100 km/h"
start = "8 m"
end = "9 m"
)" + std::string(trackdyn::test::kRailTable) +
                  R"(head_radius = "1 m"
max_frequency = "1.5 kHz"
[sleeper]
model = "rigid"
mass = "270 kg"
support = "rail-seats"
[track]
end_clearance = "1 m"
[[section]]
name = "a"
sleepers = 30
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[[train.vehicle]]
type = "wheelset"
wheelset = { mass = "1.8 t", radius = "0.46 m", load = "100 kN", profile_radius = ")" +
                  number(kWheel1.profile_radius()) + R"( m" }
[[train.vehicle]]
type = "wheelset"
offset = "2.5 m"
wheelset = { mass = "1.8 t", radius = "0.40 m", load = "100 kN", profile_radius = ")" +
                  number(kWheel2.profile_radius()) + R"( m", youngs_modulus = "190 GPa", poisson_ratio = 0.27 }
[[train.vehicle]]
type = "wheelset"
offset = "5 m"
wheelset = { mass = "1.8 t", radius = "0.46 m", load = "100 kN" }
contact = { model = "linear", constant = "1000 kN/mm" }
)";
  return s;
}

/// Hertz constant of a sphere of radius R on a plane, F = (4/3) E* sqrt(R) delta^{3/2}, with
/// 1/E* = (1 - nu_w^2)/E_w + (1 - nu_r^2)/E_r (Johnson, Contact Mechanics, §4.2 eq. 4.22-4.23).
double sphere_constant(const Wheel& w) {
  const double nu_r = kRailE / (2.0 * kRailG) - 1.0;
  const double e_star = 1.0 / ((1.0 - w.nu * w.nu) / w.e + (1.0 - nu_r * nu_r) / kRailE);
  return 4.0 / 3.0 * e_star * std::sqrt(w.radius);
}

}  // namespace

TEST_CASE("train: each wheelset has its own vehicle's contact law, radius and steel", "[unit]") {
  const trackdyn::core::BuiltModel built = trackdyn::test::build(train_case());
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  REQUIRE(m.num_wheelsets() == 3);
  REQUIRE(m.contact.size() == 3);
  using trackdyn::contact::ContactModel;
  // The circular contact is the bisection's limit k' -> 1 of the elliptic solution: agreement to rounding of the
  // bisection (2 eps in k'), far below 1e-9.
  CHECK(m.contact[0].model == ContactModel::kHertz);
  CHECK_THAT(m.contact[0].hertz.constant, trackdyn::test::WithinRel(sphere_constant(kWheel1), 1e-9));
  CHECK(m.contact[1].model == ContactModel::kHertz);
  CHECK_THAT(m.contact[1].hertz.constant, trackdyn::test::WithinRel(sphere_constant(kWheel2), 1e-9));
  CHECK(m.contact[2].model == ContactModel::kLinear);
  CHECK(m.contact[2].linear.stiffness == kLinear);
  CHECK(m.vehicle->wheelset_radius(1) == 0.40);

  // Statics: each wheel carries half its wheelset's weight and load, and compresses by its own law.
  trackdyn::core::Workspace ws(m);
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
  trackdyn::core::State d(x.size());
  trackdyn::core::Rhs(m, scenario, ws)(x, d, 0.0);
  const double wheel_load = 0.5 * (kMass * kG + kLoad);
  const double expected[3] = {std::pow(wheel_load / sphere_constant(kWheel1), 2.0 / 3.0),
                              std::pow(wheel_load / sphere_constant(kWheel2), 2.0 / 3.0), wheel_load / kLinear};
  for (int j = 0; j < 6; ++j) {
    INFO("wheel " << j << ": force " << ws.contact_force[j] << " N, compression " << ws.delta[j] << " m");
    // the static residual tolerance of solve_static (1e-9 of the weight) bounds the force error
    CHECK_THAT(ws.contact_force[j], trackdyn::test::WithinRel(wheel_load, 1e-6));
    CHECK_THAT(ws.delta[j], trackdyn::test::WithinRel(expected[j / 2], 1e-6));
  }
}
