#pragma once
// The linearised track's point receptance in the frequency domain (docs/cli.md `trackdyn receptance`, issue 3): the
// same modal model as the time-domain solver (rhs.cpp), without the vehicle, linearised at the state under the
// track's own weight, and a unit harmonic force F e^{iωt} at x on one rail or on both rails in phase.
//
// Dynamic stiffness in modal coordinates (Nielsen & Igeland, J. Sound Vib. 187 (1995), eqs. 2–6, taken to the
// frequency domain with q(t) = Q e^{iωt}):
//   rail r:    (ω_n² − ω² + iω 2ζ_nω_n) Q_rn = a_r w_n(x) − Σ_j w_n(x_j) F_jr
//   sleeper j: (ω_m² − ω² + iω 2ζ_mω_m) Q_jm = Σ_r ψ_m(seat r) F_jr − Σ_b B_bm K_b Z_b
//   pad j, r:  F_jr = κ (u_jr − s_jr) + k_e ρ_jr,  κ = k_e + iω c_e,  k_e = k_p / (1 + k_p r0),
//              c_e = c_p / (1 + k_p r0)² (the pad in series with r0, contact/railpad.hpp)
//   bed point: K_b = k_b + iω c_b, or with a USP the series K_u K_b / (K_u + K_b), K_u = k_u + iω c_u (the
//              massless interface node eliminated exactly); 0 for a point whose ballast is open.
// Static correction (residual flexibility of the omitted rail modes, residual_flexibility.hpp), as rhs.cpp does it
// for a wheel: r0 in series with every pad (k_e above); at the excitation point r0 in series with the force, and
// the cross terms r(d_j) to the pads within the kernel's range: the residual deflection r(d_j) F at pad j
// (ρ_jr = r(d_j) a_r) and, back at x, u_r = w(x)·Q_r + a_r r0 − Σ_j r(d_j) S_jr with S_jr = k_e (u_jr − s_jr + ρ_jr)
// the pad's spring part. The pad-to-pad cross terms of the time domain (pad l's spring force raises the rail
// under pad j by r(d_jl) S_l) add −Σ_l r(d_jl) k_e,l (u_lr − s_lr) to ρ_jr; they are iterated to convergence.
//
// Solution per frequency without forming the coupled modal matrix: each sleeper is condensed onto its two rail
// seats (F_j = Z_j u_j + Y_j ρ_j, 2 x 2), and the rails' modal dynamic flexibility between seats
// G = Φ D⁻¹ Φᵀ (ns x ns, the same for both rails) turns the rail equations into (I + Ĝ Z) u = a g − Ĝ Y ρ for the
// 2 ns rail-seat displacements (the Woodbury identity). Cost per frequency: O(ns² n_r + ns³).
//
// Any element other than the built-in pads, support stacks and contacts (Element::in_structured_receptance) makes
// the receptance use the general assembled solve instead (PointReceptance::assembled, receptance_dense.cpp): every
// substructure's and element's complex stiffness in the modal coordinates, one dense solve per frequency.
//
// Linearisation (docs/model.md §3 "Support stack"): a tensionless ballast under compression and a bilateral one are
// linear; a bed point whose ballast is open in the self-weight state (a void: gap above the sleeper's sag) has no
// ballast stiffness. The self-weight state is solved (static_solver.hpp, the track alone) only when it matters: a
// gap > 0 or a nonlinear pad curve, with gravity on; otherwise a point with gap 0 counts as closed and one with a
// gap as open. A nonlinear pad is linearised at its self-weight compression (tangent stiffness).
#include <complex>
#include <vector>

#include "trackdyn/core/element.hpp"
#include "trackdyn/core/model.hpp"
#include "trackdyn/core/scenario.hpp"

namespace trackdyn::core {

/// The excitation: both rails in phase (the default), or one rail alone.
inline constexpr int kBothRails = -1;

/// The linearised track and a point receptance H(f) = u(x) / F [m/N] at one position.
class PointReceptance {
 public:
  /// x [m] in [0, rail length]; rail kBothRails (unit force on each rail, H = mean of the two rails'
  /// displacement per unit force on one) or 0 / 1 (force and displacement on that rail). Throws InputError for
  /// an x outside the rail or a rail index other than -1, 0, 1; NumericalError when the self-weight state fails.
  /// use_symmetry = false always solves the coupled 2 ns system (for tests of the symmetric split).
  PointReceptance(const Model& m, const Scenario& scenario, double x, int rail = kBothRails,
                  bool use_symmetry = true);

  /// H at frequency f [Hz], > 0 (the rigid rail modes make f = 0 singular) [m/N].
  std::complex<double> operator()(double frequency) const;
  /// H at frequency f [Hz] by the general assembled solve (receptance_dense.cpp): every substructure's and
  /// element's dynamic stiffness in the track's modal coordinates, one dense complex solve. operator() uses it when
  /// the model holds an element the structured solve does not know (Element::in_structured_receptance); a test
  /// compares the two on the built-in elements.
  std::complex<double> assembled(double frequency) const;
  /// H at every frequency of f [Hz].
  std::vector<std::complex<double>> sweep(const std::vector<double>& frequency) const;

  double x() const { return x_; }              ///< excitation point [m]
  int rail() const { return rail_; }           ///< kBothRails, 0 or 1
  int open_bed_points() const { return open_; }  ///< bed points without ballast stiffness (voids)
  bool static_state_solved() const { return solved_static_; }  ///< the self-weight state was solved

 private:
  struct Sleeper {
    int type = 0;
    contact::SeriesPad pad[2];  ///< pad at seat 0 / 1 in series with r0: k_s > 0, c_s >= 0 (contact/railpad.hpp)
    /// Closed bed points grouped by equal support parameters: one point's stack and Σ B_bᵀ B_b of the group.
    std::vector<contact::SupportPoint> group_point;
    std::vector<Eigen::MatrixXd> group_bed;
  };
  const Model& m_;
  Linearisation lin_;          ///< the self-weight state's closed bed points and pad tangents
  bool structured_ = true;     ///< every element is one the structured solve knows
  double x_ = 0;
  int rail_ = kBothRails;
  double a_[2] = {1.0, 1.0};   ///< force amplitude on each rail [-]
  Eigen::VectorXd wx_;         ///< rail modes at x [1/sqrt(kg)]
  Eigen::VectorXd cross_;      ///< r(x_j − x) per sleeper [m/N]
  double r0_ = 0;          ///< r0 at x [m/N]
  std::vector<Sleeper> sleepers_;
  int open_ = 0;
  bool solved_static_ = false;
  bool use_symmetry_ = true;
};

/// Bed points whose ballast carries load in the track's self-weight state, per sleeper and bed point (see the
/// header comment for when the state is solved); *solved tells whether it was. When pads is given it receives
/// each rail seat's pad law in series with r0 (2 i + r) in that state (contact::series_pad).
std::vector<std::vector<bool>> self_weight_contact(const Model& m, const Scenario& scenario, bool* solved = nullptr,
                                                   std::vector<contact::SeriesPad>* pads = nullptr);

}  // namespace trackdyn::core
