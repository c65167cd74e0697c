// Orthogonality, boundary conditions, sign convention, truncation and input checks of FreeFreeBeam.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "approx.hpp"
#include "trackdyn/core/error.hpp"
#include "trackdyn/modes/beam.hpp"
#include "trackdyn/modes/rail_profiles.hpp"

using trackdyn::modes::BeamSection;
using trackdyn::modes::BeamTheory;
using trackdyn::modes::FreeFreeBeam;

namespace {
constexpr double kPi = 3.14159265358979323846;
BeamSection uic60() { return trackdyn::modes::rail_section(trackdyn::modes::rail_profile("60E1")); }

/// Gauss-Legendre rule by the Golub-Welsch eigenvalue method (independent of the library's Newton iteration).
void golub_welsch(int n, Eigen::VectorXd& x, Eigen::VectorXd& w) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) j(i, i - 1) = j(i - 1, i) = i / std::sqrt(4.0 * i * i - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(j);
  x = es.eigenvalues();
  w = 2.0 * es.eigenvectors().row(0).transpose().array().square();
}
}  // namespace

TEST_CASE("100 m UIC60 to 5 kHz: mass orthonormality and stiffness orthogonality by quadrature",
          "[verification]") {
  // Quadrature error: 10-point Gauss-Legendre on 0.1 m panels integrates products of modes with wavenumbers up
  // to 2 k_max = 33/m (3.3 rad per panel) to ~1e-15; the tolerance is the bound.
  constexpr double kMassTolerance = 1e-8;
  constexpr double kStiffnessTolerance = 1e-8;  // relative to omega_i omega_j (first elastic one for rigid modes)
  const BeamSection s = uic60();
  const double length = 100.0;
  const auto t0 = std::chrono::steady_clock::now();
  const FreeFreeBeam beam(s, length, BeamTheory::kTimoshenko, 5000.0);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int n = beam.size();
  std::printf("100 m UIC60 Timoshenko: %d modes below 5 kHz (built in %.3f s); cut-off %.1f Hz\n", n, build_s,
              beam.cutoff_omega() / (2 * kPi));
  REQUIRE(n > 500);
  const double ei = s.youngs_modulus * s.second_moment, kga = s.shear_coefficient * s.shear_modulus * s.area;
  const double ra = s.density * s.area, ri = s.density * s.second_moment;
  Eigen::VectorXd gx, gw;
  const int q = 10;
  golub_welsch(q, gx, gw);
  const int panels = 1000;
  const double pl = length / panels;
  const int chunk = 200;  // quadrature points per rank update
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n), stiff = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd aw(n, chunk), ap(n, chunk), ab(n, chunk), as(n, chunk);
  Eigen::VectorXd w(n), dw(n), psi(n), dpsi(n);
  int col = 0;
  for (int p = 0; p < panels; ++p) {
    for (int g = 0; g < q; ++g) {
      const double x = pl * (p + 0.5 * (gx[g] + 1.0)), wq = 0.5 * pl * gw[g];
      beam.evaluate(x, w.data(), dw.data(), psi.data(), dpsi.data());
      aw.col(col) = std::sqrt(wq * ra) * w;
      ap.col(col) = std::sqrt(wq * ri) * psi;
      ab.col(col) = std::sqrt(wq * ei) * dpsi;
      as.col(col) = std::sqrt(wq * kga) * (dw - psi);
      if (++col == chunk) {
        mass.selfadjointView<Eigen::Lower>().rankUpdate(aw);
        mass.selfadjointView<Eigen::Lower>().rankUpdate(ap);
        stiff.selfadjointView<Eigen::Lower>().rankUpdate(ab);
        stiff.selfadjointView<Eigen::Lower>().rankUpdate(as);
        col = 0;
      }
    }
  }
  REQUIRE(col == 0);
  const Eigen::VectorXd& om = beam.omega();
  double worst_m = 0, worst_k = 0;
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      worst_m = std::max(worst_m, std::abs(mass(i, j) - (i == j ? 1.0 : 0.0)));
      const double si = std::max(om[i], om[2]), sj = std::max(om[j], om[2]);
      worst_k = std::max(worst_k, std::abs(stiff(i, j) - (i == j ? om[i] * om[i] : 0.0)) / (si * sj));
    }
  std::printf("  max |M - I| = %.2e, max |K - diag(omega^2)| / (omega_i omega_j) = %.2e\n", worst_m, worst_k);
  CHECK(worst_m < kMassTolerance);
  CHECK(worst_k < kStiffnessTolerance);
}

