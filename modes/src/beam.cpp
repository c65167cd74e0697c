// Free-free Timoshenko / Euler-Bernoulli beam modes: frequency equation, root bracketing checked by the
// Wittrick-Williams count, bounded mode shapes, mass normalisation. Equations in wave.hpp and beam.hpp.
#include "trackdyn/modes/beam.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "trackdyn/core/error.hpp"
#include "wave.hpp"

namespace trackdyn::modes {
namespace {

using detail::Rigidity;
using detail::Wave;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Safety factor on the clamped-clamped lower bound of the Wittrick-Williams members (J0 = 0 must hold).
constexpr double kMemberMargin = 1.1;
/// Largest change of b h (and of c h above the cut-off) between grid points of the root scan. The roots of one
/// class are about pi apart in b h (and in c h on the second branch), so a step of pi/8 separates them with a
/// wide margin; closer pairs (two branches crossing) are caught by the count and resolved by bisection.
/// (TRACKDYN_MODES_COARSE_SCAN: a deliberately too coarse scan, for the test of the count-guided subdivision.)
#ifdef TRACKDYN_MODES_COARSE_SCAN
constexpr double kScanPhaseStep = kPi * 1.7;
constexpr double kScanCutoffStep = 5.0;
#else
constexpr double kScanPhaseStep = kPi / 8.0;
/// Change of a2 h^2 allowed per step near the cut-off, where the second wavenumber passes through zero.
constexpr double kScanCutoffStep = 0.3;
#endif
constexpr int kMaxSubdivisionDepth = 60;
constexpr int kQuadraturePoints = 10;

Rigidity rigidity(const BeamSection& s, BeamTheory t) {
  Rigidity r;
  r.ei = s.youngs_modulus * s.second_moment;
  r.kga = s.shear_coefficient * s.shear_modulus * s.area;
  r.ra = s.density * s.area;
  r.ri = s.density * s.second_moment;
  r.eb = t == BeamTheory::kEulerBernoulli;
  return r;
}

/// Gauss-Legendre nodes and weights on [-1, 1] by Newton iteration on P_n (Golub-Welsch not needed for n = 10).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

/// d omega per unit change of b and of a2 (from implicit differentiation of the dispersion relation P(S) = 0).
void wave_rates(const Rigidity& r, const Wave& wv, double& db_domega, double& da2_domega) {
  const double w = wv.omega;
  if (r.eb) {
    db_domega = wv.b / (2.0 * w);
    da2_domega = 0;  // the second pair is evanescent at every frequency
    return;
  }
  const double c1 = r.kga * r.ri + r.ra * r.ei;
  auto ds = [&](double s) {
    const double dps = 2.0 * r.ei * r.kga * s + w * w * c1;
    const double dpw = 2.0 * w * c1 * s + 4.0 * r.ra * r.ri * w * w * w - 2.0 * r.ra * r.kga * w;
    return -dpw / dps;
  };
  db_domega = -ds(-wv.b * wv.b) / (2.0 * wv.b);
  da2_domega = ds(wv.a2);
}

/// Exact dynamic stiffness (4x4, dofs w, psi at both ends) of a member of length ell at omega.
Eigen::Matrix4d member_stiffness(const Rigidity& r, double omega, double ell) {
  const Wave wv = detail::wave_numbers(r, omega);
  const double g = 0.5 * ell;
  const double mw2 = r.ra * omega * omega;
  Eigen::Matrix4d bm, fm;
  for (int end = 0; end < 2; ++end) {
    const double xi = end == 0 ? -g : g;
    const double c1 = std::cos(wv.b * xi), s1 = std::sin(wv.b * xi);
    double c2, s2;
    detail::pair2(wv, g, xi, c2, s2);
    // columns: (C1, -beta S1), (S1, beta C1), (gamma C2, S2), (gamma a2 S2, C2)
    const std::array<double, 4> w = {c1, s1, wv.gamma * c2, wv.gamma * wv.a2 * s2};
    const std::array<double, 4> psi = {-wv.beta * s1, wv.beta * c1, s2, c2};
    // Q = kGA (w' - psi), M = E I psi' of each column (wave.hpp identities)
    const std::array<double, 4> q = {-(mw2 / wv.b) * s1, (mw2 / wv.b) * c1, -mw2 * wv.gamma * s2,
                                     -mw2 * wv.gamma * c2};
    const std::array<double, 4> m = {-r.ei * wv.beta * wv.b * c1, -r.ei * wv.beta * wv.b * s1, r.ei * c2,
                                     r.ei * wv.a2 * s2};
    const double sign = end == 0 ? -1.0 : 1.0;  // nodal forces: -Q, -M at the left end; Q, M at the right
    for (int c = 0; c < 4; ++c) {
      bm(2 * end, c) = w[c];
      bm(2 * end + 1, c) = psi[c];
      fm(2 * end, c) = sign * q[c];
      fm(2 * end + 1, c) = sign * m[c];
    }
  }
  Eigen::Matrix4d k = fm * bm.fullPivLu().inverse();
  return 0.5 * (k + k.transpose());
}

/// Longest member whose first clamped-clamped frequency provably exceeds omega (so that J0 = 0 in the
/// Wittrick-Williams count). With w = psi = 0 at both ends, Poincare's inequality int u'^2 >= (pi/l)^2 int u^2
/// and (w' - psi)^2 >= (1 - e) w'^2 - (1/e - 1) psi^2 with e = 1 / (1 + t/2), t = E I pi^2 / (kGA l^2), bound the
/// Rayleigh quotient: omega_cc^2 >= min(E I pi^2 / (2 rho I l^2), E I pi^4 / (rho A l^4 (2 + t))).
/// Euler-Bernoulli (t = 0, no rho I): omega_cc^2 >= E I pi^4 / (rho A l^4).
double member_length(const Rigidity& r, double omega) {
  const double w = kMemberMargin * std::max(omega, 1e-300);
  const double pi2 = kPi * kPi, pi4 = pi2 * pi2;
  if (r.eb) return kPi * std::sqrt(std::sqrt(r.ei / (r.ra * w * w)));
  const double l1 = kPi * std::sqrt(r.ei / (2.0 * r.ri)) / w;
  // 2 X^2 + (E I pi^2 / kGA) X - E I pi^4 / (rho A w^2) <= 0 with X = l^2, positive root without cancellation
  const double bq = r.ei * pi2 / r.kga, cq = r.ei * pi4 / (r.ra * w * w);
  const double x = 2.0 * cq / (bq + std::sqrt(bq * bq + 8.0 * cq));
  return std::min(l1, std::sqrt(x));
}

/// Number of negative eigenvalues of the assembled free-free dynamic stiffness (Gauss elimination without
/// interchanges on the band, Wittrick & Williams 1971); -1 when a pivot is exactly zero.
int negative_eigenvalues(const Eigen::Matrix4d& ke, int elements) {
  const int n = 2 * (elements + 1);
  std::vector<std::array<double, 4>> band(n, std::array<double, 4>{0, 0, 0, 0});
  for (int e = 0; e < elements; ++e)
    for (int r = 0; r < 4; ++r)
      for (int c = r; c < 4; ++c) band[2 * e + r][c - r] += ke(r, c);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const double piv = band[i][0];
    if (piv == 0.0) return -1;
    if (piv < 0) ++count;
    for (int r = 1; r < 4 && i + r < n; ++r) {
      const double f = band[i][r] / piv;
      if (f == 0.0) continue;
      for (int c = r; c < 4 && i + c < n; ++c) band[i + r][c - r] -= f * band[i][c];
    }
  }
  return count;
}

struct Root {
  double omega;
  bool symmetric;
};

}  // namespace

