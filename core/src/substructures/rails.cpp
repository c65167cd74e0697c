// The two rails: one free-free Timoshenko beam each, in mass-normalised modes (blocks rail0.q/v, rail1.q/v):
//   q' = v,  v' = f − 2 ζ_n ω_n v − ω_n² q  (SPEC §3 "Modal equations"), f = g∫ρA w_n dx + Σ w_n(x_j) F_j.
#include "../builtin_parts.hpp"

#include <cmath>

#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/tangent.hpp"

namespace trackdyn::core {

namespace {

/// out(c, i) = sum_n x_c(n) w(n, i) for the four vectors x_c (q0, v0, q1, v1, each of length n, wherever the
/// layout puts them) and every column i of w (n x ns): the rail at every seat. Two seats per pass over x, eight
/// 4-wide accumulators (one per seat and column), so each loaded packet of the seat modes and of the state serves
/// several independent sums; Eigen's own GEMM would repack w on every call and its matrix-vector product reads x
/// once per seat.
void seat_products(const double* const (&xc)[4], int n, const Eigen::MatrixXd& w, Eigen::MatrixXd& out) {
  using Eigen::Array4d;
  using Eigen::Map;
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

class Rails final : public Substructure {
 public:
  std::string name() const override { return "rails"; }

  void kinematics(const Model& m, const Scenario& s, const State& x, double, Workspace& w,
                  State& dxdt) const override {
    const StateLayout& L = m.layout;
    const int nr = m.rail.size();
    // u and u' of both rails at seat i are q_r . w(x_i) and v_r . w(x_i): one pass over the contiguous columns of
    // seat_modes for all four (seat_products).
    const double* const blocks[4] = {x.data() + L.rail_q(0), x.data() + L.rail_v(0), x.data() + L.rail_q(1),
                                     x.data() + L.rail_v(1)};
    seat_products(blocks, nr, m.rail.seat_modes, w.seat_uv);
    for (int r = 0; r < 2; ++r) {
      dxdt.segment(L.rail_q(r), nr) = x.segment(L.rail_v(r), nr);
      w.seat_u[r] = w.seat_uv.row(2 * r).transpose();
      w.seat_v[r] = w.seat_uv.row(2 * r + 1).transpose();
      if (s.gravity) w.force.segment(L.rail_v(r), nr) = m.rail.gravity;
      else w.force.segment(L.rail_v(r), nr).setZero();
    }
  }

  void dynamics(const Model& m, const Scenario&, const State& x, Workspace& w, State& dxdt) const override {
    const StateLayout& L = m.layout;
    const int nr = m.rail.size();
    for (int r = 0; r < 2; ++r) {
      const auto q = x.segment(L.rail_q(r), nr);
      const auto v = x.segment(L.rail_v(r), nr);
      dxdt.segment(L.rail_v(r), nr) = w.force.segment(L.rail_v(r), nr) - m.rail.coeff.c.cwiseProduct(v) -
                                      m.rail.coeff.omega2.cwiseProduct(q);
    }
  }

  // d(v')/dq = −diag(ω_n²)
  void add_tangent(const Model& m, const Scenario&, const State&, Tangent& J) const override {
    for (int r = 0; r < 2; ++r)
      for (int n = 0; n < m.rail.size(); ++n)
        J.add(m.layout.rail_v(r) + n, m.layout.rail_q(r) + n, -m.rail.coeff.omega2[n]);
  }

  std::vector<int> dense_blocks(const Model& m) const override { return {m.layout.rail_q(0), m.layout.rail_q(1)}; }

  double energy(const Model& m, const State& x) const override {
    const StateLayout& L = m.layout;
    const int nr = m.rail.size();
    double e = 0.0;
    for (int r = 0; r < 2; ++r) {
      const auto q = x.segment(L.rail_q(r), nr);
      const auto v = x.segment(L.rail_v(r), nr);
      e += 0.5 * v.squaredNorm() + 0.5 * q.dot(m.rail.coeff.omega2.cwiseProduct(q));
    }
    return e;
  }

  double dissipated_power(const Model& m, const State& x) const override {
    double p = 0.0;
    for (int r = 0; r < 2; ++r) {
      const auto v = x.segment(m.layout.rail_v(r), m.rail.size());
      p += v.dot(m.rail.coeff.c.cwiseProduct(v));
    }
    return p;
  }

  void residual_scales(const Model& m, Eigen::VectorXd& scale) const override {
    const double mass = m.rail.mass > 0 ? m.rail.mass : 1.0;
    for (int r = 0; r < 2; ++r) scale.segment(m.layout.rail_q(r), m.rail.size()).setConstant(std::sqrt(mass));
  }

  double weight(const Model& m, const Scenario& s) const override {
    return s.gravity ? 2.0 * m.rail.mass * kGravity : 0.0;
  }

  StiffestRate highest_rate(const Model& m) const override {
    if (m.rail.size() == 0) return {};
    return {std::sqrt(m.rail.coeff.omega2.maxCoeff()), "highest rail mode"};
  }

  void add_dynamic_stiffness(const Model& m, double omega, DynamicStiffness& k) const override {
    for (int r = 0; r < 2; ++r)
      for (int n = 0; n < m.rail.size(); ++n) {
        const int i = k.row(m.layout.rail_q(r) + n);
        k.matrix()(i, i) += std::complex<double>(m.rail.coeff.omega2[n] - omega * omega, omega * m.rail.coeff.c[n]);
      }
  }
};

}  // namespace

std::shared_ptr<const Substructure> make_rails() { return std::make_shared<Rails>(); }

}  // namespace trackdyn::core
