#pragma once
// A nonlinear spring characteristic F(x) given as points (docs/model.md §3 "Railpad", pad.curve): piecewise
// linear through the points, extrapolated beyond them with the end segments' slopes.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "trackdyn/core/error.hpp"

namespace trackdyn::contact {

/// |F(0)| allowed relative to the largest |F_i|: CSV tables written with 6–7 significant digits
/// place the curve's zero within about 1e-7 of the force range.
inline constexpr double kForceCurveZeroTolerance = 1e-6;

/// Every problem of a curve: fewer than 2 points, sizes differ, x not strictly increasing, F
/// decreasing anywhere or constant overall, F(0) farther from 0 than kForceCurveZeroTolerance.
/// `file` and `lines` (1-based, one per point; may be empty) locate the problems.
std::vector<InputProblem> force_curve_problems(const std::vector<double>& x,
                                               const std::vector<double>& force,
                                               const std::string& file = {},
                                               const std::vector<int>& lines = {});

class ForceCurve {
 public:
  /// Points (x_i [m] strictly increasing, F_i [N] non-decreasing, F(0) = 0); throws
  /// trackdyn::InputError with every problem of force_curve_problems().
  ForceCurve(std::vector<double> x, std::vector<double> force);

  double value(double x) const {  ///< F(x) [N]; linear extrapolation beyond the ends
    const std::size_t i = segment(x);
    return force_[i] + slope_[i] * (x - x_[i]);
  }
  /// dF/dx [N/m]: the slope of the segment holding x (at a break point, the segment to its right;
  /// at and beyond the last point, the last segment).
  double slope(double x) const { return slope_[segment(x)]; }

  const std::vector<double>& x() const { return x_; }          ///< break points [m]
  const std::vector<double>& force() const { return force_; }  ///< forces at them [N]

 private:
  std::size_t segment(double x) const {  // i with x_i <= x < x_{i+1}, clamped to [0, n − 2]
    const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
    return static_cast<std::size_t>(it - x_.begin()) - 1;
  }

  std::vector<double> x_;
  std::vector<double> force_;
  std::vector<double> slope_;  // slope_[i] of segment [x_i, x_{i+1}]
};

/// Reads a curve from CSV (x [m], F [N]; see csv_table.hpp for the format). Throws
/// trackdyn::InputError listing every bad line and every violated curve condition as
/// "path:line:1: ...".
ForceCurve load_force_curve_csv(const std::string& path);

}  // namespace trackdyn::contact
