#include "trackdyn/contact/railpad.hpp"

#include <cmath>
#include <limits>

#include "number.hpp"

namespace trackdyn::contact {
using detail::number;

std::vector<std::string> Railpad::validate() const {
  std::vector<std::string> problems;
  if (curve) {
    if (stiffness != 0.0)
      problems.push_back("pad.stiffness: expected absent with pad.curve, got " + number(stiffness));
  } else if (!(stiffness > 0.0) || !std::isfinite(stiffness)) {
    problems.push_back("pad.stiffness: expected > 0 N/m, got " + number(stiffness));
  }
  if (!(damping >= 0.0) || !std::isfinite(damping))
    problems.push_back("pad.damping: expected >= 0 N s/m, got " + number(damping));
  return problems;
}

std::complex<double> series_complex_stiffness(double k, double c, double r0, double omega) {
  const std::complex<double> kp(k, omega * c);
  return kp / (1.0 + kp * r0);
}

double equivalent_error(double k, double c, double r0, double omega) {
  const std::complex<double> exact = series_complex_stiffness(k, c, r0, omega);
  const std::complex<double> equivalent(series_stiffness(k, r0), omega * series_damping(k, c, r0));
  return std::abs(exact - equivalent) / std::abs(exact);
}

double equivalent_departure(double k, double c, double r0, double relative) {
  if (!(c > 0.0) || !(r0 > 0.0)) return std::numeric_limits<double>::infinity();
  // The error rises monotonically from 0 towards |1/r0 − k_s − iωc_s| / (1/r0) -> ∞: bracket, then bisect.
  const double tau = c * r0 / (1.0 + k * r0);
  double lo = 0.0, hi = 1e-3 / tau;
  while (equivalent_error(k, c, r0, hi) < relative) {
    lo = hi;
    hi *= 2.0;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (equivalent_error(k, c, r0, mid) < relative ? lo : hi) = mid;
  }
  return hi;
}

SeriesPad series_pad(const Railpad& pad, double chi, double r0) {
  SeriesPad out;
  if (pad.curve == nullptr) {
    out.stiffness = series_stiffness(pad.stiffness, r0);
    out.spring = out.stiffness * chi;
    out.damping = series_damping(pad.stiffness, pad.damping, r0);
    return out;
  }
  // S = F_curve(χ − r0 S): Newton on g(S) = S − F_curve(χ − r0 S), g' = 1 + r0 k_t, from S = F_curve(χ). A
  // piecewise-linear curve is exact once e = χ − r0 S lies in its final segment (a few steps, r0 k_t ~ 1e-2).
  double s = pad.curve->value(chi);
  for (int it = 0; it < 8 && r0 > 0.0; ++it) {
    const double e = chi - r0 * s;
    const double g = s - pad.curve->value(e);
    s -= g / (1.0 + r0 * pad.curve->slope(e));
  }
  const double kt = pad.curve->slope(chi - r0 * s);
  out.spring = s;
  out.stiffness = series_stiffness(kt, r0);
  out.damping = series_damping(kt, pad.damping, r0);
  return out;
}

}  // namespace trackdyn::contact
