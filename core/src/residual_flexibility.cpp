#include "trackdyn/core/residual_flexibility.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace trackdyn::core {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Branches {
  std::array<double, 2> lambda;  ///< omega^2 of branch 0 (lower) and 1 (upper)
  std::array<double, 2> weight;  ///< W^2 (mass-normalised displacement component squared)
};

/// The two Timoshenko branches at wavenumber k: symmetric eigenproblem of M^{-1/2} K M^{-1/2}.
Branches branches(const modes::BeamSection& s, double k) {
  const double ei = s.youngs_modulus * s.second_moment;
  const double kga = s.shear_coefficient * s.shear_modulus * s.area;
  const double ra = s.density * s.area;
  const double ri = s.density * s.second_moment;
  const double a = kga * k * k / ra;
  const double b = kga * k / std::sqrt(ra * ri);
  const double d = (ei * k * k + kga) / ri;
  const double mean = 0.5 * (a + d);
  // sqrt, not std::hypot (several times slower, and the kernel's quadrature calls this 160 000 times): the
  // squares stay below 1e30 for k <= 5000 rad/m on any rail section.
  const double rad = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  Branches out;
  out.lambda = {mean - rad, mean + rad};
  for (int i = 0; i < 2; ++i) {
    // eigenvector (b, lambda - a) or (lambda - d, b), whichever is better conditioned
    double u0 = b, u1 = out.lambda[i] - a;
    if (std::abs(u0) + std::abs(u1) < 1e-300 ||
        std::abs(out.lambda[i] - d) > std::abs(out.lambda[i] - a)) {
      u0 = out.lambda[i] - d;
      u1 = b;
    }
    const double n2 = u0 * u0 + u1 * u1;
    out.weight[i] = n2 > 0 ? (u0 * u0 / n2) / ra : (i == 0 ? 1.0 / ra : 0.0);
  }
  return out;
}

/// Euler–Bernoulli dispersion omega = a k^2 with a = sqrt(EI / rho A) [m^2/s].
double eb_dispersion(const modes::BeamSection& s) {
  return std::sqrt(s.youngs_modulus * s.second_moment / (s.density * s.area));
}

/// Smallest k with lambda_b(k) >= lambda_max (lambda_b increases with k).
double crossing(const modes::BeamSection& s, int branch, double lambda_max) {
  if (branches(s, 0.0).lambda[branch] >= lambda_max) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (branches(s, hi).lambda[branch] < lambda_max) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (branches(s, mid).lambda[branch] < lambda_max ? lo : hi) = mid;
  }
  return hi;
}

/// ∫_{k0}^{∞} W_b^2/omega_b^2 dk by Gauss–Legendre on geometric panels, with the analytic tail of branch 0
/// (shear wave: W^2/omega^2 -> 1/(kGA k^2)) beyond the last panel.
double branch_integral(const modes::BeamSection& s, int branch, double k0) {
  static constexpr std::array<double, 8> x = {-0.9602898564975363, -0.7966664774136267,
                                              -0.5255324099163290, -0.1834346424956498,
                                              0.1834346424956498,  0.5255324099163290,
                                              0.7966664774136267,  0.9602898564975363};
  static constexpr std::array<double, 8> w = {0.1012285362903763, 0.2223810344533745,
                                              0.3137066458778873, 0.3626837833783620,
                                              0.3626837833783620, 0.3137066458778873,
                                              0.2223810344533745, 0.1012285362903763};
  const double kga = s.shear_coefficient * s.shear_modulus * s.area;
  // k0 = 0: the whole branch (the upper one, which starts at the cut-off frequency)
  double a = k0 > 0 ? k0 : 1e-9;
  double sum = 0.0;
  const double k_end = std::max(a, 1.0) * 1e7;
  while (a < k_end) {
    const double b = a * 1.05;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double k = 0.5 * (a + b) + 0.5 * (b - a) * x[i];
      const Branches br = branches(s, k);
      sum += 0.5 * (b - a) * w[i] * br.weight[branch] / br.lambda[branch];
    }
    a = b;
  }
  if (branch == 0) sum += 1.0 / (kga * a);
  return sum;
}

}  // namespace

double residual_flexibility(const modes::BeamSection& s, modes::BeamTheory theory,
                            double omega_max) {
  const double lambda_max = omega_max * omega_max;
  if (theory == modes::BeamTheory::kEulerBernoulli) {
    // Single branch omega^2 = EI k^4 / rho A: r = (1/pi) ∫_{k_c}^∞ dk / (EI k^4) = 1 / (3 pi EI k_c^3).
    const double ei = s.youngs_modulus * s.second_moment;
    const double kc = std::sqrt(omega_max / eb_dispersion(s));
    return 1.0 / (3.0 * kPi * ei * kc * kc * kc);
  }
  double r = 0.0;
  for (int b = 0; b < 2; ++b) r += branch_integral(s, b, crossing(s, b, lambda_max));
  return r / kPi;
}

