#pragma once
// Rail surface irregularities η_rail(x) [m] (docs/case-format.md [[irregularity]]): z down, so η > 0 is a dip.
// The contact compression is δ = z_wheel − u_rail − η_rail − η_wheel (docs/model.md §3).
#include <string>
#include <vector>

namespace trackdyn::contact {

/// η = d (1 − cos(2π (x − x0)/L))/2 for x0 <= x <= x0 + L, else 0 (a smooth dip of depth d).
struct CosineDip {
  double start = 0.0;   ///< x0 [m]
  double length = 0.0;  ///< L [m], > 0
  double depth = 0.0;   ///< d [m], any sign (> 0 dip, < 0 bump)

  double value(double x) const;  ///< η [m]
  double slope(double x) const;  ///< dη/dx [-]
  std::vector<std::string> validate() const;
};

/// A measured profile: points (x_i, η_i) linearly interpolated, 0 outside [x_0, x_n−1].
class MeasuredProfile {
 public:
  /// x_i [m] strictly increasing, at least 2 points; η_i [m]. Throws trackdyn::InputError.
  MeasuredProfile(std::vector<double> x, std::vector<double> eta);

  double value(double x) const;  ///< η [m]
  double slope(double x) const;  ///< dη/dx [-] of the segment holding x; 0 outside the table
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& eta() const { return eta_; }

 private:
  std::vector<double> x_;
  std::vector<double> eta_;
};

/// Reads (x [m], z [m]) from CSV (csv_table.hpp format) and multiplies z by `scale` (+1 for
/// dip data, −1 for height data). Throws trackdyn::InputError with every bad line, non-increasing
/// x (with its line) and fewer than 2 points.
MeasuredProfile load_measured_profile_csv(const std::string& path, double scale = 1.0);

/// The sum of any number of dips and profiles on one rail. Evaluation does not allocate.
class RailIrregularity {
 public:
  void add(const CosineDip& dip) { dips_.push_back(dip); }
  void add(MeasuredProfile profile) { profiles_.push_back(std::move(profile)); }
  bool empty() const { return dips_.empty() && profiles_.empty(); }

  double value(double x) const;  ///< η_rail(x) [m]
  double slope(double x) const;  ///< dη_rail/dx [-]

 private:
  std::vector<CosineDip> dips_;
  std::vector<MeasuredProfile> profiles_;
};

}  // namespace trackdyn::contact
