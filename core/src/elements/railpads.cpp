// Railpads between each rail seat and the rail above it (docs/model.md §3 "Railpad"), compression χ = u_rail − u_seat:
// spring and damper in series with the rail's residual flexibility r0, by the low-frequency equivalent S(χ) in
// parallel with c_s (contact::series_pad, railpad.hpp). The pad force pushes the rail up and the sleeper down:
// f_rail −= w(x_i) F, f_sleeper += ψ_seat F.
// Pad-to-pad residual cross terms, first order in r(d) (Model::pad_pairs): pad j's spring force S_j raises the
// rail under pad i by r(d_ij) S_j, so S_i −= k_s,i r(d_ij) S_j, from the uncoupled S (so the linear network stays
// symmetric and its energy is still (1/2) Σ S χ). Workspace::pad_cross holds them; pad_spring and pad_force
// include them. The wheel–rail contact reads the uncoupled parts, pad_spring − pad_cross (wheel_rail.cpp).
#include <cmath>

#include "../builtin_parts.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/rhs.hpp"
#include "../seat_kernels.hpp"
#include "trackdyn/core/tangent.hpp"

namespace trackdyn::core {

namespace {

using Eigen::Map;
using Eigen::MatrixXd;

class Railpads final : public Element {
 public:
  std::string name() const override { return "railpad"; }

  void add_forces(const Model& m, const Scenario&, const State&, double, Workspace& w, State&) const override {
    const int ns = m.num_sleepers();
    const double r0 = m.rail.residual_flexibility;
    for (int i = 0; i < ns; ++i) {
      const contact::Railpad& pad = m.sleepers[i].pad;
      // a linear pad's k_s and c_s do not depend on χ: once per sleeper (series_pad's linear branch)
      contact::SeriesPad linear;
      if (!pad.curve) {
        linear.stiffness = contact::series_stiffness(pad.stiffness, r0);
        linear.damping = contact::series_damping(pad.stiffness, pad.damping, r0);
      }
      for (int r = 0; r < 2; ++r) {
        const int j = 2 * i + r;
        const double chi = w.seat_u[r][i] - w.sleeper_seat_u[j];
        const double chi_dot = w.seat_v[r][i] - w.sleeper_seat_v[j];
        contact::SeriesPad p = linear;
        if (pad.curve) p = contact::series_pad(pad, chi, r0);
        else p.spring = p.stiffness * chi;
        w.pad_spring[j] = p.spring;
        w.pad_force[j] = p.spring + p.damping * chi_dot;
        w.pad_k[j] = p.stiffness;
      }
    }
    w.pad_cross.setZero();
    for (const Model::PadPair& pp : m.pad_pairs) {
      for (int r = 0; r < 2; ++r) {
        const int a = 2 * pp.i + r, b = 2 * pp.j + r;
        w.pad_cross[a] -= w.pad_k[a] * pp.r * w.pad_spring[b];
        w.pad_cross[b] -= w.pad_k[b] * pp.r * w.pad_spring[a];
      }
    }
    w.pad_spring += w.pad_cross;
    w.pad_force += w.pad_cross;
  }

  // After the wheels have added their residual cross-term loads to the pads: the pad forces onto the rails and
  // sleepers, one product per rail and per run of sleepers.
  void project_forces(const Model& m, Workspace& w) const override {
    const StateLayout& L = m.layout;
    // rails: both at once (seat_kernels.hpp)
    subtract_seat_forces(m.rail.seat_modes, w.pad_force.data(), w.force.data() + L.rail_v(0),
                         w.force.data() + L.rail_v(1));
    // sleepers: one product per run of one type
    for (const SleeperRun& run : w.sleeper_runs) {
      const SleeperType& type = m.sleeper_types[run.type];
      Map<MatrixXd> f(w.force.data() + L.sleeper_v() + run.q_offset, type.size(), run.count);
      f.noalias() += type.seat_tr * Map<const MatrixXd>(w.pad_force.data() + 2 * run.first, 2, run.count);
    }
  }

  // dS_i = k_s,i dχ_i − k_s,i r_ij k_s,j dχ_j (k_s = dS/dχ_m, series_pad; a curve's k_s is constant on each
  // segment), the force −d_i S_i on the rail and seat, d = rail − seat: J += −k_s d d^T per pad and
  // + k_s,i k_s,j r_ij (d_i d_j^T + d_j d_i^T) per pair. The wheels add their share of the pad forces (wheel_rail.cpp).
  void add_tangent(const Model& m, const Scenario&, const State&, double, const Workspace& w,
                   Tangent& J) const override {
    for (int i = 0; i < m.num_sleepers(); ++i)
      for (int r = 0; r < 2; ++r) J.add_spring(rail_seat_point(m, i, r), seat_point(m, i, r), w.pad_k[2 * i + r]);
    for (const Model::PadPair& pp : m.pad_pairs)
      for (int r = 0; r < 2; ++r) {
        const double c = w.pad_k[2 * pp.i + r] * w.pad_k[2 * pp.j + r] * pp.r;
        J.add_coupling(rail_seat_point(m, pp.i, r), seat_point(m, pp.i, r), rail_seat_point(m, pp.j, r),
                       seat_point(m, pp.j, r), c);
      }
  }