TEST_CASE("free-end conditions, sign convention and symmetry of every mode", "[verification]") {
  // M = E I psi' = 0 and Q = kGA (w' - psi) = 0 at both ends, relative to the mode's own scale b |w|max.
  constexpr double kEndTolerance = 1e-9;
  const BeamSection s = uic60();
  for (double length : {1.3, 30.0, 150.0}) {
    const FreeFreeBeam beam(s, length, BeamTheory::kTimoshenko, 6000.0);
    const int n = beam.size();
    std::vector<double> w0(n), dw0(n), p0(n), dp0(n), w1(n), dw1(n), p1(n), dp1(n);
    beam.evaluate(0.0, w0.data(), dw0.data(), p0.data(), dp0.data());
    beam.evaluate(length, w1.data(), dw1.data(), p1.data(), dp1.data());
    const double wref = 1.0 / std::sqrt(s.density * s.area * length);
    for (int i = 0; i < n; ++i) {
      const double k = i < 2 ? 1.0 / length : beam.elastic_modes()[i - 2].b;
      CHECK(std::abs(dp0[i]) < kEndTolerance * k * k * wref);
      CHECK(std::abs(dp1[i]) < kEndTolerance * k * k * wref);
      CHECK(std::abs(dw0[i] - p0[i]) < kEndTolerance * k * wref);
      CHECK(std::abs(dw1[i] - p1[i]) < kEndTolerance * k * wref);
      CHECK(w0[i] > 0);
      CHECK(w1[i] * w0[i] * (beam.symmetric(i) ? 1 : -1) > 0);
    }
    // omega ascending, rigid first
    CHECK(beam.omega()[0] == 0.0);
    CHECK(beam.omega()[1] == 0.0);
    for (int i = 2; i < n; ++i) CHECK(beam.omega()[i] > beam.omega()[i - 1]);
  }
}

TEST_CASE("rigid modes and Euler-Bernoulli psi = w'", "[unit]") {
  const BeamSection s = uic60();
  const double length = 12.0;
  const FreeFreeBeam beam(s, length, BeamTheory::kTimoshenko, 500.0);
  const double ra = s.density * s.area, ri = s.density * s.second_moment;
  CHECK_THAT(beam.w(0, 3.0), Catch::Matchers::WithinRel(1.0 / std::sqrt(ra * length), 1e-14));
  const double c = beam.psi(1, 3.0);
  CHECK(c < 0);  // w(0) > 0
  CHECK_THAT(c * c * (ra * length * length * length / 12.0 + ri * length), Catch::Matchers::WithinRel(1.0, 1e-13));
  CHECK_THAT(beam.w(1, 0.0), Catch::Matchers::WithinRel(-0.5 * length * c, 1e-14));
  CHECK_THAT(beam.dw(1, 7.0), Catch::Matchers::WithinRel(c, 1e-14));

  const FreeFreeBeam eb(s, length, BeamTheory::kEulerBernoulli, 2000.0);
  std::vector<double> dw(eb.size()), psi(eb.size());
  for (double x : {0.0, 0.37, 5.0, 11.99, 12.0}) {
    eb.evaluate(x, nullptr, dw.data(), psi.data(), nullptr);
    for (int i = 0; i < eb.size(); ++i) CHECK(trackdyn::test::close(psi[i], dw[i], 1e-12, 1e-12 * std::abs(dw[i]) + 1e-15));
  }
}

TEST_CASE("derivative outputs agree with finite differences of the shapes", "[unit]") {
  // central differences with step d: error ~ d^2 k^2 / 6 relative (3e-9 for d = 1e-5 m, k <= 13/m) plus rounding
  // eps / (k d) ~ 1e-12; the bound is relative to k^j / sqrt(rho A L)
  constexpr double kFdTolerance = 1e-6;
  const BeamSection s = uic60();
  const FreeFreeBeam beam(s, 40.0, BeamTheory::kTimoshenko, 4000.0);
  const int n = beam.size();
  const double wref = 1.0 / std::sqrt(s.density * s.area * 40.0);  // size of a mass-normalised w
  const double d = 1e-5;
  std::vector<double> wp(n), wm(n), pp(n), pm(n), dw(n), dp(n), d2(n), d3(n), d1p(n), d1m(n), d2p(n), d2m(n);
  for (double x : {3.3, 20.0, 31.7}) {
    beam.evaluate(x + d, wp.data(), nullptr, pp.data(), nullptr);
    beam.evaluate(x - d, wm.data(), nullptr, pm.data(), nullptr);
    beam.evaluate(x, nullptr, dw.data(), nullptr, dp.data());
    beam.evaluate_w_derivatives(x, nullptr, nullptr, d2.data(), d3.data());
    beam.evaluate_w_derivatives(x + d, nullptr, d1p.data(), d2p.data(), nullptr);
    beam.evaluate_w_derivatives(x - d, nullptr, d1m.data(), d2m.data(), nullptr);
    for (int i = 2; i < n; ++i) {
      const double k = beam.elastic_modes()[i - 2].b;
      CHECK(std::abs((wp[i] - wm[i]) / (2 * d) - dw[i]) < kFdTolerance * k * wref);
      CHECK(std::abs((pp[i] - pm[i]) / (2 * d) - dp[i]) < kFdTolerance * k * k * wref);
      CHECK(std::abs((d1p[i] - d1m[i]) / (2 * d) - d2[i]) < kFdTolerance * k * k * wref);
      CHECK(std::abs((d2p[i] - d2m[i]) / (2 * d) - d3[i]) < kFdTolerance * k * k * k * wref);
    }
  }
}

