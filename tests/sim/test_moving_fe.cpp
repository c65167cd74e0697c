// A moving wheel on a discretely supported track: the modal solver (rk4, modes to 3 kHz with the static
// correction) against an independent time-domain FE model (fe_dynamic.hpp: Timoshenko elements, consistent
// mass, Newmark average acceleration, Newton on Hertz and on the unilateral ballast in every step).
// The case is symmetric (two rails in phase, rigid sleepers supported under the rail seats), so the FE models
// one rail with half the wheelset, half the dead load and half of each sleeper's mass and ballast.
// Both start from their own static equilibrium with the wheel at the start position.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "approx.hpp"
#include "fe_dynamic.hpp"
#include "sim_support.hpp"
#include "trackdyn/core/filter.hpp"

namespace {

using trackdyn::test::FeTrack;
using trackdyn::test::FeTrackParameters;

constexpr int kSleepers = 30;            // rail 18 m
constexpr double kSpacing = 0.6;         // [m]
constexpr double kOverhang = 0.3;        // [m]
constexpr double kPad = 120e6;           // per rail seat [N/m]
constexpr double kPadDamping = 15e3;     // per rail seat [N s/m]
constexpr double kBallast = 180e6;       // per sleeper [N/m]
constexpr double kBallastDamping = 60e3; // per sleeper [N s/m]
constexpr double kSleeperMass = 270.0;   // [kg]
constexpr double kWheelsetMass = 1800.0; // [kg]
constexpr double kLoad = 150e3;          // dead load on the wheelset [N]
constexpr double kHertz = 93.7e9;        // C_H [N/m^1.5]
constexpr double kStart = 3.0;           // wheel at t = 0 [m]
constexpr double kEnd = 12.0;            // wheel at the end [m]
constexpr double kStep = 10e-6;          // h of both integrators [s]
constexpr double kDipX = 8.4, kDipLength = 0.5, kDipDepth = 0.1e-3;  // cosine dip [m]
constexpr int kWindowFirst = 10, kWindowLast = 20;  // ten bays: sleepers 10..20 (1-based), x = 5.7..11.7 m
constexpr double kLowpass = 500.0;       // [Hz]
constexpr int kHanging = 16;             // 1-based, x = 9.3 m

/// Tolerance on the filtered extremes. Independent error sources, each estimated: the modal truncation at
/// 3 kHz with the static correction (statics within ~5e-5 of FE, test_statics: ~4 N of an 84 kN wheel load),
/// the FE discretisation (8 elements per bay: the bending wavelength at 500 Hz is ~2 m, 27 elements), the
/// time integrators (Newmark's period error (omega h)^2/12 = 1e-5 at 500 Hz; rk4's is smaller) and the
/// rail's interior compliance between FE nodes (exact static, quasi-static in dynamics). Together well under
/// 0.1 kN (measured: at most 81 N, VALIDATION.md); 0.25 kN is 0.3 % of the static wheel load and 1.3-5 % of the dynamic
/// range of the filtered force (4.7 kN at 50 km/h, 19 kN at 100 and 200 km/h).
constexpr double kForceTol = 250.0;
/// The static rail deflection under the wheel at the start (mid-span): the truncation table of VALIDATION.md
/// gives 5.5e-4 at mid-span with modes to 3 kHz (5e-5 over a sleeper); measured here 3.4e-4.
constexpr double kStaticRel = 1e-3;
/// The largest ballast forces at and next to a hanging sleeper (the 2 %). The hanging sleeper's own
/// largest force comes from the impact on closing and depends on the sleeper's velocity, where the modal
/// truncation shows most: measured at the 1 mm void, modal 3 kHz 15 056 N, 5 kHz 15 242 N, FE 15 205 N
/// (8 elements per bay) and 15 205 N (16): the FE is converged and the modal model approaches it from both
/// sides as modes are added (-1.0 %, +0.24 %); the neighbours agree to 0.3 %.
constexpr double kBallastRel = 0.02;

std::string case_text(double speed, bool tensionless, double gap) {
  std::ostringstream s;
  s.precision(17);
  s << "title = \"moving wheel vs FE\"\n[simulation]\nspeed = \"" << speed << " m/s\"\nstart = \"" << kStart
    << " m\"\nend = \"" << kEnd << " m\"\ntime_step = \"" << kStep << " s\"\n"
    << trackdyn::test::kRailTable << "damping_ratio = 0\nmax_frequency = \"3 kHz\"\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"" << kSleeperMass << " kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\noverhang = \"" << kOverhang << " m\"\nend_clearance = \"1 m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = " << kSleepers << "\nspacing = \"" << kSpacing << " m\"\n"
    << "pad = { stiffness = \"" << kPad << " N/m\", damping = \"" << kPadDamping << " N s/m\" }\n"
    << "ballast = { stiffness = \"" << kBallast << " N/m\", damping = \"" << kBallastDamping
    << " N s/m\", tensionless = " << (tensionless ? "true" : "false") << " }\n";
  if (gap > 0)
    s << "[[void]]\nsleepers = " << kHanging << "\ngap = \"" << gap << " m\"\ngap_reference = \"self-weight\"\n";
  s << "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"" << kWheelsetMass << " kg\", radius = \"0.46 m\", load = \""
    << kLoad << " N\" }\ncontact = { model = \"hertz\", constant = \"" << kHertz << " N/m^1.5\" }\n"
    << "[[irregularity]]\nrails = \"both\"\nshape = \"cosine\"\nx = \"" << kDipX << " m\"\nlength = \"" << kDipLength
    << " m\"\ndepth = \"" << kDipDepth << " m\"\n";
  return s.str();
}

FeTrackParameters fe_parameters(bool tensionless) {
  FeTrackParameters p;
  p.sleepers = kSleepers;
  p.spacing = kSpacing;
  p.overhang = kOverhang;
  p.elements_per_bay = 8;
  p.pad_stiffness = kPad;
  p.pad_damping = kPadDamping;
  p.sleeper_mass = 0.5 * kSleeperMass;
  p.ballast_stiffness = 0.5 * kBallast;
  p.ballast_damping = 0.5 * kBallastDamping;
  p.tensionless = tensionless;
  p.wheel_mass = 0.5 * kWheelsetMass;
  p.wheel_load = 0.5 * kLoad;
  p.hertz_constant = kHertz;
  p.gravity = trackdyn::core::kGravity;
  p.dip_x = kDipX;
  p.dip_length = kDipLength;
  p.dip_depth = kDipDepth;
  return p;
}

struct History {
  std::vector<double> x, force;       ///< wheel position [m], contact force of wheel 0 [N] at t_k = k h
  std::vector<double> ballast_max;    ///< per sleeper: largest ballast force of the whole sleeper [N]
  double static_rail = 0;             ///< static rail deflection under the wheel [m]
  double static_force = 0;            ///< [N]
  double gap_weightless = 0;          ///< the hanging sleeper's clearance in the weightless state [m]
};

long num_steps(double speed) { return std::lround((kEnd - kStart) / speed / kStep); }

History run_modal(const std::string& text, double speed, bool hanging) {
  const auto built = trackdyn::test::build(text);
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  trackdyn::core::Workspace ws(m);
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
  trackdyn::core::State d(x.size());
  trackdyn::core::Rhs(m, scenario, ws)(x, d, 0.0);
  History h;
  if (hanging) h.gap_weightless = built.info.gap_weightless[kHanging - 1];
  h.static_rail = ws.rail_u_wheel[0];
  h.static_force = ws.contact_force[0];
  h.ballast_max.assign(kSleepers, 0.0);
  auto record = [&] {
    h.x.push_back(ws.wheel_x[0]);
    h.force.push_back(ws.contact_force[0]);
    for (int i = 0; i < kSleepers; ++i) h.ballast_max[i] = std::max(h.ballast_max[i], ws.ballast_force[i]);
  };
  record();
  trackdyn::test::integrate_rk4(m, scenario, ws, x, 0.0, kStep, num_steps(speed),
                                [&](const trackdyn::core::State&, double) { record(); });
  return h;
}

History run_fe(FeTrackParameters p, double speed, double gap) {
  History h;
  if (gap > 0) {
    // The void's clearance is given under the track's own weight (docs/model.md §2): the ballast surface lies `gap`
    // below the sag of the unsupported sleeper.
    FeTrack self(p);
    self.solve_static(0.0, false, kHanging - 1);
    p.gap.assign(kSleepers, 0.0);
    p.gap[kHanging - 1] = self.sleeper_displacement(kHanging - 1) + gap;
    h.gap_weightless = p.gap[kHanging - 1];
  }
  FeTrack fe(p);
  fe.solve_static(kStart);
  h.static_rail = fe.rail_under_wheel();
  h.static_force = fe.contact_force();
  h.ballast_max.assign(kSleepers, 0.0);
  auto record = [&](double xw) {
    h.x.push_back(xw);
    h.force.push_back(fe.contact_force());
    for (int i = 0; i < kSleepers; ++i) h.ballast_max[i] = std::max(h.ballast_max[i], 2.0 * fe.ballast_force(i));
  };
  record(kStart);
  const long n = num_steps(speed);
  for (long k = 1; k <= n; ++k) {
    const double xw = kStart + speed * (k * kStep);
    fe.step(kStep, xw);
    record(xw);
  }
  return h;
}

struct Extremes {
  double max = -1e300, min = 1e300;
};

/// Extremes of the 500 Hz zero-phase low-passed force while the wheel is over the ten bays.
Extremes window_extremes(const History& h) {
  const std::vector<double> f = trackdyn::core::lowpass_zero_phase(h.force, 1.0 / kStep, kLowpass);
  const double x0 = kOverhang + (kWindowFirst - 1) * kSpacing, x1 = kOverhang + (kWindowLast - 1) * kSpacing;
  Extremes e;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (h.x[i] >= x0 && h.x[i] <= x1) {
      e.max = std::max(e.max, f[i]);
      e.min = std::min(e.min, f[i]);
    }
  return e;
}

}  // namespace

