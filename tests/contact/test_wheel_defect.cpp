#include <cmath>
#include <functional>

#include "approx.hpp"
#include "temp_file.hpp"
#include "trackdyn/contact/wheel_defect.hpp"

using namespace trackdyn::contact;
using trackdyn::test::TempFile;
using trackdyn::test::WithinAbs;
using trackdyn::test::WithinRel;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 0.46;  // wheel radius [m]
// Central differences in θ with h = 1e-8 rad on shapes spanning ~0.1 rad: truncation (h/Θ)² ~ 1e-14,
// rounding eps η/h ~ 1e-12 of the slope scale: 1e-6 relative is safe.
constexpr double kFdTol = 1e-6;
double central(const std::function<double(double)>& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2 * h);
}
}  // namespace

TEST_CASE("Rounded wheel flat: haversine over the arc length", "[unit]") {
  const WheelFlat flat{0.05, 0.4e-3, true, kR};  // typical values: 50 mm, 0.4 mm
  const double span = 0.05 / kR;  // Θ = l/R [rad]
  CHECK_THAT(flat.value(0.5 * span), WithinRel(0.4e-3, 1e-14));   // peak at s = l/2
  CHECK_THAT(flat.value(0.25 * span), WithinRel(0.2e-3, 1e-12));  // quarter: d/2
  CHECK(flat.value(1.01 * span) == 0.0);
  CHECK(flat.value(-0.01) == 0.0);
  CHECK(flat.value(3.0) == 0.0);
  // Periodic: one and several revolutions later (and earlier).
  for (int n : {-3, 1, 5, 200}) {
    CHECK_THAT(flat.value(0.3 * span + 2 * kPi * n), WithinRel(flat.value(0.3 * span), 1e-9));
  }
  // Largest slope at s = l/4: R d π/l.
  CHECK_THAT(flat.derivative(0.25 * span), WithinRel(kR * 0.4e-3 * kPi / 0.05, 1e-12));
  for (double t : {0.1 * span, 0.4 * span, 0.8 * span}) {
    CHECK_THAT(flat.derivative(t),
               WithinRel(central([&](double q) { return flat.value(q); }, t, 1e-8), kFdTol));
  }
  CHECK(flat.validate().empty());
}

TEST_CASE("Sharp wheel flat: the chord geometry", "[unit][verification]") {
  const double l = 0.05;
  // Chord sagitta by hand: R − sqrt(R² − l²/4), and its small-flat form l²/(8R) (relative
  // difference ≈ l²/(16 R²) = 7.4e-4).
  const double sagitta = kR - std::sqrt(kR * kR - l * l / 4);
  CHECK_THAT(chord_depth(l, kR), WithinRel(sagitta, 1e-10));  // hand formula cancels ~6 digits
  CHECK_THAT(chord_depth(l, kR), WithinRel(l * l / (8 * kR), 1e-3));
  const WheelFlat flat{l, chord_depth(l, kR), false, kR};
  // With d = the sagitta the shape is the chord itself: the radial depth of the chord line below
  // the circle at angle ψ from the chord's middle is R − R cos α / cos ψ, α = asin(l/2R).
  const double alpha = std::asin(l / (2 * kR));
  for (double psi : {-0.9 * alpha, -0.3 * alpha, 0.0, 0.5 * alpha, alpha}) {
    const double hand = kR - kR * std::cos(alpha) / std::cos(psi);
    CHECK_THAT(flat.value(alpha + psi), WithinAbs(hand, 1e-15));  // [m]; hand formula rounding
  }
  CHECK(flat.value(2.0 * alpha * 1.001) == 0.0);
  CHECK(flat.value(2 * kPi - 1e-3) == 0.0);
  // A depth other than the sagitta scales the same shape: the input depth is the peak.
  const WheelFlat deeper{l, 1e-3, false, kR};
  CHECK_THAT(deeper.value(alpha), WithinRel(1e-3, 1e-14));
  CHECK_THAT(deeper.value(alpha + 0.5 * alpha), WithinRel(1e-3 * flat.value(1.5 * alpha) / sagitta, 1e-9));
  for (double t : {0.2 * alpha, 0.7 * alpha, 1.3 * alpha, 1.9 * alpha}) {
    CHECK_THAT(deeper.derivative(t),
               WithinRel(central([&](double q) { return deeper.value(q); }, t, 1e-8), kFdTol));
    CHECK_THAT(deeper.derivative(t + 2 * kPi * 7), WithinRel(deeper.derivative(t), 1e-7));
  }
  CHECK(WheelFlat{1.0, 1e-3, false, kR}.validate().size() == 1);  // chord longer than 2R
  CHECK(WheelFlat{3.0, 1e-3, true, kR}.validate().size() == 1);   // arc longer than the circumference
  CHECK(WheelFlat{2.8, 1e-3, true, kR}.validate().empty());       // an arc may exceed 2R, not 2 pi R
  CHECK(WheelFlat{0.05, kR, true, kR}.validate().size() == 1);    // deeper than the radius
}

