// The sleepers: each a rigid body (bounce, pitch about the track's axis) or a free-free beam in mass-normalised
// modes (blocks sleepers.q/v), q' = v, v' = f − 2 ζ ω v − ω² q with f = weight + ψ_seat^T F_pad − B^T F_bed.
// Consecutive sleepers of one type are one run (Workspace::sleeper_runs): their modal coordinates form one
// n x count matrix and every per-sleeper product is one matrix product for the run.
#include <cmath>

#include "../builtin_parts.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/scratch.hpp"
#include "trackdyn/core/tangent.hpp"

namespace trackdyn::core {

namespace {

using Eigen::Map;
using Eigen::MatrixXd;

/// /sleeper/displacement and /sleeper/acceleration at both rail seats, /sleeper/bending_moment at its three
/// points (the sleeper type's moment rows).
class SleepersOutput final : public PartOutput {
 public:
  SleepersOutput(const Model& m, H5Writer& h5) : h5_(h5) {
    const hsize_t ns = static_cast<hsize_t>(m.num_sleepers());
    displacement_ = h5.create_series("/sleeper/displacement", {ns, 2}, "m", {"sleeper", "rail"});
    acceleration_ = h5.create_series("/sleeper/acceleration", {ns, 2}, "m/s^2", {"sleeper", "rail"});
    // E I psi' (psi: the cross-section's rotation) at the sleeper type's three moment rows (model_builder.cpp)
    h5.define_coordinate("point", std::vector<std::string>{"left_seat", "centre", "right_seat"},
                         "where on the sleeper: under the left rail seat, at the centre, under the right one");
    moment_ = h5.create_series("/sleeper/bending_moment", {ns, 3}, "N m", {"sleeper", "point"});
    h5.set_attribute("/sleeper/bending_moment", "meaning", "E I psi' of a beam sleeper; 0 for a rigid one");
    scratch_fill(buf_, 3 * static_cast<std::size_t>(ns) + 1);
  }
  void record(const Model& m, const Scenario&, double, const State& x, const State& dxdt,
              const Workspace& ws) override {
    const StateLayout& L = m.layout;
    const int ns = m.num_sleepers();
    h5_.append(displacement_, ws.sleeper_seat_u.data());
    for (int i = 0; i < ns; ++i) {
      const SleeperSite& s = m.sleepers[i];
      const SleeperType& ty = m.sleeper_types[s.type];
      const auto a = dxdt.segment(L.sleeper_v() + s.q_offset, ty.size());
      for (int r = 0; r < 2; ++r) buf_[2 * i + r] = ty.seat.row(r).dot(a);
    }
    h5_.append(acceleration_, buf_.data());
    for (int i = 0; i < ns; ++i) {
      const SleeperSite& s = m.sleepers[i];
      const SleeperType& ty = m.sleeper_types[s.type];
      const auto q = x.segment(L.sleeper_q() + s.q_offset, ty.size());
      for (int k = 0; k < 3; ++k) buf_[3 * i + k] = ty.moment.row(k).dot(q);
    }
    h5_.append(moment_, buf_.data());
  }

 private:
  H5Writer& h5_;
  int displacement_ = -1, acceleration_ = -1, moment_ = -1;
  std::vector<double> buf_;
};

class Sleepers final : public Substructure {
 public:
  std::string name() const override { return "sleepers"; }

  void kinematics(const Model& m, const Scenario& s, const State& x, double, Workspace& w,
                  State& dxdt) const override {
    const StateLayout& L = m.layout;
    dxdt.segment(L.sleeper_q(), L.n_sleeper()) = x.segment(L.sleeper_v(), L.n_sleeper());
    // at the rail seats (s = psi_seat q) and bed points (z_s = B q)
    for (const SleeperRun& run : w.sleeper_runs) {
      const SleeperType& type = m.sleeper_types[run.type];
      const int n = type.size();
      const Eigen::Index nb = type.bed.rows();
      const Map<const MatrixXd> q(x.data() + L.sleeper_q() + run.q_offset, n, run.count);
      const Map<const MatrixXd> v(x.data() + L.sleeper_v() + run.q_offset, n, run.count);
      // (Eigen's packed products: measured faster here than coefficient-based lazy products for these shapes.)
      Map<MatrixXd>(w.sleeper_seat_u.data() + 2 * run.first, 2, run.count).noalias() = type.seat * q;
      Map<MatrixXd>(w.sleeper_seat_v.data() + 2 * run.first, 2, run.count).noalias() = type.seat * v;
      Map<MatrixXd>(w.bed_z.data() + run.bed_offset, nb, run.count).noalias() = type.bed * q;
      Map<MatrixXd>(w.bed_zdot.data() + run.bed_offset, nb, run.count).noalias() = type.bed * v;
      Map<MatrixXd> f(w.force.data() + L.sleeper_v() + run.q_offset, n, run.count);
      if (s.gravity) f.colwise() = type.gravity;
      else f.setZero();
    }
  }

