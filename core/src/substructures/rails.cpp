// The two rails: one free-free Timoshenko beam each, in mass-normalised modes (blocks left_rail.q/v, right_rail.q/v):
//   q' = v,  v' = f − 2 ζ_n ω_n v − ω_n² q  (docs/model.md §3 "Modal equations"), f = g∫ρA w_n dx + Σ w_n(x_j) F_j.
#include "../builtin_parts.hpp"

#include <cmath>

#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/scratch.hpp"
#include "../seat_kernels.hpp"
#include "trackdyn/core/tangent.hpp"

namespace trackdyn::core {

namespace {

/// /rail/displacement_under_wheel and /rail/bending_moment_under_wheel (M = EI w'' . q at each wheel) per wheelset
/// and rail, /rail/seat_displacement per sleeper and rail.
class RailsOutput final : public PartOutput {
 public:
  RailsOutput(const Model& m, H5Writer& h5) : h5_(h5) {
    const hsize_t nw = static_cast<hsize_t>(m.num_wheelsets());
    const hsize_t ns = static_cast<hsize_t>(m.num_sleepers());
    if (nw > 0) {  // (the track alone has no wheels)
      under_wheel_ = h5.create_series("/rail/displacement_under_wheel", {nw, 2}, "m", {"wheelset", "rail"});
      moment_ = h5.create_series("/rail/bending_moment_under_wheel", {nw, 2}, "N m", {"wheelset", "rail"});
    }
    seat_ = h5.create_series("/rail/seat_displacement", {ns, 2}, "m", {"sleeper", "rail"});
    scratch_fill(buf_, std::max<std::size_t>(2 * ns, 2 * nw) + 1);
    scratch_fill(d2w_, m.rail.size());
  }
  void record(const Model& m, const Scenario&, double, const State& x, const State&, const Workspace& ws) override {
    const StateLayout& L = m.layout;
    if (under_wheel_ >= 0) {
      h5_.append(under_wheel_, ws.rail_u_wheel.data());
      for (int k = 0; k < m.num_wheelsets(); ++k) {
        m.rail.beam->evaluate(ws.wheel_x[k], nullptr, nullptr, nullptr, d2w_.data());
        for (int r = 0; r < 2; ++r)
          buf_[2 * k + r] = m.rail.bending_stiffness * d2w_.dot(x.segment(L.rail_q(r), m.rail.size()));
      }
      h5_.append(moment_, buf_.data());
    }
    for (int i = 0; i < m.num_sleepers(); ++i)
      for (int r = 0; r < 2; ++r) buf_[2 * i + r] = ws.seat_u[r][i];
    h5_.append(seat_, buf_.data());
  }

 private:
  H5Writer& h5_;
  int under_wheel_ = -1, moment_ = -1, seat_ = -1;
  std::vector<double> buf_;
  Eigen::VectorXd d2w_;  ///< the modes' bending term at a wheel (ModeTable::evaluate's fourth output)
};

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
    seat_products(blocks, m.rail.seat_modes, w.seat_uv);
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

  PartOutputPtr open_output(const Model& m, H5Writer& h5) const override {
    return std::make_unique<RailsOutput>(m, h5);
  }
};

}  // namespace

std::shared_ptr<const Substructure> make_rails() { return std::make_shared<Rails>(); }

}  // namespace trackdyn::core
