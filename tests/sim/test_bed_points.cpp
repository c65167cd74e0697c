// The bed points of a sleeper (model_builder.hpp, bed_layout): a rigid sleeper on a uniform linear bed is carried
// by two points at +-L/(2 sqrt 3), half of k and c each, which integrate the bed exactly: bounce stiffness
// k = int (k/L) dy and roll stiffness int (k/L) y^2 dy = k L^2/12 over [-L/2, L/2], with no bounce-roll coupling
// (int y dy = 0). Equal strips (the rule for beam sleepers, voids and a given bed_points) have the midpoint
// rule's roll stiffness k L^2/12 (1 - 1/n^2).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "sim_support.hpp"

namespace {

using trackdyn::core::BedLayout;
using trackdyn::core::bed_layout;
using trackdyn::core::SleeperModel;
using trackdyn::core::SleeperSettings;
using trackdyn::core::SupportKind;

constexpr double kLength = 2.6;  // [m]

SleeperSettings rigid() {
  SleeperSettings s;
  s.model = SleeperModel::rigid;
  s.length = kLength;
  return s;
}

/// sum of share * y^p: the bed's p-th moment per unit of its total stiffness.
double moment(const BedLayout& b, int p) {
  double m = 0;
  for (std::size_t i = 0; i < b.y.size(); ++i) m += b.share[i] * std::pow(b.y[i], p);
  return m;
}

/// Rigid sleepers, uniform bed, a void under sleepers 4..5 (`gap`: its gap keys), unless `sleeper` says otherwise.
std::string bed_case(const std::string& sleeper, const std::string& gap = "gap = \"1 mm\"") {
  return std::string(R"(title = "bed points"
[simulation]
speed = "100 km/h"
start = "4 m"
end = "5 m"
)") + trackdyn::test::kRailTable +
         R"(max_frequency = "1 kHz"
damping_ratio = 0.01
[sleeper]
)" + sleeper + R"(
[track]
end_clearance = "1 m"
[[section]]
name = "track"
sleepers = 12
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "200 kN/mm", damping = "60 kNs/m", tensionless = false }
[[void]]
sleepers = "4..5"
)" + gap + R"(
[vehicle]
type = "wheelset"
wheelset = { mass = "1.8 t", radius = "0.46 m" }
)";
}

}  // namespace

TEST_CASE("bed points: two Gauss points give a rigid sleeper the bed's exact bounce and roll stiffness", "[unit]") {
  const BedLayout two = bed_layout(rigid(), 1.5, false);
  REQUIRE(two.y.size() == 2);
  CHECK(two.y[0] == -0.5 * kLength / std::sqrt(3.0));
  CHECK(two.y[1] == 0.5 * kLength / std::sqrt(3.0));
  CHECK(two.share[0] == 0.5);
  CHECK(two.share[1] == 0.5);
  // continuous bed: int_{-L/2}^{L/2} y^p dy / L = 1, 0, L^2/12, 0 for p = 0..3
  const double roll = kLength * kLength / 12.0;
  CHECK(moment(two, 0) == Approx(1.0).epsilon(1e-15));
  CHECK(std::abs(moment(two, 1)) <= 1e-16);
  CHECK(moment(two, 2) == Approx(roll).epsilon(1e-15));
  CHECK(std::abs(moment(two, 3)) <= 1e-16);

  // 20 equal strips (what a rigid sleeper had before): the midpoint rule, 0.25 % short in roll
  SleeperSettings twenty = rigid();
  twenty.bed_points = 20;
  const BedLayout strips = bed_layout(twenty, 1.5, false);
  REQUIRE(strips.y.size() == 20);
  CHECK(moment(strips, 0) == Approx(1.0).epsilon(1e-14));
  CHECK(moment(strips, 2) == Approx(roll * (1.0 - 1.0 / 400.0)).epsilon(1e-13));

  // a void needs the strips (the gap closes along the sleeper); beam sleepers keep theirs; rail seats are seats
  CHECK(bed_layout(rigid(), 1.5, true).y.size() == 20);
  SleeperSettings beam;
  CHECK(bed_layout(beam, 1.5, false).y.size() == 20);
  SleeperSettings seats = rigid();
  seats.support = SupportKind::rail_seats;
  const BedLayout at_seats = bed_layout(seats, 1.5, false);
  REQUIRE(at_seats.y.size() == 2);
  CHECK(at_seats.y[0] == -0.75);
  CHECK(at_seats.y[1] == 0.75);
}

