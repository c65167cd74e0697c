// The coupling laws as the solver calls them: a pad in series with the rail's residual flexibility, the support
// stack's frequency-domain stiffness, energy and dissipation, and the contact in series with a flexibility. Each
// is checked against a second, independent statement of the same physics: the equation it must satisfy, a
// finite difference, the time-domain law at a harmonic state, or a power balance.
#include <cmath>
#include <complex>

#include "approx.hpp"
#include "trackdyn/contact/hertz.hpp"
#include "trackdyn/contact/railpad.hpp"
#include "trackdyn/contact/support.hpp"

using namespace trackdyn::contact;
using trackdyn::test::WithinRel;

namespace {
constexpr double kR0 = 2.0e-10;  // residual flexibility [m/N], the order of 60E1 at 2 kHz

SupportPoint usp_on_ballast() {  // a damped USP on damped ballast: the node is a state
  SupportPoint p;
  p.has_usp = true;
  p.k_usp = 60e6;
  p.c_usp = 20e3;
  p.k_ballast = 90e6;
  p.c_ballast = 60e3;
  return p;
}
}

TEST_CASE("Pad in series with r0: the spring part solves S = F(chi - r0 S)", "[unit][verification]") {
  const Railpad linear{120e6, 15e3};
  const double chi = 0.8e-3;
  const double s = linear.series_spring(chi, kR0);
  // two springs in series carry one force: S = k e and chi = e + r0 S
  CHECK_THAT(s, WithinRel(linear.stiffness * (chi - kR0 * s), 1e-14));
  // their strain energies S^2/(2k) + r0 S^2/2 are the Clapeyron share S chi / 2
  CHECK_THAT(Railpad::stored_energy(s, chi),
             WithinRel(s * s / (2 * linear.stiffness) + 0.5 * kR0 * s * s, 1e-14));

  const ForceCurve curve({-1e-3, 0.0, 1e-3, 2e-3}, {-2e4, 0.0, 5e4, 2e5});
  Railpad pad;
  pad.curve = &curve;
  pad.damping = 1e4;
  for (double c : {-0.5e-3, 0.4e-3, 1.8e-3, 3e-3}) {  // e away from the break points
    const double sc = pad.series_spring(c, 1e-8);  // a soft series spring: the curve's compression moves
    const double e = c - 1e-8 * sc;
    CHECK_THAT(sc, WithinRel(curve.value(e), 1e-12));
    // dS/dchi by a central difference inside one segment of the curve
    const double h = 1e-9;
    const double fd = (pad.series_spring(c + h, 1e-8) - pad.series_spring(c - h, 1e-8)) / (2 * h);
    CHECK_THAT(pad.series_tangent(e, 1e-8), WithinRel(fd, 1e-6));
  }
  CHECK(pad.steepest_stiffness() == 1.5e8);
  // the linearisation's complex stiffness and dissipation: k_s + iω c_s and c_s χ̇², c_s = c/(1 + k_t r0)²
  const SeriesPad lin = series_pad(pad, 0.4e-3, 1e-8);
  const double kt = curve.slope(0.4e-3 - 1e-8 * lin.spring);
  CHECK(lin.complex_stiffness(100.0) == std::complex<double>(lin.stiffness, 100.0 * lin.damping));
  CHECK_THAT(lin.damping, WithinRel(1e4 / ((1.0 + kt * 1e-8) * (1.0 + kt * 1e-8)), 1e-15));
  CHECK(lin.dissipated_power(0.01) == lin.damping * 0.01 * 0.01);
}

TEST_CASE("Support stack: complex stiffness agrees with the time-domain law at a harmonic state",
          "[unit][verification]") {
  SupportPoint p = usp_on_ballast();
  p.tensionless = false;  // bilateral: the linear stack
  const double omega = 2 * M_PI * 40.0;
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> zs = 1e-4;  // sleeper amplitude [m]
  const std::complex<double> ku(p.k_usp, omega * p.c_usp), kb(p.k_ballast, omega * p.c_ballast);
  const std::complex<double> zn = ku * zs / (ku + kb);  // node amplitude: USP force = ballast force
  for (double phase : {0.0, 0.7, 2.1}) {
    const std::complex<double> rot = std::exp(i * phase);
    const SupportResponse r =
        evaluate(p, (zs * rot).real(), (i * omega * zs * rot).real(), (zn * rot).real());
    CHECK_THAT(r.force, WithinRel((complex_stiffness(p, omega) * zs * rot).real(), 1e-12));
    CHECK_THAT(r.node_rate, WithinRel((i * omega * zn * rot).real(), 1e-12));
  }
  // low frequency: the series springs
  CHECK_THAT(complex_stiffness(p, 1e-9).real(), WithinRel(36e6, 1e-12));
  CHECK_THAT(node_rate_constant(p), WithinRel(150e6 / 80e3, 1e-15));
}

