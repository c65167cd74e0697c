// Statics of the coupled model against an independent static FE rail (fe_rail.hpp) and the closed-form
// infinite beam on a Winkler bed.
#include <catch2/catch.hpp>
#include <cstdio>
#include <sstream>

#include "approx.hpp"
#include "fe_rail.hpp"
#include "sim_support.hpp"

namespace {

using trackdyn::test::FeRail;
using trackdyn::test::RailSection;
using trackdyn::test::series;

/// issue target for the statics of the default settings (3 kHz and the static correction).
constexpr double kStaticTargetRel = 0.005;
/// The truncation error at 2 kHz with the static correction, pad-to-pad cross terms included (issue 10).
constexpr double kPadCrossRel = 1e-3;
/// The FE element is exact for nodal loads; only the dense LDLT solve's round-off remains.
constexpr double kFeExactRel = 1e-9;

struct TrackCase {
  int sleepers = 30;
  double spacing = 0.6;         // [m]
  double pad = 120e6;           // per rail seat [N/m]
  double ballast = 180e6;       // per sleeper [N/m]
  double max_frequency = 3000;  // [Hz]
  double load_x = 8.7;          // wheelset position [m]
  double load = 200e3;          // dead load on the wheelset [N]
  std::string theory = "timoshenko";
  bool static_correction = true;  // rail.static_correction
};

/// Bilateral ballast: the FE springs pull as well as push (with tensionless ballast and gravity off the rail
/// lifts off the sleepers beyond ~3 pi / (4 beta) from the load, as a beam on a tensionless bed must).
std::string case_text(const TrackCase& t) {
  std::ostringstream s;
  s.precision(17);
  std::string rail = trackdyn::test::kRailTable;
  rail.replace(rail.find("timoshenko"), 10, t.theory);
  s << "title = \"statics\"\n[simulation]\nanalysis = \"static\"\ngravity = false\n"
    << "start = \"" << t.load_x << " m\"\nend = \"" << t.load_x << " m\"\n"
    << rail << "max_frequency = \"" << t.max_frequency << " Hz\"\nstatic_correction = "
    << (t.static_correction ? "true" : "false") << "\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"270 kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\nend_clearance = \"1 m\"\noverhang = \"0.3 m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = " << t.sleepers << "\nspacing = \"" << t.spacing << " m\"\n"
    << "pad = { stiffness = \"" << t.pad << " N/m\", damping = \"15 kNs/m\" }\n"
    << "ballast = { stiffness = \"" << t.ballast << " N/m\", damping = \"60 kNs/m\", tensionless = false }\n"
    << "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"1.8 t\", radius = \"0.46 m\", load = \"" << t.load
    << " N\" }\n";
  return s.str();
}

struct Result {
  double u_wheel = 0;      // rail under the left wheel [m]
  double max_pad = 0;      // [N]
  double max_ballast = 0;  // [N]
};

Result solve_model(const TrackCase& t) {
  const auto built = trackdyn::test::build(case_text(t));
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  trackdyn::core::Workspace ws(m);
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
  trackdyn::core::State d(x.size());
  trackdyn::core::Rhs(m, scenario, ws)(x, d, 0.0);
  return {ws.rail_u_wheel[0], ws.pad_force.maxCoeff(), ws.ballast_force.maxCoeff()};
}

/// The FE reference: one rail, nodes at the ends, every sleeper, every mid-span and the load; a spring
/// k_eq = series(k_pad, k_ballast / 2) per rail seat (a rigid sleeper on rail-seat supports: each seat is a
/// pad on half the ballast), P/2 at the load.
Result solve_fe(const TrackCase& t, bool timoshenko = true) {
  RailSection sec;
  sec.timoshenko = timoshenko;
  const double overhang = 0.3;
  const double length = 2 * overhang + (t.sleepers - 1) * t.spacing;
  std::vector<double> nodes = {0.0, length, t.load_x};
  std::vector<double> sx;
  for (int i = 0; i < t.sleepers; ++i) {
    sx.push_back(overhang + i * t.spacing);
    nodes.push_back(sx.back());
    if (i + 1 < t.sleepers) nodes.push_back(sx.back() + 0.5 * t.spacing);
  }
  FeRail fe(sec, nodes);
  const double k_eq = series(t.pad, 0.5 * t.ballast);
  for (double x : sx) fe.add_spring(x, k_eq);
  fe.add_force(t.load_x, 0.5 * t.load);
  fe.solve();
  Result r;
  r.u_wheel = fe.displacement(t.load_x);
  for (double x : sx) r.max_pad = std::max(r.max_pad, k_eq * fe.displacement(x));
  r.max_ballast = 2.0 * r.max_pad;  // both rails load the sleeper alike
  return r;
}

double rel_err(double a, double ref) { return std::abs(a - ref) / std::abs(ref); }

}  // namespace

TEST_CASE("FE reference: simply supported Timoshenko beam, central load", "[unit]") {
  // Independent check of the test's own FE element: w = P L^3 / (48 EI) + P L / (4 kGA) (Timoshenko 1921).
  RailSection s;
  const double l = 1.3, p = 1e5;
  FeRail fe(s, {0.0, 0.5 * l, l});
  const double huge = 1e20;  // a support much stiffer than the beam (relative error ~ 1e-12)
  fe.add_spring(0.0, huge);
  fe.add_spring(l, huge);
  fe.add_force(0.5 * l, p);
  fe.solve();
  const double exact = p * l * l * l / (48 * s.ei()) + p * l / (4 * s.kga());
  CHECK_THAT(fe.displacement(0.5 * l), trackdyn::test::WithinRel(exact, kFeExactRel));
}

