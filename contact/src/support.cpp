#include "trackdyn/contact/support.hpp"

#include <cmath>

#include "number.hpp"

namespace trackdyn::contact {
using detail::number;

std::vector<std::string> SupportPoint::validate() const {
  std::vector<std::string> problems;
  auto finite_at_least = [&problems](double v, double low, bool strict, const char* what,
                                     const char* unit) {
    if (std::isfinite(v) && (strict ? v > low : v >= low)) return;
    problems.push_back(std::string(what) + ": expected " + (strict ? "> " : ">= ") + number(low) +
                       " " + unit + ", got " + number(v));
  };
  finite_at_least(k_ballast, 0.0, true, "ballast stiffness", "N/m");
  finite_at_least(c_ballast, 0.0, false, "ballast damping", "N s/m");
  finite_at_least(gap, 0.0, false, "gap", "m");
  if (has_usp) {
    finite_at_least(k_usp, 0.0, true, "usp stiffness", "N/m");
    finite_at_least(c_usp, 0.0, false, "usp damping", "N s/m");
    // Open, the node follows ż_n = ż_s + (k_u/c_u)(z_s − z_n): with c_u = 0 and c_b > 0 the node
    // equation is singular on opening (docs/model.md §3).
    if (usp_damping_missing(c_usp, c_ballast))
      problems.push_back("usp damping: expected > 0 N s/m with ballast damping " +
                         number(c_ballast) + " N s/m, got 0");
  }
  return problems;
}

SupportTangent tangent(const SupportPoint& p, double z_s, double zdot_s, double z_n) {
  SupportTangent t;
  const bool bilateral = p.bilateral();
  if (!p.has_usp) {
    if (bilateral || (z_s >= p.gap && p.k_ballast * (z_s - p.gap) + p.c_ballast * zdot_s >= 0.0))
      t.force_zs = p.k_ballast;
    return t;
  }
  if (!p.node_is_state()) {
    if (bilateral || z_s >= p.gap) t.force_zs = p.k_usp * p.k_ballast / (p.k_usp + p.k_ballast);
    return t;
  }
  const double c = p.c_usp + p.c_ballast;
  const double rate_closed = (p.k_usp * (z_s - z_n) + p.c_usp * zdot_s - p.k_ballast * (z_n - p.gap)) / c;
  if (bilateral || (z_n >= p.gap && p.k_ballast * (z_n - p.gap) + p.c_ballast * rate_closed >= 0.0)) {
    t.rate_zs = p.k_usp / c;
    t.rate_zn = -(p.k_usp + p.k_ballast) / c;
    t.force_zs = p.c_ballast * t.rate_zs;
    t.force_zn = p.k_ballast + p.c_ballast * t.rate_zn;
  } else {
    t.rate_zs = p.k_usp / p.c_usp;
    t.rate_zn = -t.rate_zs;
  }
  return t;
}

double static_force(const SupportPoint& p, double z_s, double* tangent) {
  const double k_eq =
      p.has_usp ? p.k_usp * p.k_ballast / (p.k_usp + p.k_ballast) : p.k_ballast;
  const bool closed = p.bilateral() || z_s > p.gap;
  if (tangent) *tangent = closed ? k_eq : 0.0;
  return closed ? k_eq * (z_s - p.gap) : 0.0;
}

std::complex<double> complex_stiffness(const SupportPoint& p, double omega) {
  const std::complex<double> kb(p.k_ballast, omega * p.c_ballast);
  if (!p.has_usp) return kb;
  const std::complex<double> ku(p.k_usp, omega * p.c_usp);
  return ku * kb / (ku + kb);
}

double node_rate_constant(const SupportPoint& p) {
  return p.node_is_state() ? (p.k_usp + p.k_ballast) / (p.c_usp + p.c_ballast) : 0.0;
}

double stored_energy(const SupportPoint& p, double z_s, double z_n) {
  if (!p.has_usp) return 0.5 * p.k_ballast * (z_s - p.gap) * (z_s - p.gap);
  if (!p.node_is_state()) z_n = static_node(p, z_s);
  return 0.5 * p.k_usp * (z_s - z_n) * (z_s - z_n) + 0.5 * p.k_ballast * (z_n - p.gap) * (z_n - p.gap);
}

double dissipated_power(const SupportPoint& p, double z_s, double zdot_s, double z_n) {
  if (p.node_is_state()) {
    const SupportResponse resp = evaluate(p, z_s, zdot_s, z_n);
    return p.c_usp * (zdot_s - resp.node_rate) * (zdot_s - resp.node_rate) +
           p.c_ballast * resp.node_rate * resp.node_rate;
  }
  if (!p.has_usp) return p.c_ballast * zdot_s * zdot_s;
  return 0.0;
}

double static_node(const SupportPoint& p, double z_s) {
  if (!p.has_usp || !(p.bilateral() || z_s > p.gap)) return z_s;
  return p.gap + p.k_usp * (z_s - p.gap) / (p.k_usp + p.k_ballast);
}

}  // namespace trackdyn::contact