TEST_CASE("Wheel profile: periodic interpolation", "[unit]") {
  const TempFile f("wheel.csv",
                   "angle,depth\n0.5,0\n1.5,1e-4\n3.0,-1e-4\n");
  const WheelProfile p = load_wheel_profile_csv(f.path());
  CHECK_THAT(p.value(1.0), WithinRel(0.5e-4, 1e-12));
  CHECK_THAT(p.value(1.5 + 2 * kPi), WithinRel(1e-4, 1e-9));
  // Closing segment from (3.0, −1e-4) to (0.5 + 2π, 0), crossing θ = 2π ≡ 0.
  const double slope_close = 1e-4 / (0.5 + 2 * kPi - 3.0);
  CHECK_THAT(p.value(0.25), WithinRel(-1e-4 + slope_close * (0.25 + 2 * kPi - 3.0), 1e-9));
  CHECK_THAT(p.value(-0.1), WithinRel(-1e-4 + slope_close * (2 * kPi - 0.1 - 3.0), 1e-9));
  CHECK_THAT(p.derivative(5.0), WithinRel(slope_close, 1e-12));
  CHECK_THAT(p.derivative(1.0), WithinRel(1e-4, 1e-12));
  // Continuous across the period seam.
  CHECK_THAT(p.value(0.5 - 1e-12), WithinAbs(p.value(0.5 + 1e-12), 1e-15));

  const TempFile bad("wheel_bad.csv", "0,0\n4,1e-4\n7,0\n");  // spans more than 2π
  CHECK_THROWS_WITH(load_wheel_profile_csv(bad.path()),
                    Catch::Contains(bad.path() + ":3:1: wheel profile: expected angles spanning less"));
}

TEST_CASE("WheelDefects sums flats and profiles; wheel_angle", "[unit]") {
  WheelDefects w;
  CHECK(w.empty());
  const WheelFlat a{0.05, 0.4e-3, true, kR};
  const WheelFlat b{0.03, 0.2e-3, false, kR};
  const WheelProfile p({0.0, 3.0}, {1e-5, -1e-5});
  w.add(a);
  w.add(b);
  w.add(p);
  for (double t : {0.01, 0.05, 0.09, 2.0, 6.2, 7.0}) {
    CHECK_THAT(w.value(t), WithinAbs(a.value(t) + b.value(t) + p.value(t), 1e-18));
    CHECK_THAT(w.derivative(t), WithinAbs(a.derivative(t) + b.derivative(t) + p.derivative(t), 1e-15));
  }
  // θ = (x − x0)/R + θ0: one circumference of travel is one revolution.
  CHECK_THAT(wheel_angle(10.0 + 2 * kPi * kR, 10.0, kR, 0.3), WithinRel(2 * kPi + 0.3, 1e-15));
}