TEST_CASE("Support stack: power in = rate of strain energy + dissipation", "[unit][verification]") {
  SupportPoint p = usp_on_ballast();
  p.gap = 0.1e-3;
  const double zs = 0.6e-3, zds = 0.02, zn = 0.35e-3;  // closed: z_n > g
  const SupportResponse r = evaluate(p, zs, zds, zn);
  REQUIRE(r.in_contact);
  // dE/dt with E(z_s, z_n) = k_u (z_s - z_n)^2 / 2 + k_b (z_n - g)^2 / 2, by a difference along the motion
  const double dt = 1e-9;
  const double de = (stored_energy(p, zs + zds * dt, zn + r.node_rate * dt) -
                     stored_energy(p, zs - zds * dt, zn - r.node_rate * dt)) / (2 * dt);
  CHECK_THAT(r.force * zds, WithinRel(de + dissipated_power(p, zs, zds, zn), 1e-7));

  SupportPoint b;  // ballast alone: dE/dz_s is the spring force
  b.k_ballast = 90e6;
  b.c_ballast = 60e3;
  const double h = 1e-9;
  const double fd = (stored_energy(b, zs + h, 0.0) - stored_energy(b, zs - h, 0.0)) / (2 * h);
  CHECK_THAT(fd, WithinRel(b.k_ballast * zs, 1e-7));
  CHECK_THAT(dissipated_power(b, zs, zds, 0.0), WithinRel(b.c_ballast * zds * zds, 1e-15));
  CHECK(usp_damping_missing(0.0, 1.0));
  CHECK_FALSE(usp_damping_missing(1.0, 1.0));
  CHECK_FALSE(usp_damping_missing(0.0, 0.0));
}

TEST_CASE("Contact in series with a flexibility", "[unit][verification]") {
  WheelRailContact hz;
  hz.hertz.constant = 9.4e10;  // N/m^1.5, a 0.46 m wheel on 60E1
  const double r = 3e-10;
  for (double dc : {1e-6, 50e-6, 200e-6}) {
    const SeriesContact s = hz.series(dc, r);
    CHECK_THAT(s.delta + r * s.force, WithinRel(dc, 1e-13));  // δ + r F(δ) = δ_c
    CHECK_THAT(s.force, WithinRel(hz.hertz.force(s.delta), 1e-15));
  }
  CHECK(hz.series(-1e-5, r).force == 0.0);
  // tangent at a load against a difference of the law
  const double load = 90e3, d = hz.hertz.compression(load), h = 1e-10;
  CHECK_THAT(hz.stiffness_at_load(load),
             WithinRel((hz.hertz.force(d + h) - hz.hertz.force(d - h)) / (2 * h), 1e-6));
  // the secant law gives the same force at the same compression
  const WheelRailContact sec = hz.secant_at_load(load);
  REQUIRE(sec.model == ContactModel::kLinear);
  CHECK_THAT(sec.force(d), WithinRel(load, 1e-12));
  // strain energy = ∫ F dδ (Simpson, 2000 panels)
  const int n = 2000;
  double sum = hz.hertz.force(0.0) + hz.hertz.force(d);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * hz.hertz.force(d * k / n);
  CHECK_THAT(hz.stored_energy(load, d), WithinRel(sum * d / n / 3.0, 1e-6));

  WheelRailContact lin;
  lin.model = ContactModel::kLinear;
  lin.linear.stiffness = 1e9;
  const SeriesContact sl = lin.series(1e-4, r);
  CHECK_THAT(sl.delta + r * sl.force, WithinRel(1e-4, 1e-14));
  CHECK_THAT(lin.stored_energy(sl.force, sl.delta), WithinRel(0.5 * lin.linear.stiffness * sl.delta * sl.delta, 1e-14));
}