TEST_CASE("FE reference: the Timoshenko element against the closed-form stiffness and the rigid-body mass",
          "[verification]") {
  // The quadrature element (fe_dynamic.hpp) against Przemieniecki's closed form (fe_rail.hpp's formula), and
  // its consistent mass must carry the exact rigid-translation mass rho A L.
  const trackdyn::test::RailSection sec;
  constexpr double kLe = 0.075;  // [m]
  const trackdyn::test::TimoshenkoElement el(sec, kLe);
  const double phi = 12.0 * sec.ei() / (sec.kga() * kLe * kLe);
  Eigen::Matrix4d ke;
  const double l = kLe;
  ke << 12, 6 * l, -12, 6 * l, 6 * l, (4 + phi) * l * l, -6 * l, (2 - phi) * l * l, -12, -6 * l, 12, -6 * l,
      6 * l, (2 - phi) * l * l, -6 * l, (4 + phi) * l * l;
  ke *= sec.ei() / ((1 + phi) * l * l * l);
  constexpr double kMatrixRel = 1e-9;  // quadrature exact; only the 4x4 inverse's rounding remains
  CHECK((el.stiffness() - ke).norm() <= kMatrixRel * ke.norm());
  const Eigen::Vector4d translation(1, 0, 1, 0);
  CHECK_THAT(translation.dot(el.mass() * translation),
             trackdyn::test::WithinRel(sec.density * sec.area * kLe, kMatrixRel));
  CHECK_THAT(el.uniform_load()[0], trackdyn::test::WithinRel(0.5 * kLe, kMatrixRel));
  CHECK_THAT(el.uniform_load()[1], trackdyn::test::WithinRel(kLe * kLe / 12.0, kMatrixRel));
}