std::vector<std::string> BeamSection::validate() const {
  std::vector<std::string> p;
  auto positive = [&](double v, const char* name, const char* unit) {
    if (!(v > 0) || !std::isfinite(v)) {
      std::ostringstream os;
      os << name << ": expected > 0 " << unit << ", got " << v;
      p.push_back(os.str());
    }
  };
  positive(youngs_modulus, "youngs_modulus", "Pa");
  positive(shear_modulus, "shear_modulus", "Pa");
  positive(density, "density", "kg/m^3");
  positive(area, "area", "m^2");
  positive(second_moment, "second_moment", "m^4");
  positive(shear_coefficient, "shear_coefficient", "");
  return p;
}

ModeCountEstimate estimate_modes(const BeamSection& s, double length, BeamTheory theory, double max_frequency_hz) {
  ModeCountEstimate e;
  if (!(length > 0) || !(max_frequency_hz > 0) || !s.validate().empty()) return e;
  const Rigidity r = rigidity(s, theory);
  const Wave wv = detail::wave_numbers(r, 2.0 * kPi * max_frequency_hz);
  const bool second = !r.eb && wv.a2 < 0;  // above the cut-off: c = sqrt(-a2) propagates
  e.modes = 2.0 + std::max(0.0, wv.b * length / kPi - 0.5) + (second ? wv.k2 * length / kPi : 0.0);
  e.max_wavenumber = std::max(wv.b, wv.k2);
  return e;
}