TEST_CASE("bed points: the built model's rigid sleepers, their bed stiffness in modal coordinates", "[unit]") {
  const double mass = 280.0, k = 200e6, c = 60e3;
  const trackdyn::core::BuiltModel built =
      trackdyn::test::build(bed_case("model = \"rigid\"\nmass = \"280 kg\"\nlength = \"2.6 m\""));
  const trackdyn::core::Model& m = built.model;
  REQUIRE(m.num_sleepers() == 12);
  for (int i = 0; i < m.num_sleepers(); ++i) {
    INFO("sleeper " << i + 1);
    CHECK(m.sleepers[i].bed.size() == (i == 3 || i == 4 ? 20u : 2u));  // sleepers 4..5 hang over a void
  }
  CHECK(m.n_bed_points == 10 * 2 + 2 * 20);
  CHECK(built.info.size.bed_points == m.n_bed_points);
  CHECK(m.sleeper_types.size() == 2);

  // K_bed = sum_b k_b B_b^T B_b in the mass-normalised rigid modes (bounce 1/sqrt(m), roll y/sqrt(J)):
  // diag(k/m, k L^2/(12 J)), and C_bed likewise with c; J = m L^2/12 by default, so both are k/m.
  const trackdyn::core::SleeperSite& site = m.sleepers[0];
  const trackdyn::core::SleeperType& type = m.sleeper_types[site.type];
  Eigen::Matrix2d kb = Eigen::Matrix2d::Zero(), cb = Eigen::Matrix2d::Zero();
  for (std::size_t b = 0; b < site.bed.size(); ++b) {
    const Eigen::RowVector2d row = type.bed.row(static_cast<Eigen::Index>(b));
    kb += site.bed[b].k_ballast * row.transpose() * row;
    cb += site.bed[b].c_ballast * row.transpose() * row;
  }
  const double inertia = mass * kLength * kLength / 12.0;
  CHECK(kb(0, 0) == Approx(k / mass).epsilon(1e-14));
  CHECK(kb(1, 1) == Approx(k * kLength * kLength / 12.0 / inertia).epsilon(1e-14));
  CHECK(std::abs(kb(0, 1)) <= 1e-14 * kb(0, 0));
  CHECK(cb(0, 0) == Approx(c / mass).epsilon(1e-14));
  CHECK(cb(1, 1) == Approx(c * kLength * kLength / 12.0 / inertia).epsilon(1e-14));

  // a ramp is a void too
  const trackdyn::core::Model ramp = trackdyn::test::build(
      bed_case("model = \"rigid\"\nmass = \"280 kg\"", "gap_from = \"0.5 mm\"\ngap_to = \"1 mm\"")).model;
  CHECK(ramp.n_bed_points == 10 * 2 + 2 * 20);

  // bed_points given: that many strips on every sleeper, void or not; a beam sleeper keeps its 20
  const trackdyn::core::Model given =
      trackdyn::test::build(bed_case("model = \"rigid\"\nmass = \"280 kg\"\nbed_points = 20")).model;
  CHECK(given.n_bed_points == 12 * 20);
  CHECK(given.sleeper_types.size() == 1);
  const trackdyn::core::Model beam =
      trackdyn::test::build(bed_case("model = \"beam\"\nmax_frequency = \"1 kHz\"")).model;
  CHECK(beam.n_bed_points == 12 * 20);
}
