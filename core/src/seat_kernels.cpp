#include "seat_kernels.hpp"

namespace trackdyn::core {

using Eigen::Array4d;
using Eigen::Map;

// Two seats per pass over x, eight 4-wide accumulators (one per seat and vector), so each loaded packet of W and
// of x serves several independent sums.
void seat_products(const double* const (&xc)[4], const Eigen::MatrixXd& w, Eigen::MatrixXd& out) {
  const int n = static_cast<int>(w.rows());
  const int ns = static_cast<int>(w.cols());
  const int n4 = n / 4 * 4;
  int i = 0;
  for (; i + 1 < ns; i += 2) {
    const double* wa = w.col(i).data();
    const double* wb = w.col(i + 1).data();
    Array4d a[4], b[4];
    for (int c = 0; c < 4; ++c) {
      a[c].setZero();
      b[c].setZero();
    }
    for (int k = 0; k < n4; k += 4) {
      const Array4d pa = Map<const Array4d>(wa + k);
      const Array4d pb = Map<const Array4d>(wb + k);
      for (int c = 0; c < 4; ++c) {
        const Array4d pc = Map<const Array4d>(xc[c] + k);
        a[c] += pa * pc;
        b[c] += pb * pc;
      }
    }
    for (int c = 0; c < 4; ++c) {
      double sa = a[c].sum(), sb = b[c].sum();
      for (int k = n4; k < n; ++k) {
        sa += wa[k] * xc[c][k];
        sb += wb[k] * xc[c][k];
      }
      out(c, i) = sa;
      out(c, i + 1) = sb;
    }
  }
  if (i < ns)
    for (int c = 0; c < 4; ++c) out(c, i) = Map<const Eigen::VectorXd>(xc[c], n).dot(w.col(i));
}

// A block of 16 modes of both outputs stays in eight 4-wide accumulators while the seats are summed (the inner
// loop walks along a row block of W: one packet load of W per 2 multiply-adds); each seat's two forces are
// broadcast once per block.
void subtract_seat_forces(const Eigen::MatrixXd& w, const double* f, double* out0, double* out1) {
  const int n = static_cast<int>(w.rows());
  const int ns = static_cast<int>(w.cols());
  const double* wd = w.data();
  constexpr int kBlock = 16;
  int k0 = 0;
  for (; k0 + kBlock <= n; k0 += kBlock) {
    Array4d s0[4], s1[4];
    for (int b = 0; b < 4; ++b) {
      s0[b].setZero();
      s1[b].setZero();
    }
    for (int i = 0; i < ns; ++i) {
      const double* col = wd + static_cast<Eigen::Index>(i) * n + k0;
      const double f0 = f[2 * i], f1 = f[2 * i + 1];
      for (int b = 0; b < 4; ++b) {
        const Array4d p = Map<const Array4d>(col + 4 * b);
        s0[b] += p * f0;
        s1[b] += p * f1;
      }
    }
    for (int b = 0; b < 4; ++b) {
      Map<Array4d>(out0 + k0 + 4 * b) -= s0[b];
      Map<Array4d>(out1 + k0 + 4 * b) -= s1[b];
    }
  }
  for (int k = k0; k < n; ++k) {  // the last modes, fewer than a block
    double s0 = 0.0, s1 = 0.0;
    for (int i = 0; i < ns; ++i) {
      const double p = wd[static_cast<Eigen::Index>(i) * n + k];
      s0 += p * f[2 * i];
      s1 += p * f[2 * i + 1];
    }
    out0[k] -= s0;
    out1[k] -= s1;
  }
}

}  // namespace trackdyn::core
