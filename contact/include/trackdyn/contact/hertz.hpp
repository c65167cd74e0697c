#pragma once
// Wheel–rail normal contact laws (docs/model.md §3 "Wheel–rail contact"). δ = compression of the contact
// [m], positive when the bodies overlap; forces positive in compression.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace trackdyn::contact {

/// The Hertz constant C_H [N/m^1.5] in F = C_H δ^{3/2} from exact elliptic Hertz theory (Johnson,
/// Contact Mechanics 1985, §3.6 ellipsoidal pressure and §4.2 solids of general profile). Both
/// bodies have the same E and ν. Axes: x along the rail (rolling direction), y across it. Relative
/// curvatures with aligned principal planes (Johnson §4.2): A = 1/(2 R_w) (the rail is straight
/// along x), B = (1/R_p + 1/R_r)/2. The ellipse's eccentricity is solved from B/A by bisection.
/// Throws trackdyn::InputError when E <= 0, ν outside (−1, 0.5], R_w <= 0, R_r <= 0,
/// R_p == 0 or B <= 0 (a concave wheel profile, R_p < 0, is allowed while |R_p| > R_r).
double hertz_constant(double youngs_modulus,        ///< E [Pa], > 0
                      double poisson,               ///< ν [-], in (−1, 0.5]
                      double wheel_radius,          ///< R_w rolling radius [m], > 0
                      double wheel_profile_radius,  ///< R_p transverse [m]; +inf = cylindrical
                      double rail_head_radius);     ///< R_r transverse [m], > 0

/// Elastic constants of one body.
struct ElasticMaterial {
  double youngs_modulus = 0.0;  ///< E [Pa], > 0
  double poisson = 0.0;         ///< ν [-], in (−1, 0.5]
};
/// The same constant for a wheel and a rail of different materials: 1/E* = (1 − ν_w²)/E_w + (1 − ν_r²)/E_r
/// (Johnson §4.2) in place of 2 (1 − ν²)/E. Throws InputError as hertz_constant (each material checked).
double hertz_constant(const ElasticMaterial& wheel, const ElasticMaterial& rail,
                      double wheel_radius,          ///< R_w rolling radius [m], > 0
                      double wheel_profile_radius,  ///< R_p transverse [m]; +inf = cylindrical
                      double rail_head_radius);     ///< R_r transverse [m], > 0

/// The Hertz contact ellipse under a normal load (same geometry arguments as hertz_constant).
struct HertzEllipse {
  double semi_axis_x;     ///< a [m], along the rail, > 0
  double semi_axis_y;     ///< b [m], across the rail, > 0
  double max_pressure;    ///< p0 [Pa] = 3P/(2π a b), > 0
  double compression;     ///< δ [m] = (P/C_H)^{2/3}, > 0
  double eccentricity;    ///< e [-] = sqrt(1 − (minor/major)²), in [0, 1)
  double constant;        ///< C_H [N/m^1.5], > 0
};
HertzEllipse hertz_ellipse(double youngs_modulus, double poisson, double wheel_radius,
                           double wheel_profile_radius, double rail_head_radius,
                           double load);  ///< P [N], > 0

/// Hertzian (unilateral) contact: F = C_H max(δ, 0)^{3/2}.
struct HertzContact {
  double constant = 0.0;  ///< C_H [N/m^1.5], > 0

  double force(double delta) const {  ///< F [N] at compression δ [m]
    return delta > 0.0 ? constant * delta * std::sqrt(delta) : 0.0;
  }
  double stiffness(double delta) const {  ///< dF/dδ [N/m] = 1.5 C_H δ^{1/2} for δ > 0, else 0
    return delta > 0.0 ? 1.5 * constant * std::sqrt(delta) : 0.0;
  }
  double compression(double force_value) const {  ///< δ [m] = (F/C_H)^{2/3} for F > 0, else 0
    return force_value > 0.0 ? std::cbrt((force_value / constant) * (force_value / constant)) : 0.0;
  }
  std::vector<std::string> validate() const;
};

/// Linear bilateral contact for verification against linear models: F = k δ (also for δ < 0).
struct LinearContact {
  double stiffness = 0.0;  ///< k_c [N/m], > 0

  double force(double delta) const { return stiffness * delta; }  ///< F [N]
  double tangent(double /*delta*/) const { return stiffness; }     ///< dF/dδ [N/m]
  double compression(double force_value) const { return force_value / stiffness; }  ///< δ [m]
  std::vector<std::string> validate() const;
};

enum class ContactModel { kHertz, kLinear };

/// The force and compression of a contact in series with a flexibility r [m/N] (the rail's residual flexibility
/// under the wheel, core/residual_flexibility.hpp): δ + r F(δ) = δ_c, δ_c the compression computed without it.
struct SeriesContact {
  double force = 0.0;  ///< F [N]
  double delta = 0.0;  ///< δ [m], the contact's own compression
};

/// The contact law of one wheel, selected by `model` (the case key `contact.model`, docs/model.md §3 "Wheel–rail contact"). This type is the one place the
/// wheel–rail law is written: the right-hand side, the static solver, the stability estimate and the energy balance
/// call it.
struct WheelRailContact {
  ContactModel model = ContactModel::kHertz;
  HertzContact hertz;    ///< used when model == kHertz
  LinearContact linear;  ///< used when model == kLinear

  double force(double delta) const {  ///< F [N] at compression δ [m]
    return model == ContactModel::kHertz ? hertz.force(delta) : linear.force(delta);
  }
  double stiffness(double delta) const {  ///< dF/dδ [N/m]
    return model == ContactModel::kHertz ? hertz.stiffness(delta) : linear.tangent(delta);
  }
  double compression(double force_value) const {  ///< δ [m] giving F (static initial guesses)
    return model == ContactModel::kHertz ? hertz.compression(force_value)
                                         : linear.compression(force_value);
  }
  /// F and δ at compression δ_c [m] with a flexibility r >= 0 [m/N] in series. Hertz: δ solves
  /// δ + r C δ^{3/2} = δ_c (increasing and convex in δ, so Newton from δ_c converges monotonically from above);
  /// linear: F = k δ_c / (1 + k r).
  SeriesContact series(double delta_c, double r) const;
  /// dF/dδ_c [N/m] of series() at its solution δ (the contact's own compression): k(δ)/(1 + r k(δ)), k = dF/dδ
  /// (0 when open).
  double series_tangent(double delta, double r) const {
    const double k = stiffness(delta);
    return k / (1.0 + r * k);
  }
  /// The tangent stiffness [N/m] at a wheel load F [N] > 0: Hertz 1.5 C^{2/3} F^{1/3}, linear k (stability).
  double stiffness_at_load(double load) const {
    return model == ContactModel::kHertz ? 1.5 * std::cbrt(hertz.constant * hertz.constant * load)
                                         : linear.stiffness;
  }
  /// The same contact with the Hertz law replaced by its secant at load F [N]: k = C^{2/3} F^{1/3} (at
  /// δ = (F/C)^{2/3} both give F). The static solver's cold start uses it (the Hertz tangent is 0 at δ = 0).
  WheelRailContact secant_at_load(double load) const;
  /// Strain energy [J] of the contact at force F and compression δ: Hertz ∫ C δ^{3/2} dδ = (2/5) F δ⁺, linear
  /// F δ / 2.
  double stored_energy(double force_value, double delta) const {
    return model == ContactModel::kHertz ? 0.4 * force_value * std::max(delta, 0.0) : 0.5 * force_value * delta;
  }
  std::vector<std::string> validate() const;
};

}  // namespace trackdyn::contact
