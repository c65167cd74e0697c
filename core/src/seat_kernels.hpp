#pragma once
// The two products of the rails' seat modes W (n x ns: the rail's n mode values at its ns seats, column-major)
// that every right-hand side computes: the rails at the seats (W^T x for four modal vectors) and the pad forces
// back onto the modal forces (W f for both rails). Each reads W once for all its vectors: W is the largest array
// of one call (245 kB for 252 modes x 121 seats), and Eigen's own GEMM would repack it on every call while its
// matrix-vector product reads it once per vector.
#include <Eigen/Core>

namespace trackdyn::core {

/// out(c, i) = sum_n x_c(n) W(n, i) for the four vectors x_c (each of length n, wherever the layout puts them)
/// and every seat i; out is 4 x ns.
void seat_products(const double* const (&xc)[4], const Eigen::MatrixXd& w, Eigen::MatrixXd& out);

/// out_r(n) -= sum_i W(n, i) f(2 i + r), r = 0, 1: the pad forces f (interleaved per seat and rail, as
/// Workspace::pad_force) onto both rails' modal forces out_0, out_1 (each of length n).
void subtract_seat_forces(const Eigen::MatrixXd& w, const double* f, double* out0, double* out1);

}  // namespace trackdyn::core
