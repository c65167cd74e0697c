// A hanging sleeper: its ballast force is exactly zero while the gap is open, and the void's clearance in the
// weightless state matches a hand calculation with the FE rail (fe_rail.hpp) under the track's own weight.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <sstream>

#include "approx.hpp"
#include "fe_rail.hpp"
#include "sim_support.hpp"

namespace {

constexpr int kSleepers = 20;
constexpr int kHanging = 10;          // 1-based
constexpr double kSpacing = 0.6;      // [m]
constexpr double kOverhang = 0.3;     // [m]
constexpr double kGap = 1e-3;         // self-weight clearance [m]
constexpr double kPad = 120e6;        // per rail seat [N/m]
constexpr double kBallast = 180e6;    // per sleeper [N/m]
constexpr double kSleeperMass = 270;  // [kg]
constexpr double kG = 9.81;           // [m/s^2]
/// The sag is a static deflection under point loads at sleepers only (no wheel on a sleeper), where the
/// statics test measures ~0.2 % truncation error at 3 kHz; 0.5 % is the statics target.
constexpr double kSagRel = 0.005;

/// The static clearance with the wheel 3.9 m away (beta x ~ 5: its influence is e^{-5} cos(.) of a ~1 mm
/// deflection) stays within 1 % of the self-weight clearance.
constexpr double kOpenGapRel = 0.01;

std::string hanging_case(const std::string& vehicle_start, const std::string& gap = "1 mm",
                         const std::string& reference = "self-weight") {
  return std::string(R"(title = "hanging sleeper"
[simulation]
speed = "100 km/h"
start = ")") + vehicle_start + R"("
end = "10.5 m"
time_step = "10 us"
)" + trackdyn::test::kRailTable +
         R"(max_frequency = "3 kHz"
[sleeper]
model = "rigid"
mass = "270 kg"
support = "rail-seats"
[track]
end_clearance = "1 m"
[[section]]
name = "a"
sleepers = 20
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[[void]]
sleepers = 10
gap = ")" + gap + R"("
gap_reference = ")" + reference + R"("
[vehicle]
type = "wheelset"
wheelset = { mass = "1.8 t", radius = "0.46 m", load = "150 kN" }
)";
}

/// Sag of the hanging sleeper under the track's own weight with its support removed, by hand: the FE rail
/// (per rail) under its weight rho A g; each supported seat a spring k_eq = series(k_pad, k_b/2) that is
/// neutral at u0 = m_s g / k_b (the sleeper's own weight, m_s g / 2 per seat, on k_b / 2); the hanging sleeper's
/// weight m_s g / 2 per seat hanging from the rail through its pad: sag = u_rail + (m_s g / 2) / k_pad.
double hand_sag() {
  trackdyn::test::RailSection sec;
  const double length = 2 * kOverhang + (kSleepers - 1) * kSpacing;
  std::vector<double> nodes = {0.0, length};
  for (int i = 0; i < kSleepers; ++i) {
    nodes.push_back(kOverhang + i * kSpacing);
    if (i + 1 < kSleepers) nodes.push_back(kOverhang + (i + 0.5) * kSpacing);
  }
  trackdyn::test::FeRail fe(sec, nodes);
  fe.add_uniform(sec.density * sec.area * kG);
  const double k_eq = trackdyn::test::series(kPad, 0.5 * kBallast);
  const double xh = kOverhang + (kHanging - 1) * kSpacing;
  for (int i = 0; i < kSleepers; ++i)
    if (i + 1 != kHanging) fe.add_spring(kOverhang + i * kSpacing, k_eq, kSleeperMass * kG / kBallast);
  fe.add_force(xh, 0.5 * kSleeperMass * kG);
  fe.solve();
  return fe.displacement(xh) + 0.5 * kSleeperMass * kG / kPad;
}

}  // namespace

