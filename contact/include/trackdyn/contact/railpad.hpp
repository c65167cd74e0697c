#pragma once
// Railpad between rail and rail seat (SPEC §3 "Railpad"): χ = u_rail − u_seat [m] (z down, so
// χ > 0 compresses the pad), bilateral because the clips hold the rail.
//   linear:    F = k χ + c χ̇
//   nonlinear: F = F_curve(χ) + c χ̇   (pad.curve; then `stiffness` is unused and must be 0)
// In the coupled model the pad's spring sits in series with the rail's residual flexibility r0 (the static
// correction of the omitted rail modes, core/residual_flexibility.hpp): the modal compression χ_m (retained
// rail modes minus seat) splits into the pad's own compression e and r0 S, S = F_s(e), e = χ_m − r0 S.
// This type is the one place that law is written: the right-hand side, the static solver, the stability
// estimate, the receptance and the energy balance all call it.
#include <complex>
#include <string>
#include <vector>

#include "trackdyn/contact/force_curve.hpp"

namespace trackdyn::contact {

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
    if (curve == nullptr) return stiffness / (1.0 + stiffness * r0) * chi_m;
    double spring = curve->value(chi_m);
    for (int it = 0; it < 8 && r0 > 0.0; ++it) {
      const double e = chi_m - r0 * spring;
      const double g = spring - curve->value(e);
      spring -= g / (1.0 + r0 * curve->slope(e));
    }
    return spring;
  }
  /// dS/dχ_m = k_t / (1 + k_t r0) [N/m] at the pad's own compression e (k_t = tangent_stiffness(e)).
  double series_tangent(double e, double r0) const {
    const double kt = tangent_stiffness(e);
    return kt / (1.0 + kt * r0);
  }
  /// The largest tangent stiffness the pad can reach [N/m]: k, or a curve's steepest segment.
  double steepest_stiffness() const;
  /// Complex stiffness at circular frequency ω [rad/s], linearised at series tangent k_e [N/m]
  /// (series_tangent): κ = k_e + iω c.
  std::complex<double> complex_stiffness(double omega, double k_e) const { return {k_e, omega * damping}; }
  /// Strain energy [J] of the pad and its series residual spring at spring part S and modal compression χ_m,
  /// linear pads: S χ_m / 2 (Clapeyron; a curve's share is not a quadratic form and this is approximate).
  static double stored_energy(double spring, double chi_m) { return 0.5 * spring * chi_m; }
  /// Power dissipated by the damper [W] at compression rate χ̇: c χ̇².
  double dissipated_power(double chi_dot) const { return damping * chi_dot * chi_dot; }
  std::vector<std::string> validate() const;
};

}  // namespace trackdyn::contact
