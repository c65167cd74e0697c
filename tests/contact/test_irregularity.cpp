#include <cmath>
#include <functional>

#include "approx.hpp"
#include "temp_file.hpp"
#include "trackdyn/contact/irregularity.hpp"

using namespace trackdyn::contact;
using trackdyn::test::TempFile;
using trackdyn::test::WithinAbs;
using trackdyn::test::WithinRel;

namespace {
constexpr double kPi = 3.14159265358979323846;
// Central differences with h = 1e-6 m on shapes varying over >= 0.1 m: truncation ~ (h/L)² ~ 1e-10,
// rounding eps η/h ~ 1e-13 m: 1e-7 relative leaves a wide margin.
constexpr double kFdTol = 1e-7;
double central(const std::function<double(double)>& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2 * h);
}
}  // namespace

TEST_CASE("Cosine dip: peak depth, zero outside, slope", "[unit]") {
  const CosineDip dip{20.0, 0.3, 1e-3};  // typical values: x = 20 m, length 0.3 m, depth 1 mm
  CHECK_THAT(dip.value(20.15), WithinRel(1e-3, 1e-15));                  // middle: full depth
  // Quarter point: half depth. x = 20.075 carries ~4e-15 m of rounding, times the slope d π/L,
  // ~1e-14 of the depth: 1e-12.
  CHECK_THAT(dip.value(20.075), WithinRel(0.5e-3, 1e-12));
  CHECK(dip.value(19.99) == 0.0);
  CHECK(dip.value(20.31) == 0.0);
  CHECK_THAT(dip.value(20.0), WithinAbs(0.0, 1e-20));
  CHECK_THAT(dip.value(20.3), WithinAbs(0.0, 1e-18));                    // smooth at both ends
  // Largest slope at the quarter point: d π/L.
  CHECK_THAT(dip.slope(20.075), WithinRel(1e-3 * kPi / 0.3, 1e-12));
  for (double x : {20.01, 20.1, 20.2, 20.29}) {
    CHECK_THAT(dip.slope(x),
               WithinRel(central([&](double s) { return dip.value(s); }, x, 1e-6), kFdTol));
  }
  CHECK(dip.validate().empty());
  CHECK(CosineDip{0.0, 0.0, 1e-3}.validate().size() == 1);
}

TEST_CASE("Measured profile: interpolation, zero outside, scale", "[unit]") {
  const TempFile f("rail.csv", "x,z\n1.0,0\n1.1,2e-4\n1.3,-2e-4\n1.4,0\n");
  const MeasuredProfile p = load_measured_profile_csv(f.path(), -1.0);  // height data: dips are −z
  CHECK_THAT(p.value(1.05), WithinRel(-1e-4, 1e-12));
  CHECK_THAT(p.value(1.2), WithinAbs(0.0, 1e-18));
  CHECK_THAT(p.value(1.35), WithinRel(1e-4, 1e-12));
  CHECK(p.value(0.99) == 0.0);
  CHECK(p.value(1.41) == 0.0);
  CHECK_THAT(p.slope(1.2), WithinRel(2e-3, 1e-12));  // (2e-4 − (−2e-4))/0.2 after the scale
  CHECK(p.slope(5.0) == 0.0);

  const TempFile bad("rail_bad.csv", "0,0\n0.1,1e-4\n0.1,0\n");
  CHECK_THROWS_WITH(load_measured_profile_csv(bad.path()),
                    Catch::Contains(bad.path() + ":3:1: profile: expected x strictly increasing"));
  const TempFile one("rail_one.csv", "0,0\n");
  CHECK_THROWS_WITH(load_measured_profile_csv(one.path()), Catch::Contains("at least 2 points"));
}

TEST_CASE("RailIrregularity sums its parts", "[unit]") {
  RailIrregularity r;
  CHECK(r.empty());
  CHECK(r.value(3.0) == 0.0);
  const CosineDip a{1.0, 0.5, 1e-3};
  const CosineDip b{1.2, 0.2, -0.5e-3};
  const MeasuredProfile m({1.0, 2.0}, {0.0, 1e-3});
  r.add(a);
  r.add(b);
  r.add(m);
  for (double x : {0.5, 1.1, 1.25, 1.3, 1.45, 1.9, 2.5}) {
    CHECK_THAT(r.value(x), WithinAbs(a.value(x) + b.value(x) + m.value(x), 1e-18));
    CHECK_THAT(r.slope(x), WithinAbs(a.slope(x) + b.slope(x) + m.slope(x), 1e-15));
  }
}
