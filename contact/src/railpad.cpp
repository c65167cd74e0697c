#include "trackdyn/contact/railpad.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "number.hpp"

namespace trackdyn::contact {
using detail::number;

double Railpad::steepest_stiffness() const {
  double k = stiffness > 0 ? stiffness : 0.0;
  if (curve) {
    const std::vector<double>& xs = curve->x();
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) k = std::max(k, curve->slope(xs[i]));
  }
  return k;
}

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

SeriesPad series_pad(const Railpad& pad, double chi_m, double r0) {
  SeriesPad out;
  out.spring = pad.series_spring(chi_m, r0);
  // the pad's own compression e = χ_m − r0 S sets a curve's tangent (a linear pad's does not depend on it)
  const double kt = pad.tangent_stiffness(pad.curve ? chi_m - r0 * out.spring : 0.0);
  out.stiffness = series_stiffness(kt, r0);
  out.damping = series_damping(kt, pad.damping, r0);
  return out;
}

}  // namespace trackdyn::contact