  void dynamics(const Model& m, const Scenario&, const State& x, Workspace& w, State& dxdt) const override {
    const StateLayout& L = m.layout;
    for (const SleeperRun& run : w.sleeper_runs) {
      const SleeperType& type = m.sleeper_types[run.type];
      const int n = type.size();
      const Map<const MatrixXd> q(x.data() + L.sleeper_q() + run.q_offset, n, run.count);
      const Map<const MatrixXd> v(x.data() + L.sleeper_v() + run.q_offset, n, run.count);
      const Map<const MatrixXd> f(w.force.data() + L.sleeper_v() + run.q_offset, n, run.count);
      Map<MatrixXd>(dxdt.data() + L.sleeper_v() + run.q_offset, n, run.count).array() =
          f.array() - v.array().colwise() * type.coeff.c.array() - q.array().colwise() * type.coeff.omega2.array();
    }
  }

  // d(v')/dq = −diag(ω_n²) per sleeper
  void add_tangent(const Model& m, const Scenario&, const State&, Tangent& J) const override {
    const StateLayout& L = m.layout;
    for (const SleeperSite& site : m.sleepers) {
      const SleeperType& t = m.sleeper_types[site.type];
      for (int n = 0; n < t.size(); ++n)
        J.add(L.sleeper_v() + site.q_offset + n, L.sleeper_q() + site.q_offset + n, -t.coeff.omega2[n]);
    }
  }

  double energy(const Model& m, const State& x) const override {
    double e = 0.0;
    for (const SleeperSite& site : m.sleepers) {
      const SleeperType& type = m.sleeper_types[site.type];
      const auto q = x.segment(m.layout.sleeper_q() + site.q_offset, type.size());
      const auto v = x.segment(m.layout.sleeper_v() + site.q_offset, type.size());
      e += 0.5 * v.squaredNorm() + 0.5 * q.dot(type.coeff.omega2.cwiseProduct(q));
    }
    return e;
  }

  double dissipated_power(const Model& m, const State& x) const override {
    double p = 0.0;
    for (const SleeperSite& site : m.sleepers) {
      const SleeperType& type = m.sleeper_types[site.type];
      const auto v = x.segment(m.layout.sleeper_v() + site.q_offset, type.size());
      p += v.dot(type.coeff.c.cwiseProduct(v));
    }
    return p;
  }

  void residual_scales(const Model& m, Eigen::VectorXd& scale) const override {
    for (const SleeperSite& site : m.sleepers) {
      const SleeperType& t = m.sleeper_types[site.type];
      scale.segment(m.layout.sleeper_q() + site.q_offset, t.size()).setConstant(std::sqrt(t.mass));
    }
  }

  double weight(const Model& m, const Scenario& s) const override {
    double w = 0.0;
    if (s.gravity)
      for (const SleeperSite& site : m.sleepers) w += m.sleeper_types[site.type].mass * kGravity;
    return w;
  }

  StiffestRate highest_rate(const Model& m) const override {
    StiffestRate r;
    for (const SleeperType& t : m.sleeper_types) {
      const double w = t.size() > 0 ? std::sqrt(t.coeff.omega2.maxCoeff()) : 0.0;
      if (w > r.rho) r = {w, "highest sleeper mode"};
    }
    return r;
  }

  void add_dynamic_stiffness(const Model& m, double omega, DynamicStiffness& k) const override {
    for (const SleeperSite& site : m.sleepers) {
      const SleeperType& t = m.sleeper_types[site.type];
      for (int n = 0; n < t.size(); ++n) {
        const int i = k.row(m.layout.sleeper_q() + site.q_offset + n);
        k.matrix()(i, i) += std::complex<double>(t.coeff.omega2[n] - omega * omega, omega * t.coeff.c[n]);
      }
    }
  }

  PartOutputPtr open_output(const Model& m, H5Writer& h5) const override {
    return std::make_unique<SleepersOutput>(m, h5);
  }
};

}  // namespace

std::shared_ptr<const Substructure> make_sleepers() { return std::make_shared<Sleepers>(); }

}  // namespace trackdyn::core
