#include <cmath>
#include <functional>

#include "approx.hpp"
#include "trackdyn/contact/support.hpp"

using namespace trackdyn::contact;
using trackdyn::test::WithinAbs;
using trackdyn::test::WithinRel;

namespace {

// Per-sleeper values of a bridge section with USP (ballast 900 kN/mm, USP 100 kN/mm).
SupportPoint usp_point() {
  SupportPoint p;
  p.has_usp = true;
  p.k_usp = 100e6;
  p.c_usp = 10e3;
  p.k_ballast = 900e6;
  p.c_ballast = 60e3;
  return p;
}

SupportPoint ballast_point() {
  SupportPoint p;
  p.k_ballast = 180e6;
  p.c_ballast = 60e3;
  return p;
}

// Classical RK4 for the scalar node equation ż_n = f(z_n) with the sleeper held fixed.
double integrate_node(const std::function<double(double)>& rate, double z0, double t_end, int n) {
  const double h = t_end / n;
  double z = z0;
  for (int i = 0; i < n; ++i) {
    const double k1 = rate(z);
    const double k2 = rate(z + 0.5 * h * k1);
    const double k3 = rate(z + 0.5 * h * k2);
    const double k4 = rate(z + h * k3);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return z;
}

}  // namespace

TEST_CASE("Support without USP: Kelvin-Voigt ballast, tensionless, voids", "[unit]") {
  SupportPoint p = ballast_point();
  // F = k_b z_s + c_b ż_s by hand: 180e6 × 1e-3 + 60e3 × 0.01 = 180000 + 600.
  auto r = evaluate(p, 1e-3, 0.01, 0.0);
  CHECK_THAT(r.force, WithinRel(180600.0, 1e-15));
  CHECK(r.in_contact);
  // Tensionless: lifted sleeper, or one pulling away fast, gets no force.
  CHECK(evaluate(p, -1e-3, 0.0, 0.0).force == 0.0);
  CHECK(evaluate(p, 1e-5, -0.1, 0.0).force == 0.0);  // k z + c ż = 1800 − 6000 < 0
  CHECK_FALSE(evaluate(p, 1e-5, -0.1, 0.0).in_contact);
  // Bilateral (tensionless = false, g = 0) pulls.
  p.tensionless = false;
  CHECK_THAT(evaluate(p, -1e-3, 0.0, 0.0).force, WithinRel(-180000.0, 1e-15));
  // Under a void the ballast never pulls, whatever the flag: zero while open.
  p.gap = 1e-3;
  CHECK(evaluate(p, 0.5e-3, 0.0, 0.0).force == 0.0);
  CHECK_FALSE(evaluate(p, 0.5e-3, 0.0, 0.0).in_contact);
  CHECK(evaluate(p, 0.5e-3, 1.0, 0.0).force == 0.0);  // approaching but not yet touching
  CHECK_THAT(evaluate(p, 1.5e-3, 0.0, 0.0).force, WithinRel(90000.0, 1e-14));
  CHECK(evaluate(p, 1.001e-3, -1.0, 0.0).force == 0.0);  // closed gap, pulling away: no tension
}

TEST_CASE("Support force is continuous at the gap", "[unit]") {
  // At rest the force rises from 0 at z_s = g with slope k_eq: F(g ± ε) → 0 on both sides.
  constexpr double kEps = 1e-12;  // [m]
  for (bool usp : {false, true}) {
    SupportPoint p = usp ? usp_point() : ballast_point();
    p.gap = 2e-3;
    const double below = static_force(p, p.gap - kEps, nullptr);
    const double above = static_force(p, p.gap + kEps, nullptr);
    CHECK(below == 0.0);
    CHECK_THAT(above, WithinAbs(0.0, 1e9 * kEps));  // k_eq × ε
    const double z_n = static_node(p, p.gap + kEps);
    CHECK_THAT(evaluate(p, p.gap + kEps, 0.0, z_n).force, WithinAbs(0.0, 1e9 * kEps));
    CHECK(evaluate(p, p.gap - kEps, 0.0, p.gap - kEps).force == 0.0);
  }
}

TEST_CASE("Static support force equals the series-spring formula", "[unit][verification]") {
  SupportPoint p = usp_point();
  p.gap = 0.5e-3;
  // k_eq = k_u k_b/(k_u + k_b) = 100e6 × 900e6 / 1000e6 = 90e6 N/m.
  const double z_s = 2.5e-3;
  double tangent = 0.0;
  CHECK_THAT(static_force(p, z_s, &tangent), WithinRel(90e6 * 2e-3, 1e-14));
  CHECK_THAT(tangent, WithinRel(90e6, 1e-14));
  CHECK(static_force(p, 0.4e-3, &tangent) == 0.0);
  CHECK(tangent == 0.0);
  // The static node carries equal forces in both springs: k_u (z_s − z_n) = k_b (z_n − g).
  const double z_n = static_node(p, z_s);
  CHECK_THAT(p.k_usp * (z_s - z_n), WithinRel(p.k_ballast * (z_n - p.gap), 1e-12));
  // At the static node and zero velocities the dynamic law gives the static force and rest.
  const auto r = evaluate(p, z_s, 0.0, z_n);
  CHECK_THAT(r.force, WithinRel(90e6 * 2e-3, 1e-12));
  CHECK_THAT(r.node_rate, WithinAbs(0.0, 1e-12));  // [m/s]: rounding of k (z) / c ~ 1e8×1e-19/7e4
  // The tangent is the exact derivative: compare with a difference quotient away from the kink.
  const double h = 1e-9;
  CHECK_THAT((static_force(p, z_s + h, nullptr) - static_force(p, z_s - h, nullptr)) / (2 * h),
             WithinRel(90e6, 1e-6));
  // Without USP: k_b alone.
  const SupportPoint b = ballast_point();
  CHECK_THAT(static_force(b, 1e-3, &tangent), WithinRel(180e3, 1e-15));
  CHECK(tangent == 180e6);
}

TEST_CASE("Interface node relaxes with time constant (c_u + c_b)/(k_u + k_b)", "[verification]") {
  // Sleeper held at z_s, ż_s = 0; closed node: ż_n = [k_u (z_s − z_n) − k_b (z_n − g)]/(c_u + c_b),
  // linear, so z_n(t) = z_eq + (z_n0 − z_eq) exp(−t/τ), τ = (c_u + c_b)/(k_u + k_b) = 70 µs.
  SupportPoint p = usp_point();
  p.gap = 0.2e-3;
  const double z_s = 1.2e-3;
  const double tau = (p.c_usp + p.c_ballast) / (p.k_usp + p.k_ballast);
  const double z_eq = static_node(p, z_s);
  const double z0 = 0.9e-3;  // above the static node, still closed (z_n > g, F_b > 0)
  auto rate = [&](double z_n) { return evaluate(p, z_s, 0.0, z_n).node_rate; };
  for (double t : {0.5 * tau, 1.0 * tau, 3.0 * tau}) {
    // RK4 with h = τ/400: global error ~ (h/τ)^4/120 ~ 3e-13 of the amplitude.
    const double z = integrate_node(rate, z0, t, static_cast<int>(400 * t / tau));
    const double exact = z_eq + (z0 - z_eq) * std::exp(-t / tau);
    CHECK_THAT(z - z_eq, WithinRel(exact - z_eq, 1e-9));
  }
  // Open (sleeper and node inside a void, z_n <= g): ż_n = (k_u/c_u)(z_s − z_n), so the node
  // relaxes to the sleeper with τ_open = c_u/k_u = 100 µs.
  SupportPoint q = usp_point();
  q.gap = 2e-3;
  const double zs_open = 1e-3;
  auto rate_open = [&](double z_n) { return evaluate(q, zs_open, 0.0, z_n).node_rate; };
  const double tau_open = q.c_usp / q.k_usp;
  const double z = integrate_node(rate_open, 1.5e-3, tau_open, 400);
  CHECK_THAT(z - zs_open, WithinRel(0.5e-3 * std::exp(-1.0), 1e-9));
  CHECK(evaluate(q, zs_open, 0.0, 1.5e-3).force == 0.0);
  CHECK_FALSE(evaluate(q, zs_open, 0.0, 1.5e-3).in_contact);
}

TEST_CASE("Open support: zero ballast force, USP force zero", "[unit]") {
  SupportPoint p = usp_point();
  p.gap = 1e-3;
  // Node below the gap (z_n <= g): open whatever the sleeper does.
  const auto r = evaluate(p, 0.8e-3, 0.05, 0.7e-3);
  CHECK(r.force == 0.0);
  CHECK_FALSE(r.in_contact);
  // The open node equation makes F_u vanish identically: k_u (z_s − z_n) + c_u (ż_s − ż_n) = 0.
  CHECK_THAT(p.k_usp * (0.8e-3 - 0.7e-3) + p.c_usp * (0.05 - r.node_rate), WithinAbs(0.0, 1e-9));
  // Node past the gap but the closed-branch ballast force negative (sleeper pulled up fast).
  const auto s = evaluate(p, 1.1e-3, -5.0, 1.01e-3);
  CHECK(s.force == 0.0);
  CHECK_FALSE(s.in_contact);
}

TEST_CASE("USP limits: a stiff or heavily damped USP vanishes from the stack", "[verification]") {
  const SupportPoint b = ballast_point();
  // Stiff USP: series stiffness → k_b with relative error k_b/k_u.
  SupportPoint stiff = usp_point();
  stiff.k_ballast = b.k_ballast;
  stiff.k_usp = 1e6 * b.k_ballast;
  CHECK_THAT(static_force(stiff, 1e-3, nullptr), WithinRel(static_force(b, 1e-3, nullptr), 2e-6));
  // Heavily damped USP (c_u → ∞) with the node on the sleeper: ż_n → ż_s and F → k_b z + c_b ż,
  // the ballast-only law, with relative error O(c_b/c_u) = 6e-8.
  SupportPoint damped = usp_point();
  damped.k_ballast = b.k_ballast;
  damped.c_ballast = b.c_ballast;
  damped.c_usp = 1e12;
  for (double zdot : {0.0, 0.02, -0.002}) {
    const auto r = evaluate(damped, 1e-3, zdot, 1e-3);
    CHECK_THAT(r.force, WithinRel(evaluate(b, 1e-3, zdot, 0.0).force, 1e-7));
    // ż_n − ż_s = −[k_b z_n + c_b ż_s]/(c_u + c_b) ≈ −1.8e5/1e12 m/s.
    CHECK_THAT(r.node_rate, WithinAbs(zdot, 2e-7));
  }
}

TEST_CASE("Undamped USP: algebraic node, series springs", "[unit]") {
  SupportPoint p = usp_point();
  p.c_usp = 0.0;
  p.c_ballast = 0.0;
  p.gap = 0.5e-3;
  CHECK_FALSE(p.node_is_state());
  CHECK(p.validate().empty());
  const auto r = evaluate(p, 1.5e-3, 0.3, 0.0);
  CHECK_THAT(r.force, WithinRel(90e6 * 1e-3, 1e-14));
  CHECK(evaluate(p, 0.4e-3, 0.3, 0.0).force == 0.0);
}

TEST_CASE("SupportPoint::validate", "[unit][input]") {
  CHECK(usp_point().validate().empty());
  CHECK(usp_point().node_is_state());
  CHECK_FALSE(ballast_point().node_is_state());
  SupportPoint p = usp_point();
  p.c_usp = 0.0;  // ballast damping without USP damping: singular node equation
  const auto problems = p.validate();
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0], Catch::Contains("usp damping: expected > 0"));
  SupportPoint q;
  q.k_ballast = -1.0;
  q.gap = -1e-3;
  q.has_usp = true;
  CHECK(q.validate().size() == 3);  // ballast stiffness, gap, usp stiffness
}
