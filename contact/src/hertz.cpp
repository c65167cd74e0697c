#include "trackdyn/contact/hertz.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trackdyn/contact/elliptic.hpp"
#include "trackdyn/core/error.hpp"

#include "number.hpp"

namespace trackdyn::contact {
namespace {

using detail::number;

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxBisections = 200;
// Smallest k' = minor/major searched: a curvature ratio of about 1e17, far beyond any wheel on a rail.
constexpr double kMinAxisRatio = 1e-12;

struct Solution {
  double axis_ratio;       // k' = minor/major semi-axis, in (0, 1]
  CompleteElliptic ell;    // K, E, (K − E)/m at m = 1 − k'²
  double small_curvature;  // the smaller of A, B [1/m]; its direction carries the major axis
  bool major_along_x;      // A <= B: the major axis a lies along x
  double e_star;           // E* [Pa], 1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2 = 2 (1 − ν²)/E (Johnson §4.2)
};

// B/A as a function of k' = b/a for a > b (Johnson 1985, §3.6, the ellipsoidal pressure
// p = p0 sqrt(1 − x²/a² − y²/b²) with A the relative curvature along the major axis a):
//   A = (p0/E*) (b/(e² a²)) (K − E),   B = (p0/E*) (b/(e² a²)) ((a²/b²) E − K),   δ = (p0/E*) b K,
// so B/A = (E/k'² − K)/(K − E) = (K − D)/(k'² D) with D = (K − E)/m, m = e² = 1 − k'²; written with D
// it has no cancellation as k' → 1 and equals 1 there (the sphere).
double curvature_ratio(const CompleteElliptic& c, double axis_ratio) {
  return (c.k - c.k_minus_e_over_m) / (axis_ratio * axis_ratio * c.k_minus_e_over_m);
}

Solution solve(const ElasticMaterial& wheel, const ElasticMaterial& rail, double wheel_radius,
               double wheel_profile_radius, double rail_head_radius) {
  std::vector<std::string> problems;
  auto bad = [&problems](const std::string& what, double got) {
    problems.push_back(what + ", got " + number(got));
  };
  const bool same = wheel.youngs_modulus == rail.youngs_modulus && wheel.poisson == rail.poisson;
  const ElasticMaterial* materials[2] = {&wheel, &rail};
  for (int i = 0; i < (same ? 1 : 2); ++i) {
    const ElasticMaterial& mat = *materials[i];
    const std::string body = same ? "" : i == 0 ? "wheel " : "rail ";
    if (!(mat.youngs_modulus > 0.0) || !std::isfinite(mat.youngs_modulus))
      bad("Hertz constant: " + body + "youngs_modulus: expected > 0 Pa", mat.youngs_modulus);
    if (!(mat.poisson > -1.0 && mat.poisson <= 0.5))
      bad("Hertz constant: " + body + "poisson: expected in (-1, 0.5]", mat.poisson);
  }
  if (!(wheel_radius > 0.0) || !std::isfinite(wheel_radius))
    bad("Hertz constant: wheel radius: expected > 0 m", wheel_radius);
  if (!(rail_head_radius > 0.0) || !std::isfinite(rail_head_radius))
    bad("Hertz constant: rail head radius: expected > 0 m", rail_head_radius);
  if (wheel_profile_radius == 0.0 || std::isnan(wheel_profile_radius))
    bad("Hertz constant: wheel profile radius: expected non-zero (inf = cylindrical)",
        wheel_profile_radius);
  if (problems.empty()) {
    const double b = 0.5 * (1.0 / wheel_profile_radius + 1.0 / rail_head_radius);
    if (!(b > 0.0))
      bad("Hertz constant: concave wheel profile: expected |profile radius| > rail head radius, got "
          "profile radius",
          wheel_profile_radius);
  }
  if (!problems.empty()) {
    std::vector<InputProblem> list;
    for (auto& p : problems) list.push_back(InputProblem{{}, 0, 0, {}, p});
    throw InputError(std::move(list));
  }

  // Relative curvatures with aligned principal planes (Johnson 1985, §4.2; 1/∞ = 0).
  const double curv_a = 0.5 / wheel_radius;
  const double curv_b = 0.5 * (1.0 / wheel_profile_radius + 1.0 / rail_head_radius);
  Solution s;
  s.major_along_x = curv_a <= curv_b;
  s.small_curvature = std::min(curv_a, curv_b);
  // 1/E* = (1 − ν_w²)/E_w + (1 − ν_r²)/E_r, written as a product over a sum (E/(2 (1 − ν²)) for one material)
  const double cw = 1.0 - wheel.poisson * wheel.poisson, cr = 1.0 - rail.poisson * rail.poisson;
  s.e_star = same ? wheel.youngs_modulus / (2.0 * cw)
                  : wheel.youngs_modulus * rail.youngs_modulus / (cw * rail.youngs_modulus + cr * wheel.youngs_modulus);
  const double target = std::max(curv_a, curv_b) / s.small_curvature;  // >= 1

  // B/A decreases monotonically from ∞ (k' → 0) to 1 (k' = 1): bracket, then bisect to rounding.
  double hi = 1.0;  // ratio(hi) <= target
  double lo = 0.5;
  while (curvature_ratio(complete_elliptic_from_complement(lo), lo) < target) {
    hi = lo;
    lo *= 0.5;
    if (lo < kMinAxisRatio) throw InputError("Hertz constant: curvature ratio out of range");
  }
  if (target == 1.0) lo = hi = 1.0;
  for (int i = 0; i < kMaxBisections && hi - lo > 2.0 * std::numeric_limits<double>::epsilon() * hi;
       ++i) {
    const double mid = 0.5 * (lo + hi);
    if (curvature_ratio(complete_elliptic_from_complement(mid), mid) > target)
      lo = mid;
    else
      hi = mid;
  }
  s.axis_ratio = 0.5 * (lo + hi);
  s.ell = complete_elliptic_from_complement(s.axis_ratio);
  return s;
}

// From δ = (p0/E*) b K and the A equation: a² = δ D/(A K); with P = (2/3) π a b p0 this gives
//   P = (2π/3) E* sqrt(D/A) K^{-3/2} δ^{3/2},   A = the smaller relative curvature.
// Sphere check (D = π/4, K = π/2, A = 1/(2R)): C = (4/3) E* sqrt(R) (Johnson §4.2, solids of
// revolution).
double constant_of(const Solution& s) {
  return (2.0 * kPi / 3.0) * s.e_star * std::sqrt(s.ell.k_minus_e_over_m / s.small_curvature) /
         std::pow(s.ell.k, 1.5);
}

}  // namespace

double hertz_constant(double youngs_modulus, double poisson, double wheel_radius,
                      double wheel_profile_radius, double rail_head_radius) {
  const ElasticMaterial steel{youngs_modulus, poisson};
  return constant_of(solve(steel, steel, wheel_radius, wheel_profile_radius, rail_head_radius));
}

double hertz_constant(const ElasticMaterial& wheel, const ElasticMaterial& rail, double wheel_radius,
                      double wheel_profile_radius, double rail_head_radius) {
  return constant_of(solve(wheel, rail, wheel_radius, wheel_profile_radius, rail_head_radius));
}

HertzEllipse hertz_ellipse(double youngs_modulus, double poisson, double wheel_radius,
                           double wheel_profile_radius, double rail_head_radius, double load) {
  if (!(load > 0.0) || !std::isfinite(load))
    throw InputError("Hertz ellipse: load: expected > 0 N, got " + number(load));
  const ElasticMaterial steel{youngs_modulus, poisson};
  const Solution s = solve(steel, steel, wheel_radius, wheel_profile_radius, rail_head_radius);
  HertzEllipse r;
  r.constant = constant_of(s);
  r.compression = std::cbrt((load / r.constant) * (load / r.constant));
  const double major =
      std::sqrt(r.compression * s.ell.k_minus_e_over_m / (s.small_curvature * s.ell.k));
  const double minor = s.axis_ratio * major;
  r.semi_axis_x = s.major_along_x ? major : minor;
  r.semi_axis_y = s.major_along_x ? minor : major;
  r.max_pressure = 3.0 * load / (2.0 * kPi * major * minor);
  r.eccentricity = std::sqrt((1.0 - s.axis_ratio) * (1.0 + s.axis_ratio));
  return r;
}

std::vector<std::string> HertzContact::validate() const {
  if (constant > 0.0 && std::isfinite(constant)) return {};
  return {"contact.constant: expected > 0 N/m^1.5, got " + number(constant)};
}

std::vector<std::string> LinearContact::validate() const {
  if (stiffness > 0.0 && std::isfinite(stiffness)) return {};
  return {"contact.stiffness: expected > 0 N/m, got " + number(stiffness)};
}

SeriesContact WheelRailContact::series(double delta_c, double r) const {
  SeriesContact out;
  if (model == ContactModel::kLinear) {
    const double kc = linear.stiffness;
    out.force = kc * delta_c / (1.0 + kc * r);
    out.delta = out.force / kc;
    return out;
  }
  double d = delta_c;
  if (delta_c > 0.0 && r > 0.0) {  // open: no force, so no deflection of the flexibility
    const double c_h = hertz.constant;
    for (int it = 0; it < 50; ++it) {
      const double s = std::sqrt(d);
      const double h = d + r * c_h * d * s - delta_c;
      const double step = h / (1.0 + 1.5 * r * c_h * s);
      d -= step;
      if (std::abs(step) <= 1e-15 * delta_c) break;
    }
  }
  out.delta = d;
  out.force = hertz.force(d);
  return out;
}

WheelRailContact WheelRailContact::secant_at_load(double load) const {
  WheelRailContact out = *this;
  if (model != ContactModel::kHertz) return out;
  out.model = ContactModel::kLinear;
  out.linear.stiffness = std::cbrt(hertz.constant * hertz.constant * load);
  return out;
}

std::vector<std::string> WheelRailContact::validate() const {
  return model == ContactModel::kHertz ? hertz.validate() : linear.validate();
}

}  // namespace trackdyn::contact
