#pragma once
// Wheel out-of-roundness η_wheel(θ) [m] (docs/case-format.md [[wheel_defect]]), positive = material removed,
// θ [rad] the angular coordinate of the wheel's material point at the contact, θ = (x − x0)/R + θ0.
// Every shape is 2π-periodic in θ. δ = z_wheel − u_rail − η_rail − η_wheel (docs/model.md §3).
#include <cstddef>
#include <string>
#include <vector>

namespace trackdyn::contact {

/// θ = (x − x0)/R + θ0 [rad] for a wheel of rolling radius R [m] > 0 at position x [m].
inline double wheel_angle(double x, double x0, double radius, double angle0) {
  return (x - x0) / radius + angle0;
}

/// Depth [m] below the circle of a straight chord of length l on a wheel of radius R (the sagitta),
/// R − sqrt(R² − l²/4) ≈ l²/(8R), for 0 < l <= 2R.
double chord_depth(double length, double radius);

/// A wheel flat spanning θ ∈ [0, Θ] (mod 2π) from θ = 0, where it starts at the contact point.
///  rounded: η = d (1 − cos(2π s/l))/2, s = R θ ∈ [0, l] the arc length; Θ = l/R (the "haversine"
///    rounded flat, Nielsen & Igeland 1995; Dong, Sankar & Dukkipati 1994).
///  sharp (newly formed): the shape of a straight chord of length l, η ∝ 1 − cos α / cos ψ with
///    α = asin(l/(2R)) the half angle, ψ = θ − α ∈ [−α, α], Θ = 2α, scaled so that its peak is the
///    input depth d. Geometrically a chord's depth is chord_depth(l, R) ≈ l²/(8R) (not l²/(16R));
///    the input d is kept so that the case decides, and with d = chord_depth(l, R) this is the
///    exact chord. The shape has slope kinks at its ends, as a real new flat does.
struct WheelFlat {
  double length = 0.0;   ///< l [m]: arc length (rounded) or chord (sharp), > 0, < 2R (sharp), < 2πR
  double depth = 0.0;    ///< d [m], > 0
  bool rounded = true;   ///< true: rounded (haversine) flat; false: sharp chord
  double radius = 0.0;   ///< R [m] wheel rolling radius, > 0

  double value(double theta) const;       ///< η [m]
  double derivative(double theta) const;  ///< dη/dθ [m/rad]
  std::vector<std::string> validate() const;
};

/// A measured out-of-roundness: points (θ_i [rad], η_i [m]), θ strictly increasing over less than
/// one revolution (θ_last − θ_0 < 2π), linearly interpolated, closing periodically from the last
/// point to the first + 2π.
class WheelProfile {
 public:
  /// Throws trackdyn::InputError (fewer than 2 points, θ not increasing, span >= 2π).
  WheelProfile(std::vector<double> angle, std::vector<double> depth);
  double value(double theta) const;       ///< η [m]
  double derivative(double theta) const;  ///< dη/dθ [m/rad] of the segment holding θ
  const std::vector<double>& angle() const { return angle_; }  ///< θ_i [rad]

 private:
  std::size_t segment(double theta, double& t0, double& t1, double& e0, double& e1) const;
  std::vector<double> angle_;
  std::vector<double> depth_;
};

/// Reads (angle [rad], depth [m]) from CSV (csv_table.hpp format); throws trackdyn::InputError
/// with every bad line.
WheelProfile load_wheel_profile_csv(const std::string& path);

/// The sum of any number of flats and profiles on one wheel. Evaluation does not allocate.
class WheelDefects {
 public:
  void add(const WheelFlat& flat) { flats_.push_back(flat); }
  void add(WheelProfile profile) { profiles_.push_back(std::move(profile)); }
  bool empty() const { return flats_.empty() && profiles_.empty(); }
  double value(double theta) const;       ///< η_wheel [m]
  double derivative(double theta) const;  ///< dη_wheel/dθ [m/rad]

 private:
  std::vector<WheelFlat> flats_;
  std::vector<WheelProfile> profiles_;
};

}  // namespace trackdyn::contact
