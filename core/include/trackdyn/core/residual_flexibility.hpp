#pragma once
// Static correction for modal truncation (docs/model.md §3 "Modal truncation").
//
// A point force on a Timoshenko rail converges slowly in modes: the omitted modes (omega > omega_max) leave a
// local compliance r = sum_{n: omega_n > omega_max} w_n(x)^2 / omega_n^2 (mass-normalised modes). Away from the
// rail ends this sum is the same as for an infinite beam, where the modes are the two dispersion branches of
// the Timoshenko beam (Graff, Wave Motion in Elastic Solids, 1975, §3.4):
//   K(k) = [[kGA k^2, kGA k], [kGA k, EI k^2 + kGA]],  M = diag(rho A, rho I),
//   r = (1/pi) ∫_0^∞ Σ_b [omega_b(k) > omega_max] W_b(k)^2 / omega_b(k)^2 dk,
// with (W_b, Psi_b) the M-normalised eigenvectors. (Check: summing every branch gives K^{-1}_WW =
// 1/(EI k^4) + 1/(kGA k^2), the static compliance of the beam.) Its range is short (decay length ~ 1/k_max,
// ~0.13 m at 3 kHz for 60E1): it is added in series to each point force (pads and wheels), and the cross terms
// r(d) between each wheel and the pads within residual_kernel's range are included, and the pad-to-pad cross
// terms to first order (Model::pad_pairs, elements/railpads.cpp; r(0.6 m) = 0.013 r(0) at 3 kHz, more at lower cut-offs).
#include <vector>

#include "trackdyn/modes/beam.hpp"

namespace trackdyn::core {

/// r [m/N] for modes above omega_max [rad/s] of an infinite beam of this section and theory.
double residual_flexibility(const modes::BeamSection& section, modes::BeamTheory theory,
                            double omega_max);

/// The residual kernel r(d) = (1/pi) ∫ Σ_b [omega_b > omega_max] W_b^2/omega_b^2 cos(k d) dk [m/N]: the residual
/// displacement at distance d from a unit point force, tabulated at d = j * step for j = 0 .. ceil(d_max/step),
/// and its slope dr/dd in *slope; the integral is cut at k = 5000 rad/m so the kernel is smooth (entry 0 is then
/// slightly below residual_flexibility(), which keeps the full tail for the self terms). Used for the cross terms
/// between a wheel and the pads near it.
std::vector<double> residual_kernel(const modes::BeamSection& section, modes::BeamTheory theory,
                                    double omega_max, double step, double d_max, std::vector<double>* slope);

}  // namespace trackdyn::core