int FreeFreeBeam::count_below(double omega) const {
  if (!(omega > 0)) return 0;
  const Rigidity r = rigidity(section_, theory_);
  const int elements = std::max(1, static_cast<int>(std::ceil(length_ / member_length(r, omega))));
  double w = omega;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int c = negative_eigenvalues(member_stiffness(r, w, length_ / elements), elements);
    if (c >= 0) return c;
    w = omega * (1.0 + 1e-13 * (attempt + 1));  // exactly singular: a root at omega, count just above
  }
  throw NumericalError("Wittrick-Williams count failed (zero pivots)", 0.0, "modes", omega);
}

FreeFreeBeam::FreeFreeBeam(const BeamSection& s, double length, BeamTheory theory, double max_frequency_hz,
                           int max_count)
    : section_(s), theory_(theory), length_(length) {
  std::vector<std::string> problems = s.validate();
  if (!(length > 0) || !std::isfinite(length)) problems.push_back("length: expected > 0 m");
  if (!(max_frequency_hz > 0)) problems.push_back("max_frequency: expected > 0 Hz");
  if (!std::isfinite(max_frequency_hz) && max_count < 0)
    problems.push_back("max_frequency: infinite without a maximum count");
  if (!problems.empty()) {
    std::vector<InputProblem> ip;
    for (const auto& m : problems) ip.push_back(InputProblem{"", 0, 0, "beam", m});
    throw InputError(ip);
  }
  const Rigidity r = rigidity(s, theory);
  const double h = 0.5 * length;
  // rotary inertia enters the mass only for Timoshenko (classical EB has none)
  const double ri_mass = r.eb ? 0.0 : r.ri;
  cutoff_omega_ = r.eb ? kInf : std::sqrt(r.kga / r.ri);
  rigid_translation_ = 1.0 / std::sqrt(r.ra * length);
  rigid_rotation_ = -1.0 / std::sqrt(r.ra * length * length * length / 12.0 + ri_mass * length);

  const double omega_max = 2.0 * kPi * max_frequency_hz;
  if (max_count >= 0 && max_count <= 2) {
    omega_.setZero(std::max(max_count, 0));
    return;
  }
  // Highest frequency to scan.
  double omega_top = omega_max;
  if (max_count > 2) {
    // EB roots b L ~ (n + 1/2) pi bound the Timoshenko ones from above; grow until the count is reached.
    const double bl = (max_count - 2 + 1.5) * kPi;
    double wc = (bl / length) * (bl / length) * std::sqrt(r.ei / r.ra);
    while (count_below(wc) < max_count) wc *= 1.25;
    omega_top = std::min(omega_top, wc);
  }

  // Lowest scan point: far below the first elastic root (b h = 0.25; the first EB root has b h = 2.365).
  double omega0 = (0.25 / h) * (0.25 / h) * std::sqrt(r.ei / r.ra);
  for (int i = 0; count_below(omega0) != 2; ++i) {
    if (i > 20) throw NumericalError("free-free beam: no rigid-only frequency range found", 0, "modes", omega0);
    omega0 *= 0.25;
  }
  double omega_end = omega_top * (1.0 + 1e-7);

  auto fval = [&](double w, bool sym) {
    return detail::frequency_function(detail::wave_numbers(r, w), h, sym);
  };
  auto sgn = [](double v) { return v < 0 ? -1 : 1; };

  // Scan grid.
  std::vector<double> grid{omega0};
  while (grid.back() < omega_end) {
    const double w = grid.back();
    const Wave wv = detail::wave_numbers(r, w);
    double dbw, da2w;
    wave_rates(r, wv, dbw, da2w);
    double step = kScanPhaseStep / (h * std::abs(dbw));
    const double theta = wv.k2 * h;
    if (!r.eb && (wv.a2 < 0 || theta < 3.0) && da2w != 0.0)
      step = std::min(step, std::max(kScanCutoffStep, 2.0 * theta * kScanPhaseStep) / (h * h * std::abs(da2w)));
    step = std::max(step, 1e-12 * w);
    grid.push_back(std::min(w + step, omega_end));
  }
  const size_t ng = grid.size();
  std::vector<double> fs(ng), fa(ng);
  for (size_t i = 0; i < ng; ++i) {
    fs[i] = fval(grid[i], true);
    fa[i] = fval(grid[i], false);
  }
  // Brackets: intervals with a sign change of one class' frequency function.
  struct Bracket {
    double lo, hi, flo;
    bool symmetric;
  };
  std::vector<Bracket> brackets;
  auto collect = [&](double lo, double hi, double fslo, double fshi, double falo, double fahi) {
    if (sgn(fslo) != sgn(fshi)) brackets.push_back({lo, hi, fslo, true});
    if (sgn(falo) != sgn(fahi)) brackets.push_back({lo, hi, falo, false});
  };
  auto changes = [&](double a, double b, double c, double d) {
    return (sgn(a) != sgn(b) ? 1 : 0) + (sgn(c) != sgn(d) ? 1 : 0);
  };
  int found = 0;
  for (size_t i = 0; i + 1 < ng; ++i) found += changes(fs[i], fs[i + 1], fa[i], fa[i + 1]);
  int expected = count_below(omega_end) - 2;
  if (found == expected) {
    for (size_t i = 0; i + 1 < ng; ++i) collect(grid[i], grid[i + 1], fs[i], fs[i + 1], fa[i], fa[i + 1]);
  } else {
    // Reconcile interval by interval: the Wittrick-Williams count J(hi) - J(lo) is exact; a sign change
    // implies at least one root of that class, so equality per interval means one root per bracket.
    std::vector<int> jn(ng);
    for (size_t i = 0; i < ng; ++i) jn[i] = count_below(grid[i]);
    struct Work {
      double lo, hi, fslo, fshi, falo, fahi;
      int jlo, jhi, depth;
    };
    std::vector<Work> stack;
    for (size_t i = 0; i + 1 < ng; ++i)
      stack.push_back({grid[i], grid[i + 1], fs[i], fs[i + 1], fa[i], fa[i + 1], jn[i], jn[i + 1], 0});
    while (!stack.empty()) {
      Work wk = stack.back();
      stack.pop_back();
      const int n = changes(wk.fslo, wk.fshi, wk.falo, wk.fahi);
      if (n == wk.jhi - wk.jlo) {
        collect(wk.lo, wk.hi, wk.fslo, wk.fshi, wk.falo, wk.fahi);
        continue;
      }
      if (wk.depth >= kMaxSubdivisionDepth || n > wk.jhi - wk.jlo) {
        std::ostringstream os;
        os << "free-free beam: " << n << " roots of the frequency equation found in [" << wk.lo << ", " << wk.hi
           << "] rad/s, Wittrick-Williams count " << (wk.jhi - wk.jlo);
        throw NumericalError(os.str(), 0.0, "modes", wk.lo);
      }
      const double mid = 0.5 * (wk.lo + wk.hi);
      const double fsm = fval(mid, true), fam = fval(mid, false);
      const int jm = count_below(mid);
      stack.push_back({wk.lo, mid, wk.fslo, fsm, wk.falo, fam, wk.jlo, jm, wk.depth + 1});
      stack.push_back({mid, wk.hi, fsm, wk.fshi, fam, wk.fahi, jm, wk.jhi, wk.depth + 1});
    }
    found = static_cast<int>(brackets.size());
    expected = count_below(omega_end) - 2;
    if (found != expected) {
      std::ostringstream os;
      os << "free-free beam: " << found << " roots found below " << omega_end
         << " rad/s, Wittrick-Williams count " << expected;
      throw NumericalError(os.str(), 0.0, "modes", omega_end);
    }
  }
  // Bisection to full precision in each bracket (the function is continuous, so it converges to a root).
  std::vector<Root> roots;
  for (const Bracket& br : brackets) {
    double lo = br.lo, hi = br.hi;
    const int slo = sgn(br.flo);
    for (int it = 0; it < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (sgn(fval(mid, br.symmetric)) == slo)
        lo = mid;
      else
        hi = mid;
    }
    roots.push_back({0.5 * (lo + hi), br.symmetric});
  }
  std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) { return a.omega < b.omega; });
  // Truncate.
  std::vector<Root> kept;
  for (const Root& rt : roots) {
    if (rt.omega > omega_max) break;
    if (max_count >= 0 && static_cast<int>(kept.size()) + 2 >= max_count) break;
    kept.push_back(rt);
  }

  // Mode coefficients and mass normalisation.
  std::vector<double> gx, gw;
  gauss_legendre(kQuadraturePoints, gx, gw);
  modes_.clear();
  for (const Root& rt : kept) {
    const Wave wv = detail::wave_numbers(r, rt.omega);
    Mode md;
    md.symmetric = rt.symmetric;
    md.omega = rt.omega;
    md.b = wv.b;
    md.beta = wv.beta;
    md.a2 = wv.a2;
    md.gamma = wv.gamma;
    const double c1 = std::cos(wv.b * h), s1 = std::sin(wv.b * h);
    double c2, s2;
    detail::pair2(wv, h, h, c2, s2);
    const double bb = wv.beta * wv.b;
    const double s2scale = std::min(h, wv.k2 > 0 ? 1.0 / wv.k2 : kInf);
    // Null vector of the 2x2 boundary system from the better-scaled row (moment row or shear row).
    double pm, qm, ps, qs, nm, ns;
    if (rt.symmetric) {
      pm = c2, qm = bb * c1;                 // moment row (-beta b C1, C2)
      ps = wv.gamma * s2, qs = -s1 / wv.b;   // shear row (S1 / b, gamma S2)
      nm = std::hypot(bb * c1, c2) / std::hypot(bb, 1.0);
      ns = std::hypot(s1 / wv.b, wv.gamma * s2) / std::hypot(1.0 / wv.b, wv.gamma * s2scale);
    } else {
      pm = wv.a2 * s2, qm = bb * s1;         // moment row (-beta b S1, a2 S2)
      ps = wv.gamma * c2, qs = wv.b > 0 ? c1 / wv.b : 0;  // shear row (C1 / b, -gamma C2)
      nm = std::hypot(bb * s1, wv.a2 * s2) / std::hypot(bb, std::abs(wv.a2) * s2scale);
      ns = std::hypot(c1 / wv.b, wv.gamma * c2) / std::hypot(1.0 / wv.b, wv.gamma);
    }
    md.p = nm >= ns ? pm : ps;
    md.q = nm >= ns ? qm : qs;
    // norm: both w^2 and psi^2 are even about mid-span, integrate over [0, h] and double
    const double kmax = std::max({wv.b, wv.k2, 1.0 / h});
    const int panels = std::max(1, static_cast<int>(std::ceil(h * kmax)));
    const double pl = h / panels;
    double norm = 0;
    for (int pn = 0; pn < panels; ++pn) {
      for (int g = 0; g < kQuadraturePoints; ++g) {
        const double xi = pl * (pn + 0.5 * (gx[g] + 1.0));
        const double cc1 = std::cos(wv.b * xi), ss1 = std::sin(wv.b * xi);
        double cc2, ss2;
        detail::pair2(wv, h, xi, cc2, ss2);
        double w, ps_;
        if (rt.symmetric) {
          w = md.p * cc1 + md.q * wv.gamma * cc2;
          ps_ = -md.p * wv.beta * ss1 + md.q * ss2;
        } else {
          w = md.p * ss1 + md.q * wv.gamma * wv.a2 * ss2;
          ps_ = md.p * wv.beta * cc1 + md.q * cc2;
        }
        norm += 0.5 * pl * gw[g] * (r.ra * w * w + ri_mass * ps_ * ps_);
      }
    }
    const double scale = 1.0 / std::sqrt(2.0 * norm);
    md.p *= scale;
    md.q *= scale;
    // sign: w(0) > 0 (xi = -h), or psi(0) > 0 when w(0) is negligible
    double w0, psi0;
    {
      const double cc1 = std::cos(wv.b * h), ss1 = -std::sin(wv.b * h);
      double cc2, ss2;
      detail::pair2(wv, h, -h, cc2, ss2);
      if (rt.symmetric) {
        w0 = md.p * cc1 + md.q * wv.gamma * cc2;
        psi0 = -md.p * wv.beta * ss1 + md.q * ss2;
      } else {
        w0 = md.p * ss1 + md.q * wv.gamma * wv.a2 * ss2;
        psi0 = md.p * wv.beta * cc1 + md.q * cc2;
      }
    }
    const bool flip = std::abs(w0) > 1e-6 * rigid_translation_ ? w0 < 0 : psi0 < 0;
    if (flip) {
      md.p = -md.p;
      md.q = -md.q;
    }
    max_wavenumber_ = std::max({max_wavenumber_, wv.b, wv.k2});
    modes_.push_back(md);
  }
  omega_.setZero(2 + static_cast<int>(modes_.size()));
  for (size_t i = 0; i < modes_.size(); ++i) omega_[2 + i] = modes_[i].omega;
}

