#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "approx.hpp"
#include "trackdyn/contact/railpad.hpp"

using namespace trackdyn::contact;
using trackdyn::test::WithinRel;

TEST_CASE("Railpad: linear Kelvin-Voigt law, bilateral", "[unit]") {
  const Railpad pad{120e6, 15e3};  // 120 kN/mm, 15 kNs/m (typical values)
  // F = k χ + c χ̇ by hand: 120e6 × 1e-4 + 15e3 × 0.02 = 12000 + 300.
  CHECK_THAT(pad.force(1e-4, 0.02), WithinRel(12300.0, 1e-15));
  CHECK_THAT(pad.force(-1e-4, 0.0), WithinRel(-12000.0, 1e-15));  // the clips hold the rail
  CHECK(pad.tangent_stiffness(5.0) == 120e6);
  CHECK(pad.validate().empty());
  CHECK(Railpad{0.0, -1.0}.validate().size() == 2);
}

TEST_CASE("Railpad with a force curve", "[unit]") {
  const ForceCurve curve({-1e-3, 0.0, 1e-3, 2e-3}, {-2e4, 0.0, 5e4, 2e5});
  Railpad pad;
  pad.damping = 15e3;
  pad.curve = &curve;
  CHECK_THAT(pad.force(1.5e-3, 0.01), WithinRel(1.25e5 + 150.0, 1e-14));
  CHECK_THAT(pad.force(-0.5e-3, 0.0), WithinRel(-1e4, 1e-14));
  CHECK_THAT(pad.tangent_stiffness(1.5e-3), WithinRel(1.5e8, 1e-14));
  CHECK(pad.validate().empty());
  pad.stiffness = 1e8;  // stiffness must be absent with a curve
  CHECK(pad.validate().size() == 1);
}

namespace {
constexpr double kR0 = 1.3161e-10;  // 60E1 (Timoshenko) with modes to 3 kHz [m/N] (`trackdyn check`)
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

TEST_CASE("Railpad in series with r0: the equivalent is the low-frequency limit of the exact series",
          "[unit]") {
  const double k = 120e6, c = 15e3;
  const double a = 1.0 + k * kR0;
  CHECK_THAT(series_stiffness(k, kR0), WithinRel(k / a, 1e-15));
  CHECK_THAT(series_damping(k, c, kR0), WithinRel(c / (a * a), 1e-15));
  // K(ω) = k_s + iω c_s + O(ω²): at ωτ = 1e-5 the next term is 1e-10 / (k r0) ~ 1e-8 of k_s.
  const double tau = c * kR0 / a;
  const double w = 1e-5 / tau;
  const std::complex<double> kw = series_complex_stiffness(k, c, kR0, w);
  CHECK_THAT(kw.real(), WithinRel(series_stiffness(k, kR0), 1e-7));
  CHECK_THAT(kw.imag() / w, WithinRel(series_damping(k, c, kR0), 1e-9));
  // The closed form of the header: Im K = ω c_s / (1 + ω²τ²), Re K = k_s + (ω²τ²/(1 + ω²τ²)) / (r0 (1 + k r0)).
  for (const double f : {100.0, 1000.0, 1e4, 1e6}) {
    const double om = kTwoPi * f, x = om * om * tau * tau;
    const std::complex<double> z = series_complex_stiffness(k, c, kR0, om);
    CHECK_THAT(z.imag(), WithinRel(om * series_damping(k, c, kR0) / (1.0 + x), 1e-12));
    CHECK_THAT(z.real(), WithinRel(series_stiffness(k, kR0) + x / (1.0 + x) / (kR0 * a), 1e-12));
  }
  // Without r0 or without a damper the equivalent is exact.
  CHECK(equivalent_departure(k, 0.0, kR0, 0.01) == std::numeric_limits<double>::infinity());
  CHECK(equivalent_departure(k, c, 0.0, 0.01) == std::numeric_limits<double>::infinity());
}

TEST_CASE("Railpad in series with r0: where the equivalent departs by 1 %", "[unit]") {
  const double k = 120e6, c = 15e3;
  const double ks = series_stiffness(k, kR0), cs = series_damping(k, c, kR0);
  const double tau = c * kR0 / (1.0 + k * kR0);
  const double w1 = equivalent_departure(k, c, kR0, 0.01);
  CHECK_THAT(equivalent_error(k, c, kR0, w1), WithinRel(0.01, 1e-9));
  // Small-ωτ form of the header, |K − K_eq| / |K| ≈ ω²τ²/(k r0) · k_s/|k_s + iω c_s| = ε, solved for ω²:
  // x² τ⁴ k_s² / (k r0)² = ε² (k_s² + x c_s²). It neglects O(ω²τ²) and the ω² part of |K|: a few tenths of a %.
  const double eps = 0.01, p = tau * tau * tau * tau * ks * ks / (k * kR0 * k * kR0);
  const double x = (eps * eps * cs * cs + std::sqrt(std::pow(eps * eps * cs * cs, 2) + 4 * p * eps * eps * ks * ks)) /
                   (2 * p);
  CHECK_THAT(w1, WithinRel(std::sqrt(x), 0.01));
  // 1.21 kHz for this pad, against 0.42 kHz for the old law (k_s in parallel with the undiminished c).
  CHECK(w1 / kTwoPi > 1200.0);
  CHECK(w1 / kTwoPi < 1220.0);
  double lo = 0.0, hi = w1;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    const std::complex<double> exact = series_complex_stiffness(k, c, kR0, mid);
    (std::abs(exact - std::complex<double>(ks, mid * c)) / std::abs(exact) < eps ? lo : hi) = mid;
  }
  CHECK(hi / kTwoPi > 415.0);
  CHECK(hi / kTwoPi < 430.0);
}

