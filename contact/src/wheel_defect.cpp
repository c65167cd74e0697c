#include "trackdyn/contact/wheel_defect.hpp"

#include <algorithm>
#include <cmath>

#include "number.hpp"
#include "table_checks.hpp"
#include "trackdyn/contact/csv_table.hpp"
#include "trackdyn/core/error.hpp"

namespace trackdyn::contact {
namespace {

using detail::number;
constexpr double kTwoPi = 6.28318530717958647692;

double wrap(double theta) {  // into [0, 2π)
  const double phi = theta - kTwoPi * std::floor(theta / kTwoPi);
  return phi < kTwoPi ? phi : 0.0;
}

std::vector<InputProblem> profile_problems(const std::vector<double>& angle, std::size_t n_depth,
                                           const std::string& file, const std::vector<int>& lines) {
  std::vector<InputProblem> problems = detail::increasing_table_problems(
      angle, n_depth, file, lines, "wheel profile", "angle", "expected as many depths as angles");
  auto add = [&](std::size_t i, const std::string& message) {
    const int line = i < lines.size() ? lines[i] : 0;
    problems.push_back(InputProblem{file, line, line > 0 ? 1 : 0, {}, message});
  };
  if (problems.empty() && !(angle.back() - angle.front() < kTwoPi))
    add(angle.size() - 1, "wheel profile: expected angles spanning less than 2 pi rad, got " +
                              number(angle.back() - angle.front()));
  return problems;
}

}  // namespace

double chord_depth(double length, double radius) {
  // R − sqrt(R² − l²/4) = (l²/4) / (R + sqrt(R² − l²/4)), without cancellation for l << R.
  const double q = 0.25 * length * length;
  return q / (radius + std::sqrt(radius * radius - q));
}

double WheelFlat::value(double theta) const {
  const double phi = wrap(theta);
  if (rounded) {
    const double s = radius * phi;  // arc length from the flat's start
    if (s > length) return 0.0;
    return 0.5 * depth * (1.0 - std::cos(kTwoPi * s / length));
  }
  const double alpha = std::asin(0.5 * length / radius);
  if (phi > 2.0 * alpha) return 0.0;
  const double psi = phi - alpha;
  // 1 − cos α/cos ψ = (cos ψ − cos α)/cos ψ = 2 sin((α+ψ)/2) sin((α−ψ)/2)/cos ψ, and
  // 1 − cos α = 2 sin²(α/2): both without cancellation for small angles.
  const double shape = std::sin(0.5 * (alpha + psi)) * std::sin(0.5 * (alpha - psi)) / std::cos(psi);
  const double half = std::sin(0.5 * alpha);
  return depth * shape / (half * half);
}

double WheelFlat::derivative(double theta) const {
  const double phi = wrap(theta);
  if (rounded) {
    const double s = radius * phi;
    if (s > length) return 0.0;
    // dη/dθ = R dη/ds = R d (π/l) sin(2π s/l)
    return radius * depth * (0.5 * kTwoPi / length) * std::sin(kTwoPi * s / length);
  }
  const double alpha = std::asin(0.5 * length / radius);
  if (phi > 2.0 * alpha) return 0.0;
  const double psi = phi - alpha;
  // d/dψ [d (1 − cos α/cos ψ)/(1 − cos α)] = −d cos α sin ψ / (cos² ψ (1 − cos α))
  const double c = std::cos(psi);
  const double half = std::sin(0.5 * alpha);
  return -depth * std::cos(alpha) * std::sin(psi) / (c * c * 2.0 * half * half);
}

std::vector<std::string> WheelFlat::validate() const {
  std::vector<std::string> problems;
  if (!(radius > 0.0) || !std::isfinite(radius))
    problems.push_back("wheel_defect: wheel radius: expected > 0 m, got " + number(radius));
  if (!(depth > 0.0) || !std::isfinite(depth))
    problems.push_back("wheel_defect.depth: expected > 0 m, got " + number(depth));
  // A sharp flat is a chord of the wheel's circle (half angle asin(l / 2R)): l < 2R. A rounded flat's length is
  // an arc of the rolling circle: l < 2 pi R. Its depth cannot exceed the wheel's radius.
  const double max_length = rounded ? kTwoPi * radius : 2.0 * radius;
  if (!(length > 0.0) || !(length < max_length))
    problems.push_back("wheel_defect.length: expected in (0, " + number(max_length) + ") m (" +
                       (rounded ? "the circumference 2 pi R" : "the diameter 2 R, a sharp flat is a chord") +
                       " of a wheel of radius R = " + number(radius) + " m), got " + number(length) + " m");
  if (std::isfinite(depth) && depth >= radius)
    problems.push_back("wheel_defect.depth: expected < the wheel radius " + number(radius) + " m, got " +
                       number(depth) + " m");
  return problems;
}

WheelProfile::WheelProfile(std::vector<double> angle, std::vector<double> depth)
    : angle_(std::move(angle)), depth_(std::move(depth)) {
  auto problems = profile_problems(angle_, depth_.size(), {}, {});
  if (!problems.empty()) throw InputError(std::move(problems));
}

// The segment [t0, t1] holding φ mapped into [θ_0, θ_0 + 2π); the last segment closes the period.
std::size_t WheelProfile::segment(double theta, double& t0, double& t1, double& e0,
                                  double& e1) const {
  const double phi = angle_.front() + wrap(theta - angle_.front());
  const auto it = std::upper_bound(angle_.begin(), angle_.end(), phi);
  // angle_[i] <= φ. φ below the first angle (a rounding of front + wrap, or a NaN angle) takes the first segment
  // rather than index -1.
  const std::size_t i = it == angle_.begin() ? 0 : static_cast<std::size_t>(it - angle_.begin()) - 1;
  t0 = angle_[i];
  e0 = depth_[i];
  if (i + 1 < angle_.size()) {
    t1 = angle_[i + 1];
    e1 = depth_[i + 1];
  } else {
    t1 = angle_.front() + kTwoPi;
    e1 = depth_.front();
  }
  return i;
}

double WheelProfile::value(double theta) const {
  double t0, t1, e0, e1;
  segment(theta, t0, t1, e0, e1);
  const double phi = angle_.front() + wrap(theta - angle_.front());
  return e0 + (e1 - e0) / (t1 - t0) * (phi - t0);
}

double WheelProfile::derivative(double theta) const {
  double t0, t1, e0, e1;
  segment(theta, t0, t1, e0, e1);
  return (e1 - e0) / (t1 - t0);
}

WheelProfile load_wheel_profile_csv(const std::string& path) {
  CsvColumns table = read_two_column_csv(path, "angle [rad], depth [m]");
  auto problems = profile_problems(table.first, table.second.size(), path, table.lines);
  if (!problems.empty()) throw InputError(std::move(problems));
  return WheelProfile(std::move(table.first), std::move(table.second));
}

double WheelDefects::value(double theta) const {
  double eta = 0.0;
  for (const auto& f : flats_) eta += f.value(theta);
  for (const auto& p : profiles_) eta += p.value(theta);
  return eta;
}

double WheelDefects::derivative(double theta) const {
  double s = 0.0;
  for (const auto& f : flats_) s += f.derivative(theta);
  for (const auto& p : profiles_) s += p.derivative(theta);
  return s;
}

}  // namespace trackdyn::contact