void FreeFreeBeam::evaluate_all(double x, double* w, double* dw, double* d2w, double* d3w, double* psi,
                                double* dpsi) const {
  x = std::min(std::max(x, 0.0), length_);
  const double h = 0.5 * length_;
  const double xi = x - h;
  const int n = size();
  // rigid modes
  if (n > 0) {
    if (w) w[0] = rigid_translation_;
    if (dw) dw[0] = 0;
    if (d2w) d2w[0] = 0;
    if (d3w) d3w[0] = 0;
    if (psi) psi[0] = 0;
    if (dpsi) dpsi[0] = 0;
  }
  if (n > 1) {
    if (w) w[1] = rigid_rotation_ * xi;
    if (dw) dw[1] = rigid_rotation_;
    if (d2w) d2w[1] = 0;
    if (d3w) d3w[1] = 0;
    if (psi) psi[1] = rigid_rotation_;
    if (dpsi) dpsi[1] = 0;
  }
  for (size_t i = 0; i < modes_.size(); ++i) {
    const Mode& md = modes_[i];
    Wave wv;
    wv.b = md.b;
    wv.a2 = md.a2;
    wv.k2 = std::sqrt(std::abs(md.a2));
    const double c1 = std::cos(md.b * xi), s1 = std::sin(md.b * xi);
    double c2, s2;
    detail::pair2(wv, h, xi, c2, s2);
    const double b = md.b, g = md.gamma, a2 = md.a2, p = md.p, q = md.q;
    const size_t k = i + 2;
    if (md.symmetric) {
      if (w) w[k] = p * c1 + q * g * c2;
      if (dw) dw[k] = -p * b * s1 + q * g * a2 * s2;
      if (d2w) d2w[k] = -p * b * b * c1 + q * g * a2 * c2;
      if (d3w) d3w[k] = p * b * b * b * s1 + q * g * a2 * a2 * s2;
      if (psi) psi[k] = -p * md.beta * s1 + q * s2;
      if (dpsi) dpsi[k] = -p * md.beta * b * c1 + q * c2;
    } else {
      if (w) w[k] = p * s1 + q * g * a2 * s2;
      if (dw) dw[k] = p * b * c1 + q * g * a2 * c2;
      if (d2w) d2w[k] = -p * b * b * s1 + q * g * a2 * a2 * s2;
      if (d3w) d3w[k] = -p * b * b * b * c1 + q * g * a2 * a2 * c2;
      if (psi) psi[k] = p * md.beta * c1 + q * c2;
      if (dpsi) dpsi[k] = -p * md.beta * b * s1 + q * a2 * s2;
    }
  }
}