TEST_CASE("Railpad in series with r0: the equivalent against the integrated internal state", "[unit]") {
  // The exact series in the time domain: c ė = χ/r0 − (k + 1/r0) e, F = (χ − e)/r0, driven by χ = A sin ωt at
  // 100 Hz from rest (rk4, h = τ/20: its error ~ (h/τ)^4/120 per step, far below the 1e-4 measured here).
  const double k = 120e6, c = 15e3, amp = 1e-4, om = kTwoPi * 100.0;
  const double tau = c * kR0 / (1.0 + k * kR0), h = tau / 20.0;
  const SeriesPad eq = series_pad(Railpad{k, c}, 1.0, kR0);
  auto chi = [&](double t) { return amp * std::sin(om * t); };
  auto rate = [&](double t, double e) { return (chi(t) / kR0 - (k + 1.0 / kR0) * e) / c; };
  const long n = std::lround(5.0 / 100.0 / h);  // five periods; the start transient decays in ~ tau
  double e = 0.0, worst = 0.0, peak = 0.0;
  for (long i = 0; i < n; ++i) {
    const double t = i * h;
    const double k1 = rate(t, e), k2 = rate(t + h / 2, e + h / 2 * k1), k3 = rate(t + h / 2, e + h / 2 * k2),
                 k4 = rate(t + h, e + h * k3);
    e += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double t1 = (i + 1) * h;
    if (t1 < 4.0 / 100.0) continue;
    const double exact = (chi(t1) - e) / kR0;
    const double equivalent = eq.stiffness * chi(t1) + eq.damping * amp * om * std::cos(om * t1);
    worst = std::max(worst, std::abs(exact - equivalent));
    peak = std::max(peak, std::abs(exact));
  }
  // The largest difference over a period is the error of the complex amplitudes, |K − K_eq| A.
  const double predicted = equivalent_error(k, c, kR0, om);
  CHECK_THAT(worst / peak, WithinRel(predicted, 0.01));
  CHECK(predicted < 1e-4);
}

TEST_CASE("Railpad in series with r0: the spring force and its slope, linear and with a curve", "[unit]") {
  const Railpad linear{120e6, 15e3};
  const SeriesPad s = series_pad(linear, 2e-4, kR0);
  CHECK_THAT(s.spring, WithinRel(series_stiffness(120e6, kR0) * 2e-4, 1e-15));
  CHECK(s.stiffness == series_stiffness(120e6, kR0));
  CHECK(s.damping == series_damping(120e6, 15e3, kR0));
  const SeriesPad bare = series_pad(linear, 2e-4, 0.0);  // no static correction: the pad's own law
  CHECK(bare.spring == linear.force(2e-4, 0.0));
  CHECK(bare.damping == 15e3);

  const ForceCurve curve({-1e-3, 0.0, 1e-3, 2e-3}, {-2e4, 0.0, 5e4, 2e5});
  Railpad pad;
  pad.damping = 15e3;
  pad.curve = &curve;
  for (const double chi : {-0.5e-3, 0.4e-3, 1.5e-3, 2.5e-3}) {
    const SeriesPad p = series_pad(pad, chi, kR0);
    const double e = chi - kR0 * p.spring;  // the pad's own compression
    CHECK_THAT(p.spring, WithinRel(curve.value(e), 1e-13));
    const double kt = curve.slope(e);
    CHECK_THAT(p.stiffness, WithinRel(kt / (1.0 + kt * kR0), 1e-15));
    CHECK_THAT(p.damping, WithinRel(15e3 / ((1.0 + kt * kR0) * (1.0 + kt * kR0)), 1e-15));
  }
}
