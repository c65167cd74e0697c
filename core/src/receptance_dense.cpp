// The general assembled receptance (PointReceptance::assembled): the linearised track's dynamic stiffness in its
// modal coordinates Q (every modal displacement block: the rails and the sleepers),
//   K(ω) = Σ substructures diag(ω_n² − ω² + iω c_n) + Σ elements (their complex stiffness between their points),
// and a unit force a_r at x on rail r. The static correction is the structured solve's (receptance.hpp): r0 in series
// with the force and the cross terms to the pads, ρ_jr = r(d_j) a_r, which load pad j's spring as an imposed
// compression (a pad force k_e ρ on its rail and sleeper); back at x, U_r = w(x)·Q_r + a_r r0 − Σ_j r(d_j) S_jr with
// S_jr = k_e (χ_jr + ρ_jr). One dense complex LU of size n_q per frequency: for short tracks, extensions and tests.
#include <Eigen/LU>
#include <cmath>

#include "trackdyn/core/error.hpp"
#include "trackdyn/core/receptance.hpp"
#include "trackdyn/core/units.hpp"

namespace trackdyn::core {

std::complex<double> PointReceptance::assembled(double frequency) const {
  using Complex = std::complex<double>;
  if (!(frequency > 0.0) || !std::isfinite(frequency))
    throw InputError("receptance: frequency " + units::format_number(frequency) + " Hz: expected > 0");
  const double w = 2.0 * M_PI * frequency;
  const Model& m = m_;
  DynamicStiffness k(m.layout);
  for (const auto& sub : m.substructures) sub->add_dynamic_stiffness(m, w, k);
  for (const auto& el : m.elements) el->add_dynamic_stiffness(m, w, lin_, k);

  // the force a_r at x, and the pads' springs loaded by the residual deflection rho_jr = r(d_j) a_r
  Eigen::VectorXcd load = Eigen::VectorXcd::Zero(k.size());
  ModalPoint px[2];
  for (int r = 0; r < 2; ++r) {
    px[r] = rail_point(m, r, x_);
    k.add_force(px[r], a_[r], load);
  }
  for (int j = 0; j < m.num_sleepers(); ++j)
    for (int r = 0; r < 2; ++r) {
      const double rho = cross_[j] * a_[r];
      if (rho == 0.0) continue;
      const double f = lin_.pads[static_cast<std::size_t>(2 * j + r)].stiffness * rho;  // pushes rail up, seat down
      k.add_force(rail_seat_point(m, j, r), -f, load);
      k.add_force(seat_point(m, j, r), f, load);
    }
  const Eigen::VectorXcd q = k.matrix().partialPivLu().solve(load);

  Complex num = 0.0;
  double den = 0.0;
  for (int r = 0; r < 2; ++r) {
    if (a_[r] == 0.0) continue;
    Complex u = k.dot(px[r], q) + a_[r] * r0_;
    for (int j = 0; j < m.num_sleepers(); ++j) {
      if (cross_[j] == 0.0) continue;
      const Complex chi = k.dot(rail_seat_point(m, j, r), q) - k.dot(seat_point(m, j, r), q);
      u -= cross_[j] * lin_.pads[static_cast<std::size_t>(2 * j + r)].stiffness * (chi + cross_[j] * a_[r]);
    }
    num += a_[r] * u;
    den += a_[r] * a_[r];
  }
  return num / den;
}

}  // namespace trackdyn::core