void FreeFreeBeam::evaluate(double x, double* w, double* dw, double* psi, double* dpsi) const {
  evaluate_all(x, w, dw, nullptr, nullptr, psi, dpsi);
}

void FreeFreeBeam::evaluate_w_derivatives(double x, double* d0, double* d1, double* d2, double* d3) const {
  evaluate_all(x, d0, d1, d2, d3, nullptr, nullptr);
}

namespace {
double one(const FreeFreeBeam& beam, int n, double x, int which) {
  if (n < 0 || n >= beam.size()) throw std::out_of_range("FreeFreeBeam: mode index out of range");
  std::vector<double> v(beam.size());
  beam.evaluate(x, which == 0 ? v.data() : nullptr, which == 1 ? v.data() : nullptr,
                which == 2 ? v.data() : nullptr, which == 3 ? v.data() : nullptr);
  return v[n];
}
}  // namespace

double FreeFreeBeam::w(int n, double x) const { return one(*this, n, x, 0); }
double FreeFreeBeam::dw(int n, double x) const { return one(*this, n, x, 1); }
double FreeFreeBeam::psi(int n, double x) const { return one(*this, n, x, 2); }
double FreeFreeBeam::dpsi(int n, double x) const { return one(*this, n, x, 3); }

bool FreeFreeBeam::symmetric(int n) const {
  if (n == 0) return true;
  if (n == 1) return false;
  return modes_.at(n - 2).symmetric;
}

}  // namespace trackdyn::modes