  // A pad on the sleeper's modal mass at its seat: rho ~ sqrt(k Σ ψ_seat²) with the steepest tangent.
  StiffestRate stiffest_rate(const Model& m, const Scenario&) const override {
    StiffestRate r;
    const double r0 = m.rail.residual_flexibility;
    for (int i = 0; i < m.num_sleepers(); ++i) {
      const SleeperSite& s = m.sleepers[i];
      const SleeperType& t = m.sleeper_types[s.type];
      const double rho = std::sqrt(s.pad.steepest_stiffness() * t.seat.row(0).squaredNorm());
      if (rho > r.rho) r = {rho, "railpad on the sleeper"};
      // The damper alone between the rail seat and the sleeper seat: a real eigenvalue -c_s (1/m_rail + 1/m_seat),
      // 1/m = the modal flexibility sum psi_n^2 at each end (the rail's to its highest retained mode).
      const double flex = m.rail.seat_modes.col(i).squaredNorm() + t.seat.row(0).squaredNorm();
      const double damper = contact::series_damping(s.pad.steepest_stiffness(), s.pad.damping, r0) * flex;
      if (damper > r.rho) r = {damper, "railpad damper between rail and sleeper"};
    }
    return r;
  }

  void add_dynamic_stiffness(const Model& m, double omega, const Linearisation& lin,
                             DynamicStiffness& k) const override {
    for (int i = 0; i < m.num_sleepers(); ++i)
      for (int r = 0; r < 2; ++r)
        k.add_spring(rail_seat_point(m, i, r), seat_point(m, i, r), lin.pads[2 * i + r].complex_stiffness(omega));
    // The pad-to-pad cross terms, S_i −= k_s,i r_ij k_s,j χ_j (and j, i), from the energy
    // (1/2) Σ k_s χ² − Σ_pairs k_s,i k_s,j r_ij χ_i χ_j: K −= k_s,i k_s,j r_ij (d_i d_jᵀ + d_j d_iᵀ), d = rail − seat.
    // Springs only, as in the time domain.
    for (const Model::PadPair& pp : m.pad_pairs)
      for (int r = 0; r < 2; ++r) {
        const double c = lin.pads[2 * pp.i + r].stiffness * lin.pads[2 * pp.j + r].stiffness * pp.r;
        k.add_coupling(rail_seat_point(m, pp.i, r), seat_point(m, pp.i, r), rail_seat_point(m, pp.j, r),
                       seat_point(m, pp.j, r), -c);
      }
  }

  // Linear pads and the residual springs form a linear network driven by the modal compressions χ_m and δ_m:
  // its energy is (1/2) Σ force x imposed displacement (Clapeyron): the pad share S χ_m / 2.
  double stored_energy(const Model& m, const Scenario&, const Workspace& w, const State& x) const override {
    double e = 0.0;
    for (int i = 0; i < m.num_sleepers(); ++i) {
      const SleeperSite& site = m.sleepers[i];
      const SleeperType& type = m.sleeper_types[site.type];
      const auto q = x.segment(m.layout.sleeper_q() + site.q_offset, type.size());
      for (int r = 0; r < 2; ++r)
        e += contact::Railpad::stored_energy(w.pad_spring[2 * i + r], w.seat_u[r][i] - type.seat.row(r).dot(q));
    }
    return e;
  }

  double dissipated_power(const Model& m, const Scenario&, const Workspace& w, const State& x) const override {
    double p = 0.0;
    for (int i = 0; i < m.num_sleepers(); ++i) {
      const SleeperSite& site = m.sleepers[i];
      const SleeperType& type = m.sleeper_types[site.type];
      const auto q = x.segment(m.layout.sleeper_q() + site.q_offset, type.size());
      const auto v = x.segment(m.layout.sleeper_v() + site.q_offset, type.size());
      for (int r = 0; r < 2; ++r) {  // c_s χ̇², c_s at the pad's compression
        const double chi = w.seat_u[r][i] - type.seat.row(r).dot(q);
        p += contact::series_pad(site.pad, chi, m.rail.residual_flexibility)
                 .dissipated_power(w.seat_v[r][i] - type.seat.row(r).dot(v));
      }
    }
    return p;
  }

  bool in_structured_receptance() const override { return true; }

  PartOutputPtr open_output(const Model& m, H5Writer& h5) const override {
    const auto n = static_cast<hsize_t>(m.num_sleepers());  // per sleeper and rail
    return std::make_unique<WorkspaceSeries>(h5, "/rail/pad_force", std::vector<hsize_t>{n, 2}, "N",
                                             Dims{"sleeper", "rail"},
                                             &Workspace::pad_force);
  }

  std::vector<std::string> validate(const Model& m) const override {
    std::vector<std::string> out;
    for (int i = 0; i < m.num_sleepers(); ++i)
      for (const std::string& p : m.sleepers[i].pad.validate())
        out.push_back("sleeper " + std::to_string(i + 1) + ": " + p);
    return out;
  }
};

}  // namespace

std::shared_ptr<const Element> make_railpads() { return std::make_shared<Railpads>(); }

}  // namespace trackdyn::core
