#pragma once
// Dense output of a one-step method that knows the state and its derivative at both ends of each step.
#include <Eigen/Core>

namespace trackdyn::core {

/// The cubic Hermite interpolant on [t0, t0 + h] through values x0, x1 and derivatives f0, f1 at the ends,
/// at t0 + s h (s in [0, 1]): out = h00 x0 + h h10 f0 + h01 x1 + h h11 f1 with h00 = (1 + 2s)(1 - s)^2,
/// h10 = s (1 - s)^2, h01 = s^2 (3 - 2s), h11 = s^2 (s - 1). It is exact for cubics; on rk4's states and
/// derivatives its error is O(h^4), the order of the steps themselves (Hairer, Nørsett & Wanner, Solving ODEs I,
/// §II.6). out may not alias the inputs.
inline void hermite_interpolate(const Eigen::VectorXd& x0, const Eigen::VectorXd& f0, const Eigen::VectorXd& x1,
                                const Eigen::VectorXd& f1, double h, double s, Eigen::VectorXd& out) {
  const double r = 1.0 - s;
  const double h00 = (1.0 + 2.0 * s) * r * r, h10 = s * r * r, h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
  out = h00 * x0 + (h * h10) * f0 + h01 * x1 + (h * h11) * f1;
}

}  // namespace trackdyn::core
