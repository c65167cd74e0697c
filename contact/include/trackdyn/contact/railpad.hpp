#pragma once
// Railpad between rail and rail seat (docs/model.md §3 "Railpad"): χ = u_rail − u_seat [m] (z down, so
// χ > 0 compresses the pad), bilateral because the clips hold the rail.
//   linear:    F = k χ + c χ̇
//   nonlinear: F = F_curve(χ) + c χ̇   (pad.curve; then `stiffness` is unused and must be 0)
// In the coupled model the pad's spring sits in series with the rail's residual flexibility r0 (the static
// correction of the omitted rail modes, core/residual_flexibility.hpp): the modal compression χ_m (retained
// rail modes minus seat) splits into the pad's own compression e and r0 S, S = F_s(e), e = χ_m − r0 S.
// The pad's damper is in series with r0 too: e = χ_m − r0 F, F = k e + c ė. Exactly, that is a first-order
// internal state,
//   c ė = χ_m/r0 − (k + 1/r0) e,   time constant τ = c/(k + 1/r0) = c r0/(1 + k r0)
// (1.9 µs for 120 kN/mm, 15 kNs/m on 60E1 at 3 kHz: far below any usable rk4 step), with the complex stiffness
//   K(ω) = (k + iωc)/(1 + (k + iωc) r0)
//        = k_s + iω c_s/(1 + ω²τ²) + (ω²τ²/(1 + ω²τ²)) / (r0 (1 + k r0)),
//   k_s = k/(1 + k r0),   c_s = c/(1 + k r0)².
// The model uses its low-frequency equivalent, k_s in parallel with c_s (the first two terms of K's expansion
// in ω; no state, and c_s < c, so no eigenvalue grows). Its error |K − (k_s + iω c_s)|/|K| ≈ ω²τ²/(k r0) · k_s/|K|
// reaches 1 % at 1.21 kHz for that pad (equivalent_departure(); the old law, k_s in parallel with c, at
// 0.42 kHz): the exact K stiffens towards 1/r0, like a negative mass c² r0/(1 + k r0)³ = 0.03 kg per seat.
// A force curve, linearised about its own compression e: S(χ_m) solves S = F_curve(χ_m − r0 S), its slope is
// k_s = k_t/(1 + k_t r0) and c_s = c/(1 + k_t r0)², k_t = F_curve'(e) (so c_s steps where e crosses a break
// point of the curve, by 2 c r0 Δk_t relative to c).
// This file is the one place that law is written: the right-hand side, the static solver, the stability
// estimate, the receptance and the energy balance all call it.
#include <complex>
#include <string>
#include <vector>

#include "trackdyn/contact/force_curve.hpp"

namespace trackdyn::contact {

/// k_s = k/(1 + k r0) [N/m]: the spring k [N/m] in series with r0 [m/N].
inline double series_stiffness(double k, double r0) { return k / (1.0 + k * r0); }
/// c_s = c/(1 + k r0)² [N s/m]: the damper c of a pad of (tangent) stiffness k, in series with r0.
inline double series_damping(double k, double c, double r0) {
  const double a = 1.0 + k * r0;
  return c / (a * a);
}
/// The exact K(ω) = (k + iωc)/(1 + (k + iωc) r0) [N/m] at ω [rad/s].
std::complex<double> series_complex_stiffness(double k, double c, double r0, double omega);
/// |K(ω) − (k_s + iω c_s)| / |K(ω)|: the relative error of the equivalent at ω [rad/s].
double equivalent_error(double k, double c, double r0, double omega);
/// The lowest ω [rad/s] where equivalent_error reaches `relative` (it grows with ω); +inf where it never does
/// (c = 0 or r0 = 0: the equivalent is exact).
double equivalent_departure(double k, double c, double r0, double relative);

/// The pad's equivalent at a modal compression χ_m [m], in series with r0 (series_pad below).
struct SeriesPad {
  double spring = 0.0;     ///< S [N]: the spring part (k_s χ_m, or the curve's S(χ_m))
  double stiffness = 0.0;  ///< k_s = dS/dχ_m [N/m]
  double damping = 0.0;    ///< c_s [N s/m]: the damper's force is c_s χ̇_m

  /// Complex stiffness at circular frequency ω [rad/s] of this linearisation: κ = k_s + iω c_s.
  std::complex<double> complex_stiffness(double omega) const { return {stiffness, omega * damping}; }
  /// Power dissipated by the damper [W] at compression rate χ̇_m: c_s χ̇_m².
  double dissipated_power(double chi_dot) const { return damping * chi_dot * chi_dot; }
};

struct Railpad {
  double stiffness = 0.0;  ///< k_p [N/m] per rail seat, > 0 without a curve, == 0 with one
  double damping = 0.0;    ///< c_p [N s/m] per rail seat, >= 0
  /// F_curve(χ) when set (not owned: the model that holds the curves must outlive the pad).
  const ForceCurve* curve = nullptr;

  double force(double chi, double chi_dot) const {  ///< F [N], compression positive
    return (curve ? curve->value(chi) : stiffness * chi) + damping * chi_dot;
  }
  double tangent_stiffness(double chi) const {  ///< ∂F/∂χ [N/m]
    return curve ? curve->slope(chi) : stiffness;
  }
  /// The spring part S [N] at modal compression χ_m [m] in series with r0 [m/N] >= 0: linear
  /// S = k χ_m / (1 + k r0); a curve solves S = F_curve(χ_m − r0 S) by Newton from S = F_curve(χ_m) (F_curve is
  /// non-decreasing, so g(S) = S − F_curve(χ_m − r0 S) is increasing and the iteration converges in a few steps).
  double series_spring(double chi_m, double r0) const {
    if (curve == nullptr) return series_stiffness(stiffness, r0) * chi_m;
    double spring = curve->value(chi_m);
    for (int it = 0; it < 8 && r0 > 0.0; ++it) {
      const double e = chi_m - r0 * spring;
      const double g = spring - curve->value(e);
      spring -= g / (1.0 + r0 * curve->slope(e));
    }
    return spring;
  }
  /// dS/dχ_m = k_t / (1 + k_t r0) [N/m] at the pad's own compression e (k_t = tangent_stiffness(e)).
  double series_tangent(double e, double r0) const { return series_stiffness(tangent_stiffness(e), r0); }
  /// The largest tangent stiffness the pad can reach [N/m]: k, or a curve's steepest segment.
  double steepest_stiffness() const;
  /// Strain energy [J] of the pad and its series residual spring at spring part S and modal compression χ_m,
  /// linear pads: S χ_m / 2 (Clapeyron; a curve's share is not a quadratic form and this is approximate).
  static double stored_energy(double spring, double chi_m) { return 0.5 * spring * chi_m; }
  std::vector<std::string> validate() const;
};

/// The pad's spring part, its slope k_s and its damper c_s at modal compression χ_m [m], in series with r0 [m/N]
/// (the equivalent above; a curve's k_s and c_s at its own compression e = χ_m − r0 S). Its complex_stiffness and
/// dissipated_power are the receptance's and the energy balance's.
SeriesPad series_pad(const Railpad& pad, double chi_m, double r0);

}  // namespace trackdyn::contact