TEST_CASE("statics: wheelset on discrete rigid-sleeper supports vs FE Timoshenko rail", "[verification]") {
  const double s = 0.6, x_sleeper = 0.3 + 14 * s;
  for (const double load_x : {x_sleeper, x_sleeper + 0.5 * s}) {
    TrackCase t;
    t.load_x = load_x;
    const Result ref = solve_fe(t);
    const Result got = solve_model(t);
    INFO("load at x = " << load_x << " m: rail u model " << got.u_wheel << " FE " << ref.u_wheel
                        << "; pad " << got.max_pad << " / " << ref.max_pad << "; ballast " << got.max_ballast
                        << " / " << ref.max_ballast);
    CHECK(rel_err(got.u_wheel, ref.u_wheel) <= kStaticTargetRel);
    CHECK(rel_err(got.max_pad, ref.max_pad) <= kStaticTargetRel);
    CHECK(rel_err(got.max_ballast, ref.max_ballast) <= kStaticTargetRel);
  }
}

TEST_CASE("statics: truncation error against max_frequency (table for VALIDATION.md)", "[verification]") {
  const double s = 0.6, x_sleeper = 0.3 + 14 * s;
  std::ostringstream table;
  table << "max_frequency [Hz] | static correction | error u over sleeper | u mid-span | max pad | max ballast\n";
  double err3k = 1.0, err2k = 1.0;
  for (const double f : {1000.0, 2000.0, 3000.0, 5000.0}) {
    double worst[2] = {0, 0};  // [without, with]
    for (const bool correction : {false, true}) {
      double e[4] = {0, 0, 0, 0};
      for (int k = 0; k < 2; ++k) {
        TrackCase t;
        t.max_frequency = f;
        t.static_correction = correction;
        t.load_x = k == 0 ? x_sleeper : x_sleeper + 0.5 * s;
        const Result ref = solve_fe(t);
        const Result got = solve_model(t);
        e[k] = rel_err(got.u_wheel, ref.u_wheel);
        e[2] = std::max(e[2], rel_err(got.max_pad, ref.max_pad));
        e[3] = std::max(e[3], rel_err(got.max_ballast, ref.max_ballast));
      }
      char line[160];
      std::snprintf(line, sizeof line, "%6.0f | %-3s | %.3e | %.3e | %.3e | %.3e\n", f, correction ? "on" : "off",
                    e[0], e[1], e[2], e[3]);
      table << line;
      worst[correction ? 1 : 0] = std::max({e[0], e[1], e[2], e[3]});
    }
    // The correction adds the omitted modes' static flexibility: it must bring the model closer to the FE.
    CHECK(worst[1] < worst[0]);
    if (f == 3000.0) err3k = worst[1];
    if (f == 2000.0) err2k = worst[1];
  }
  std::cout << "\n[test_sim] static truncation error vs FE (wheelset 200 kN, 60E1, 0.6 m, pad 120 kN/mm, "
               "ballast 180 kN/mm):\n"
            << table.str();
  WARN(table.str());
  CHECK(err3k <= kStaticTargetRel);
  // At 2 kHz the kernel reaches further than at 3 kHz: without the pad-to-pad cross terms the error was
  // 2.5e-3 (mid-span), with them 8.9e-4 (max pad).
  CHECK(err2k <= kPadCrossRel);
}

TEST_CASE("statics: soft supports 0.1 m apart vs infinite beam on a Winkler bed", "[verification]") {
  // 121 rigid sleepers 0.1 m apart (12.6 m rail); k_eq = series(2 MN/m, 4/2 MN/m) = 1 MN/m per seat, so the
  // bed modulus is k = 10 MN/m^2, beta = 0.79 1/m: the ends (6.3 m away, beta d = 5) add ~e^{-2 beta d} = 5e-5,
  // the discreteness (beta s = 0.08) ~ 1e-4 (measured below with the FE model).
  for (const std::string theory : {"timoshenko", "euler-bernoulli"}) {
    RailSection sec;
    sec.timoshenko = theory == "timoshenko";
    TrackCase t;
    t.sleepers = 121;
    t.spacing = 0.1;
    t.pad = 2e6;
    t.ballast = 4e6;
    t.theory = theory;
    t.load = 20e3;
    const double k_bed = series(t.pad, 0.5 * t.ballast) / t.spacing;
    const double w0 = trackdyn::test::winkler_point_deflection(sec, k_bed, 0.5 * t.load);
    for (const double load_x : {0.3 + 60 * 0.1, 0.3 + 60.5 * 0.1}) {
      t.load_x = load_x;
      const Result got = solve_model(t);
      const Result fe = solve_fe(t, sec.timoshenko);
      INFO(theory << " load at x = " << load_x << ": model " << got.u_wheel << " m, closed form " << w0
                  << " m (err " << rel_err(got.u_wheel, w0) << "), discrete FE " << fe.u_wheel << " (err "
                  << rel_err(fe.u_wheel, w0) << ")");
      CHECK(rel_err(got.u_wheel, w0) <= kStaticTargetRel);
      std::cout << "[test_sim] Winkler " << theory << " x = " << load_x << ": model err "
                << rel_err(got.u_wheel, w0) << ", discrete FE err " << rel_err(fe.u_wheel, w0) << "\n";
    }
  }
}