std::vector<double> residual_kernel(const modes::BeamSection& s, modes::BeamTheory theory, double omega_max,
                                    double step, double d_max, std::vector<double>* slope) {
  const int nd = static_cast<int>(std::ceil(d_max / step)) + 1;
  std::vector<double> r(static_cast<std::size_t>(nd), 0.0);
  std::vector<double> dr(static_cast<std::size_t>(nd), 0.0);
  const double lambda_max = omega_max * omega_max;
  // Uniform panels: the integrand oscillates with period 2 pi / d; dk = 0.25 rad/m keeps k d per panel <= 0.15
  // rad for d <= 0.6 m, where 4-point Gauss is exact to ~1e-10. Above k_end the tail decays as 1/k^2 and
  // oscillates; its contribution for d >= step is below 1/(k_end^2 step) relative, i.e. negligible.
  static constexpr std::array<double, 4> gx = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                               0.8611363115940526};
  static constexpr std::array<double, 4> gw = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                               0.3478548451374538};
  const double dk = 0.25, k_end = 5000.0;
  const int nb = theory == modes::BeamTheory::kEulerBernoulli ? 1 : 2;
  // The quadrature nodes k and weights first, then the sums over them for each d_j.
  std::vector<double> kk, wk;
  for (int b = 0; b < nb; ++b) {
    double k0;
    if (theory == modes::BeamTheory::kEulerBernoulli) {
      k0 = std::sqrt(omega_max / eb_dispersion(s));
    } else {
      k0 = crossing(s, b, lambda_max);
    }
    for (double a = k0; a < k_end; a += dk) {
      for (std::size_t i = 0; i < gx.size(); ++i) {
        const double k = a + 0.5 * dk * (1.0 + gx[i]);
        double g;
        if (theory == modes::BeamTheory::kEulerBernoulli) {
          g = 1.0 / (s.youngs_modulus * s.second_moment * k * k * k * k);
        } else {
          const Branches br = branches(s, k);
          g = br.weight[b] / br.lambda[b];
        }
        kk.push_back(k);
        wk.push_back(0.5 * dk * gw[i] * g / kPi);
      }
    }
  }
  // cos(k d_j) and sin(k d_j), d_j = j step, by rotation: (c, s)_{j+1} = (c, s)_j e^{i k step}, two trig calls
  // per node instead of two per node and d (160 000 nodes x 91 d took ~0.5 s). The rounding error grows like
  // j eps (<= 1e-14 relative at j = 90), far below the quadrature's 1e-10.
  // The sums over the nodes are Eigen reductions (SIMD, in its own order of additions).
  // Blocks of kBlock nodes, each rotated through every d_j while it sits in the L1 cache (all nodes at once
  // streamed ~10 MB from memory per d_j).
  constexpr Eigen::Index kBlock = 512;
  const Eigen::Index nk = static_cast<Eigen::Index>(kk.size());
  Eigen::ArrayXd c(kBlock), sn(kBlock), next(kBlock), c1(kBlock), s1(kBlock), wk_k(kBlock);
  for (Eigen::Index q0 = 0; q0 < nk; q0 += kBlock) {
    const Eigen::Index len = std::min(kBlock, nk - q0);
    const Eigen::Map<const Eigen::ArrayXd> k(kk.data() + q0, len), w(wk.data() + q0, len);
    c1.head(len) = (k * step).cos();
    s1.head(len) = (k * step).sin();
    wk_k.head(len) = w * k;
    c.head(len).setOnes();
    sn.head(len).setZero();
    for (int j = 0; j < nd; ++j) {
      r[static_cast<std::size_t>(j)] += (w * c.head(len)).sum();
      dr[static_cast<std::size_t>(j)] -= (wk_k.head(len) * sn.head(len)).sum();
      next.head(len) = c.head(len) * c1.head(len) - sn.head(len) * s1.head(len);
      sn.head(len) = sn.head(len) * c1.head(len) + c.head(len) * s1.head(len);
      c.head(len) = next.head(len);
    }
  }
  if (slope) *slope = dr;
  return r;
}

}  // namespace trackdyn::core

#include "trackdyn/core/infinite_beam.hpp"

namespace trackdyn::core {

double lower_branch_omega(const modes::BeamSection& s, modes::BeamTheory theory, double k) {
  if (theory == modes::BeamTheory::kEulerBernoulli)
    return k * k * eb_dispersion(s);
  return std::sqrt(branches(s, k).lambda[0]);
}

double pinned_pinned_omega(const modes::BeamSection& s, modes::BeamTheory theory, double spacing) {
  return lower_branch_omega(s, theory, kPi / spacing);
}

}  // namespace trackdyn::core