TEST_CASE("hanging sleeper: void clearances against a hand calculation", "[verification]") {
  const auto built = trackdyn::test::build(hanging_case("1.5 m"));
  const int i = kHanging - 1;
  const double sag = hand_sag();
  const double model_sag = built.info.gap_weightless[i] - built.info.gap_self_weight[i];
  INFO("gap self-weight " << built.info.gap_self_weight[i] << " m, weightless " << built.info.gap_weightless[i]
                          << " m; sag model " << model_sag << " m, hand " << sag << " m");
  std::cout << "[test_sim] hanging sleeper sag under self-weight: model " << model_sag << " m, hand (FE) " << sag
            << " m, rel err " << std::abs(model_sag - sag) / sag << "\n";
  CHECK_THAT(built.info.gap_self_weight[i], trackdyn::test::WithinRel(kGap, 1e-12));
  CHECK_THAT(model_sag, trackdyn::test::WithinRel(sag, kSagRel));
  for (int k = 0; k < kSleepers; ++k)
    if (k != i) CHECK(built.info.gap_weightless[k] == 0.0);
}

TEST_CASE("hanging sleeper: ballast force exactly zero while the gap is open", "[verification]") {
  // The wheelset starts 3.9 m before the hanging sleeper (x = 5.7 m) and rolls over it.
  const auto built = trackdyn::test::build(hanging_case("1.8 m"));
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  const int i = kHanging - 1;
  const trackdyn::core::SleeperSite& site = m.sleepers[i];
  const trackdyn::core::SleeperType& type = m.sleeper_types[site.type];
  trackdyn::core::Workspace ws(m);
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
  trackdyn::core::State d(x.size());
  trackdyn::core::Rhs(m, scenario, ws)(x, d, 0.0);
  // Statics: the wheel is far away, so the sleeper hangs 1 mm above the ballast: exactly no force.
  const auto q0 = x.segment(m.layout.sleeper_q() + site.q_offset, type.size());
  for (Eigen::Index b = 0; b < type.bed.rows(); ++b)
    CHECK(trackdyn::test::close(site.bed[static_cast<std::size_t>(b)].gap - type.bed.row(b).dot(q0), kGap,
                                kOpenGapRel));
  CHECK(ws.ballast_force[i] == 0.0);
  long open = 0, closed = 0, violations = 0;
  const double h = 10e-6;
  const long n = std::lround((9.0 - 1.8) / (100 / 3.6) / h);
  trackdyn::test::integrate_rk4(m, scenario, ws, x, 0.0, h, n, [&](const trackdyn::core::State& s, double) {
    const auto q = s.segment(m.layout.sleeper_q() + site.q_offset, type.size());
    bool all_open = true;
    for (Eigen::Index b = 0; b < type.bed.rows(); ++b)
      all_open = all_open && type.bed.row(b).dot(q) <= site.bed[static_cast<std::size_t>(b)].gap;
    if (all_open) {
      ++open;
      if (ws.ballast_force[i] != 0.0) ++violations;
    } else {
      ++closed;
    }
  });
  INFO("steps open " << open << ", closed " << closed);
  CHECK(open > 0);
  CHECK(violations == 0);
}

TEST_CASE("hanging sleeper: a void given weightless, its self-weight clearance against the hand calculation",
          "[verification]") {
  // `check` printed the weightless gap as the self-weight clearance (issue 9, finding 7). Hanging free, the
  // clearance is the gap less the sag; the sag is the hand (FE rail) number of the test above.
  const double sag = hand_sag();
  const int i = kHanging - 1;
  {
    const double gap = kGap + sag;  // [m]
    std::ostringstream g;
    g.precision(17);
    g << gap * 1e3 << " mm";
    const auto built = trackdyn::test::build(hanging_case("1.5 m", g.str(), "weightless"));
    INFO("weightless gap " << gap << " m, self-weight clearance " << built.info.gap_self_weight[i] << " m");
    CHECK_THAT(built.info.gap_weightless[i], trackdyn::test::WithinRel(gap, 1e-14));  // mm text to m: rounding
    CHECK_THAT(built.info.gap_self_weight[i], trackdyn::test::WithinAbs(kGap, kSagRel * sag));
  }
  {
    // A gap smaller than the sag closes under the track's weight: no clearance left.
    std::ostringstream g;
    g.precision(17);
    g << 0.5 * sag * 1e3 << " mm";
    const auto built = trackdyn::test::build(hanging_case("1.5 m", g.str(), "weightless"));
    CHECK(built.info.gap_self_weight[i] == 0.0);
  }
}