TEST_CASE("moving wheel on discrete supports: modal solver against time-domain FE", "[verification]") {
  for (const double kmh : {50.0, 100.0, 200.0}) {
    const double v = kmh / 3.6;
    const History modal = run_modal(case_text(v, false, 0.0), v, false);
    const History fe = run_fe(fe_parameters(false), v, 0.0);
    REQUIRE(modal.force.size() == fe.force.size());
    const Extremes a = window_extremes(modal), b = window_extremes(fe);
    INFO(kmh << " km/h: static rail deflection modal " << modal.static_rail << " m, FE " << fe.static_rail
             << " m; filtered max modal " << a.max << " N, FE " << b.max << " N; min modal " << a.min << " N, FE "
             << b.min << " N");
    std::cout << "[test_moving_fe] " << kmh << " km/h: static force modal " << modal.static_force << " N, FE "
              << fe.static_force << " N; static rail deflection modal " << modal.static_rail << " m, FE "
              << fe.static_rail << " m; 500 Hz max modal " << a.max << " N, FE " << b.max << " N (diff "
              << a.max - b.max << "); min modal " << a.min << " N, FE " << b.min << " N (diff " << a.min - b.min
              << ")\n";
    CHECK_THAT(modal.static_force, trackdyn::test::WithinRel(fe.static_force, 1e-9));
    CHECK_THAT(modal.static_rail, trackdyn::test::WithinRel(fe.static_rail, kStaticRel));
    CHECK_THAT(a.max, trackdyn::test::WithinAbs(b.max, kForceTol));
    CHECK_THAT(a.min, trackdyn::test::WithinAbs(b.min, kForceTol));
    // Not trivial: the response departs from the static force by much more than the tolerance.
    CHECK(a.max - a.min > 8 * kForceTol);
  }
}

TEST_CASE("moving wheel over a hanging sleeper: modal solver against time-domain FE", "[verification]") {
  constexpr double kSpeed = 100.0 / 3.6;  // [m/s]
  for (const double gap : {0.5e-3, 1.0e-3}) {
    const History modal = run_modal(case_text(kSpeed, true, gap), kSpeed, true);
    const History fe = run_fe(fe_parameters(true), kSpeed, gap);
    std::cout << "[test_moving_fe] void " << gap * 1e3 << " mm: weightless clearance modal "
              << modal.gap_weightless << " m, FE " << fe.gap_weightless << " m\n";
    CHECK_THAT(modal.gap_weightless, trackdyn::test::WithinRel(fe.gap_weightless, kStaticRel));
    for (const int s : {kHanging - 1, kHanging, kHanging + 1}) {
      const double a = modal.ballast_max[s - 1], b = fe.ballast_max[s - 1];
      INFO("void " << gap << " m, sleeper " << s << ": largest ballast force modal " << a << " N, FE " << b
                   << " N");
      std::cout << "[test_moving_fe] void " << gap * 1e3 << " mm, sleeper " << s << ": largest ballast force modal "
                << a << " N, FE " << b << " N (rel diff " << (a - b) / b << ")\n";
      CHECK_THAT(a, trackdyn::test::WithinRel(b, kBallastRel));
    }
  }
}