TEST_CASE("truncation by frequency and by count", "[unit]") {
  const BeamSection s = uic60();
  const FreeFreeBeam all(s, 30.0, BeamTheory::kTimoshenko, 1000.0);
  const double fmax = 1000.0;
  CHECK(all.omega()[all.size() - 1] <= 2 * kPi * fmax);
  const FreeFreeBeam more(s, 30.0, BeamTheory::kTimoshenko, 1100.0);
  CHECK(more.omega()[all.size()] > 2 * kPi * fmax);
  const FreeFreeBeam counted(s, 30.0, BeamTheory::kTimoshenko, std::numeric_limits<double>::infinity(), 25);
  REQUIRE(counted.size() == 25);
  for (int i = 0; i < 25; ++i) CHECK_THAT(counted.omega()[i], Catch::Matchers::WithinAbs(all.omega()[i], 1e-9 * all.omega()[i]));
  const FreeFreeBeam both(s, 30.0, BeamTheory::kTimoshenko, 1000.0, 10000);
  CHECK(both.size() == all.size());
  CHECK(FreeFreeBeam(s, 30.0, BeamTheory::kTimoshenko, 1000.0, 2).size() == 2);
}

TEST_CASE("invalid beam input throws InputError listing every problem", "[input]") {
  BeamSection s;
  s.area = -1;
  CHECK(s.validate().size() == 2);  // area and second_moment
  try {
    FreeFreeBeam beam(s, -3.0, BeamTheory::kTimoshenko, 1000.0);
    FAIL("no exception");
  } catch (const trackdyn::InputError& e) {
    CHECK(e.problems().size() == 3);
    CHECK(std::string(e.what()).find("area") != std::string::npos);
  }
  CHECK_THROWS_AS(FreeFreeBeam(uic60(), 10.0, BeamTheory::kTimoshenko, std::numeric_limits<double>::infinity()),
                  trackdyn::InputError);
}

TEST_CASE("estimate_modes: the asymptotic mode count against the Wittrick-Williams count", "[unit]") {
  // Weyl's count k L / pi per propagating branch misses the exact count only by the free ends' phase, which is
  // bounded (Euler-Bernoulli: b_n L - (n + 1/2) pi -> 0; at low n the error is below one mode, and above the
  // Timoshenko cut-off each of the two branches adds at most one more). So |estimate - count| <= 2 for every
  // beam, frequency and theory; the sizes this guards (memory, run time) need far less.
  BeamSection concrete;  // the default B70-like sleeper of case.hpp
  concrete.youngs_modulus = 38e9;
  concrete.shear_modulus = 15.8e9;
  concrete.density = 2500.0;
  concrete.area = 0.0415;
  concrete.second_moment = 1.184e-4;
  concrete.shear_coefficient = 0.833;
  struct Beam {
    BeamSection s;
    double length;
  };
  const Beam beams[] = {{uic60(), 10.0}, {uic60(), 60.3}, {uic60(), 200.0}, {concrete, 2.6}};
  double worst = 0;
  for (const Beam& b : beams)
    for (BeamTheory th : {BeamTheory::kTimoshenko, BeamTheory::kEulerBernoulli}) {
      const FreeFreeBeam beam(b.s, b.length, th, 10.0);  // only count_below is used
      for (double f : {50.0, 200.0, 1000.0, 3000.0, 5000.0, 6000.0, 12000.0, 20000.0}) {
        const int exact = beam.count_below(2.0 * kPi * f);
        const double est = trackdyn::modes::estimate_modes(b.s, b.length, th, f).modes;
        INFO("L = " << b.length << " m, f = " << f << " Hz, EB = " << (th == BeamTheory::kEulerBernoulli)
                    << ": count " << exact << ", estimate " << est);
        CHECK(std::abs(est - exact) <= 2.0);
        worst = std::max(worst, std::abs(est - exact));
      }
    }
  std::printf("estimate_modes: largest |estimate - count| = %.3f modes\n", worst);  // 1.28 when written
  // A 1 MHz request is sized instantly (it would be some 10^5 modes per rail).
  const double huge = trackdyn::modes::estimate_modes(uic60(), 60.3, BeamTheory::kTimoshenko, 1e6).modes;
  CHECK(huge > 5e4);
}
