#include "trackdyn/core/rhs.hpp"

#include <algorithm>
#include <cmath>

#include "trackdyn/core/scratch.hpp"

namespace trackdyn::core {

namespace {

/// Hertz contact in series with the rail's residual flexibility r (static correction): the
/// compression δ solves δ + r C δ^{3/2} = δ_m, δ_m the compression computed with the retained modes
/// alone. h(δ) is increasing and convex, so Newton from δ_m converges monotonically from above.
double series_hertz_compression(double delta_m, double c_h, double r) {
  if (delta_m <= 0.0) return delta_m;  // open: no force, so no residual deflection
  if (r <= 0.0) return delta_m;
  double d = delta_m;
  for (int it = 0; it < 50; ++it) {
    const double s = std::sqrt(d);
    const double h = d + r * c_h * d * s - delta_m;
    const double step = h / (1.0 + 1.5 * r * c_h * s);
    d -= step;
    if (std::abs(step) <= 1e-15 * delta_m) break;
  }
  return d;
}

/// out(c, i) = sum_n x(n, c) w(n, i) for the four columns c of x (n x 4: q0, v0, q1, v1) and every column i of
/// w (n x ns): the rail at every seat. Two seats per pass over x, eight 4-wide accumulators (one per seat and
/// column), so each loaded packet of the seat modes and of the state serves several independent sums; Eigen's
/// own GEMM would repack w on every call and its matrix-vector product reads x once per seat.
void seat_products(const double* x, int n, const Eigen::MatrixXd& w, Eigen::MatrixXd& out) {
  using Eigen::Array4d;
  using Eigen::Map;
  const int ns = static_cast<int>(w.cols());
  const int n4 = n / 4 * 4;
  const double* xc[4] = {x, x + n, x + 2 * n, x + 3 * n};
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
  if (i < ns) out.col(i).noalias() = Map<const Eigen::MatrixXd>(x, n, 4).transpose() * w.col(i);
}

}  // namespace

Workspace::Workspace(const Model& m) {
  const int ns = m.num_sleepers();
  const int nr = m.rail.size();
  const int nw = m.num_wheelsets();
  for (int r = 0; r < 2; ++r) {
    scratch_fill(seat_u[r], ns);
    scratch_fill(seat_v[r], ns);
    scratch_fill(rail_f[r], nr);
    scratch_fill(pad_rail[r], ns);
  }
  scratch_fill(sleeper_seat_u, 2 * ns);
  scratch_fill(sleeper_seat_v, 2 * ns);
  scratch_fill(seat_uv, 4, ns);
  scratch_fill(pad_force, 2 * ns);
  scratch_fill(pad_spring, 2 * ns);
  scratch_fill(pad_k, 2 * ns);
  scratch_fill(pad_cross, 2 * ns);
  scratch_fill(near_r, ns);
  scratch_fill(near_dr, ns);
  scratch_fill(near_k, ns);
  scratch_fill(bed_force, m.n_bed_points);
  scratch_fill(bed_z, m.n_bed_points);
  scratch_fill(bed_zdot, m.n_bed_points);
  scratch_fill(ballast_force, ns);
  scratch_fill(sleeper_f, m.layout.n_sleeper());
  scratch_fill(wheel_w, nr, nw);
  scratch_fill(wheel_dw, nr, nw);
  scratch_fill(wheel_x, nw);
  scratch_fill(contact_force, 2 * nw);
  scratch_fill(delta, 2 * nw);
  scratch_fill(delta_m, 2 * nw);
  scratch_fill(rail_u_wheel, 2 * nw);
  scratch_fill(wheel_forces_scratch, 2 * nw);
  int bed = 0;
  for (int i = 0; i < ns; ++i) {
    const SleeperSite& site = m.sleepers[i];
    const bool extends = !sleeper_runs.empty() && sleeper_runs.back().type == site.type;
    if (extends) {
      ++sleeper_runs.back().count;
    } else {
      sleeper_runs.push_back({site.type, i, 1, site.q_offset, bed});
    }
    bed += static_cast<int>(m.sleeper_types[site.type].bed.rows());
  }
}

void Rhs::operator()(const State& x, State& dxdt, double t) const {
  using Eigen::Map;
  using Eigen::MatrixXd;
  const StateLayout& L = m_.layout;
  const RailModel& rail = m_.rail;
  const int nr = rail.size();
  const int ns = m_.num_sleepers();
  const int nw = m_.num_wheelsets();
  const double r_res = rail.residual_flexibility;
  Workspace& w = ws_;

  // Rails: q' = v; the modal forces are gathered below, v' = f - 2 zeta omega v - omega^2 q at the end.
  // The rail blocks q0, v0, q1, v1 are adjacent (an n x 4 matrix X): u and u' of both rails at seat i are
  // X^T w(x_i), one pass over the contiguous columns of seat_modes (seat_products).
  seat_products(x.data() + L.rail_q(0), nr, rail.seat_modes, w.seat_uv);
  for (int r = 0; r < 2; ++r) {
    dxdt.segment(L.rail_q(r), nr) = x.segment(L.rail_v(r), nr);
    w.seat_u[r] = w.seat_uv.row(2 * r).transpose();
    w.seat_v[r] = w.seat_uv.row(2 * r + 1).transpose();
    if (m_.gravity) w.rail_f[r] = rail.gravity;
    else w.rail_f[r].setZero();
  }
  dxdt.segment(L.sleeper_q(), L.n_sleeper()) = x.segment(L.sleeper_v(), L.n_sleeper());

  // Sleepers at their rail seats (s = psi_seat q) and bed points (z_s = B q): one product per run of sleepers
  // of one type, Q being the run's n x count block of modal coordinates.
  for (const SleeperRun& run : w.sleeper_runs) {
    const SleeperType& type = m_.sleeper_types[run.type];
    const int n = type.size();
    const Eigen::Index nb = type.bed.rows();
    const Map<const MatrixXd> q(x.data() + L.sleeper_q() + run.q_offset, n, run.count);
    const Map<const MatrixXd> v(x.data() + L.sleeper_v() + run.q_offset, n, run.count);
    // (Eigen's packed products: measured faster here than coefficient-based lazy products for these shapes.)
    Map<MatrixXd>(w.sleeper_seat_u.data() + 2 * run.first, 2, run.count).noalias() = type.seat * q;
    Map<MatrixXd>(w.sleeper_seat_v.data() + 2 * run.first, 2, run.count).noalias() = type.seat * v;
    Map<MatrixXd>(w.bed_z.data() + run.bed_offset, nb, run.count).noalias() = type.bed * q;
    Map<MatrixXd>(w.bed_zdot.data() + run.bed_offset, nb, run.count).noalias() = type.bed * v;
  }

  // [padphys] Pads (SPEC §3 "Railpad": chi = u_rail - u_seat) in series with the rail's residual flexibility r0:
  // the equivalent spring S(chi) in parallel with the damper c_s (contact::series_pad, railpad.hpp).
  for (int i = 0; i < ns; ++i) {
    const contact::Railpad& pad = m_.sleepers[i].pad;
    // a linear pad's k_s and c_s do not depend on chi: once per sleeper (the inline forms of series_pad)
    contact::SeriesPad linear;
    if (!pad.curve) {
      linear.stiffness = contact::series_stiffness(pad.stiffness, r_res);
      linear.damping = contact::series_damping(pad.stiffness, pad.damping, r_res);
    }
    for (int r = 0; r < 2; ++r) {
      const int j = 2 * i + r;
      const double chi = w.seat_u[r][i] - w.sleeper_seat_u[j];
      const double chi_dot = w.seat_v[r][i] - w.sleeper_seat_v[j];
      contact::SeriesPad p = linear;
      if (pad.curve) p = contact::series_pad(pad, chi, r_res);
      else p.spring = p.stiffness * chi;
      w.pad_spring[j] = p.spring;
      w.pad_force[j] = p.spring + p.damping * chi_dot;
      w.pad_k[j] = p.stiffness;
    }
  }
  // [padphys] Pad-to-pad cross terms, first order in r(d): pad j's spring force S_j raises the rail under pad i
  // by r(d_ij) S_j, so S_i -= k_s,i r(d_ij) S_j. Taken from the uncoupled S (and added after the wheels, which
  // see the uncoupled S), so that the linear network stays symmetric: its energy is still (1/2) Σ S chi.
  w.pad_cross.setZero();
  for (const Model::PadPair& pp : m_.pad_pairs) {
    for (int r = 0; r < 2; ++r) {
      const int a = 2 * pp.i + r, b = 2 * pp.j + r;
      w.pad_cross[a] -= w.pad_k[a] * pp.r * w.pad_spring[b];
      w.pad_cross[b] -= w.pad_k[b] * pp.r * w.pad_spring[a];
    }
  }

  // Wheels: delta = z_wheel - u_rail(x_w) - eta_rail(x_w) - eta_wheel (SPEC §3 "Wheel–rail contact"), with the
  // residual flexibility r0 under the wheel and the cross terms r(d) to the pads within the kernel's range:
  //   u_w = u_m + r0 F - Σ r(d_j) S_j,  S_j = S_j0 + k_eff,j r(d_j) F
  //   => delta = delta_m + Σ r(d_j) S_j0 - (r0 - Σ k_eff,j r(d_j)^2) F.
  w.drive_power = 0.0;
  if (nw > 0) {
    const vehicle::VehicleModel& veh = *m_.vehicle;
    const double* vq = x.data() + L.vehicle_q();
    for (int k = 0; k < nw; ++k) {
      const double xw = m_.wheelset_position(k, t);
      w.wheel_x[k] = xw;
      rail.table->evaluate(xw, w.wheel_w.col(k).data(), w.wheel_dw.col(k).data());
      // the pads within reach: sleepers with |x_i - x_w| < kernel_range
      const auto lo = std::lower_bound(m_.sleeper_x.begin(), m_.sleeper_x.end(), xw - rail.kernel_range);
      const auto hi = std::upper_bound(m_.sleeper_x.begin(), m_.sleeper_x.end(), xw + rail.kernel_range);
      const int i0 = static_cast<int>(lo - m_.sleeper_x.begin());
      const int i1 = static_cast<int>(hi - m_.sleeper_x.begin());
      // their cross flexibility r(d), its slope, and the pads' series stiffness (the same for both rails)
      for (int i = i0; i < i1; ++i) {
        w.near_r[i - i0] = rail.cross_flexibility(m_.sleeper_x[i] - xw, &w.near_dr[i - i0]);
        const contact::Railpad& pad = m_.sleepers[i].pad;
        w.near_k[i - i0] = contact::series_stiffness(pad.tangent_stiffness(0.0), r_res);  // [padphys]
      }
      for (int r = 0; r < 2; ++r) {
        const auto qr = x.segment(L.rail_q(r), nr);
        const double u_m = w.wheel_w.col(k).dot(qr);
        const double du = w.wheel_dw.col(k).dot(qr);
        double eta = 0.0, deta = 0.0;
        if (!m_.irregularity[r].empty()) {
          eta = m_.irregularity[r].value(xw);
          deta = m_.irregularity[r].slope(xw);
        }
        if (!m_.wheel_defects.empty()) {
          const WheelsetExcitation& e = m_.wheel_defects[k];
          if (!e.wheel[r].empty()) {
            const double radius = veh.wheelset_radius(k);
            const double theta = (xw - e.x0) / radius;
            eta += e.wheel[r].value(theta);
            deta += e.wheel[r].derivative(theta) / radius;
          }
        }
        const double delta_m = veh.wheel_displacement(vq, k, r) - u_m - eta;
        double delta_c = delta_m, r_eff = r_res;
        for (int i = i0; i < i1; ++i) {
          delta_c += w.near_r[i - i0] * w.pad_spring[2 * i + r];
          r_eff -= w.near_k[i - i0] * w.near_r[i - i0] * w.near_r[i - i0];
        }
        double delta, force;
        const contact::WheelRailContact& law = m_.contact[static_cast<std::size_t>(k)];
        if (law.model == contact::ContactModel::kHertz) {
          delta = series_hertz_compression(delta_c, law.hertz.constant, r_eff);
          force = law.hertz.force(delta);
        } else {
          const double kc = law.linear.stiffness;
          force = kc * delta_c / (1.0 + kc * r_eff);
          delta = force / kc;
        }
        double u_res = r_res * force;
        double kernel_power = 0.0;  // V dE/dx_w through the position-dependent cross terms: -V Σ r'(d) F S
        for (int i = i0; i < i1; ++i) {
          const double ds = w.near_k[i - i0] * w.near_r[i - i0] * force;
          w.pad_spring[2 * i + r] += ds;
          w.pad_force[2 * i + r] += ds;
          u_res -= w.near_r[i - i0] * w.pad_spring[2 * i + r];
          kernel_power -= m_.speed * w.near_dr[i - i0] * force * w.pad_spring[2 * i + r];
        }
        const int j = 2 * k + r;
        w.delta[j] = delta;
        w.delta_m[j] = delta_m;
        w.contact_force[j] = force;
        w.rail_u_wheel[j] = u_m + u_res;
        w.rail_f[r].noalias() += w.wheel_w.col(k) * force;  // the wheel pushes the rail down
        // Work of the prescribed forward motion (energy balance): -F V (u' + eta').
        w.drive_power += kernel_power - force * m_.speed * (du + deta);
      }
    }
    dxdt.segment(L.vehicle_q(), L.n_vehicle()) = x.segment(L.vehicle_v(), L.n_vehicle());
    veh.accelerations(vq, x.data() + L.vehicle_v(), w.contact_force.data(),
                      dxdt.data() + L.vehicle_v(), m_.gravity);
  }

  // [padphys] The pad-to-pad cross terms join the pad forces.
  w.pad_spring += w.pad_cross;
  w.pad_force += w.pad_cross;

  // Support stack at every bed point (contact::evaluate, SPEC §3 "Support stack").
  int bed_index = 0;
  for (int i = 0; i < ns; ++i) {
    const SleeperSite& site = m_.sleepers[i];
    const std::size_t nb = site.bed.size();
    double total = 0.0;
    for (std::size_t b = 0; b < nb; ++b, ++bed_index) {
      const int node = site.node[b];
      const double z_n = node >= 0 ? x[L.nodes() + node] : 0.0;
      const contact::SupportResponse resp =
          contact::evaluate(site.bed[b], w.bed_z[bed_index], w.bed_zdot[bed_index], z_n);
      if (node >= 0) dxdt[L.nodes() + node] = resp.node_rate;
      w.bed_force[bed_index] = resp.force;
      total += resp.force;
    }
    w.ballast_force[i] = total;
  }

  // Sleeper modal forces, per run: f = weight + psi_seat^T F_p - B^T F_b (the pads push the sleeper down, the
  // bed pushes it up), and v' = f - 2 zeta omega v - omega^2 q.
  for (const SleeperRun& run : w.sleeper_runs) {
    const SleeperType& type = m_.sleeper_types[run.type];
    const int n = type.size();
    const Eigen::Index nb = type.bed.rows();
    const Map<const MatrixXd> q(x.data() + L.sleeper_q() + run.q_offset, n, run.count);
    const Map<const MatrixXd> v(x.data() + L.sleeper_v() + run.q_offset, n, run.count);
    Map<MatrixXd> f(w.sleeper_f.data() + run.q_offset, n, run.count);
    if (m_.gravity) f.colwise() = type.gravity;
    else f.setZero();
    const Map<const MatrixXd> pads(w.pad_force.data() + 2 * run.first, 2, run.count);
    const Map<const MatrixXd> beds(w.bed_force.data() + run.bed_offset, nb, run.count);
    f.noalias() += type.seat_tr * pads;
    f.noalias() -= type.bed_tr * beds;
    Map<MatrixXd>(dxdt.data() + L.sleeper_v() + run.q_offset, n, run.count).array() =
        f.array() - v.array().colwise() * type.coeff.c.array() -
        q.array().colwise() * type.coeff.omega2.array();
  }

  // Rail modal forces from the pads: f_r -= Phi_seat^T F_p, one column-major matrix-vector product per rail.
  for (int i = 0; i < ns; ++i) {
    w.pad_rail[0][i] = w.pad_force[2 * i];
    w.pad_rail[1][i] = w.pad_force[2 * i + 1];
  }
  for (int r = 0; r < 2; ++r) {
    w.rail_f[r].noalias() -= rail.seat_modes * w.pad_rail[r];
    const auto q = x.segment(L.rail_q(r), nr);
    const auto v = x.segment(L.rail_v(r), nr);
    dxdt.segment(L.rail_v(r), nr) =
        w.rail_f[r] - rail.coeff.c.cwiseProduct(v) - rail.coeff.omega2.cwiseProduct(q);
  }
}

double mechanical_energy(const Model& m, const Workspace& ws, const State& x) {
  const StateLayout& L = m.layout;
  const int nr = m.rail.size();
  double e = 0.0;
  for (int r = 0; r < 2; ++r) {
    const auto q = x.segment(L.rail_q(r), nr);
    const auto v = x.segment(L.rail_v(r), nr);
    e += 0.5 * v.squaredNorm() + 0.5 * q.dot(m.rail.coeff.omega2.cwiseProduct(q));
  }
  int bed_index = 0;
  for (int i = 0; i < m.num_sleepers(); ++i) {
    const SleeperSite& site = m.sleepers[i];
    const SleeperType& type = m.sleeper_types[site.type];
    const auto q = x.segment(L.sleeper_q() + site.q_offset, type.size());
    const auto v = x.segment(L.sleeper_v() + site.q_offset, type.size());
    e += 0.5 * v.squaredNorm() + 0.5 * q.dot(type.coeff.omega2.cwiseProduct(q));
    for (int r = 0; r < 2; ++r) {
      // Linear pads and the residual springs form a linear network driven by the modal compressions chi_m and
      // delta_m: its energy is (1/2) Σ force x imposed displacement (Clapeyron): here the pad share S chi_m / 2.
      const double chi = ws.seat_u[r][i] - type.seat.row(r).dot(q);
      e += 0.5 * ws.pad_spring[2 * i + r] * chi;
    }
    for (std::size_t b = 0; b < site.bed.size(); ++b, ++bed_index) {
      const contact::SupportPoint& p = site.bed[b];
      const double z_s = type.bed.row(static_cast<Eigen::Index>(b)).dot(q);
      if (p.has_usp) {
        const double z_n =
            site.node[b] >= 0 ? x[L.nodes() + site.node[b]] : contact::static_node(p, z_s);
        e += 0.5 * p.k_usp * (z_s - z_n) * (z_s - z_n) +
             0.5 * p.k_ballast * (z_n - p.gap) * (z_n - p.gap);
      } else {
        e += 0.5 * p.k_ballast * (z_s - p.gap) * (z_s - p.gap);
      }
    }
  }
  if (m.num_wheelsets() > 0) {
    const vehicle::VehicleModel& veh = *m.vehicle;
    const Eigen::VectorXd q = x.segment(L.vehicle_q(), L.n_vehicle());
    const Eigen::VectorXd v = x.segment(L.vehicle_v(), L.n_vehicle());
    e += veh.kinetic_energy(v) + veh.potential_energy(q);
    for (int j = 0; j < 2 * m.num_wheelsets(); ++j) {
      const double f = ws.contact_force[j];
      if (m.contact[static_cast<std::size_t>(j / 2)].model == contact::ContactModel::kLinear)
        e += 0.5 * f * ws.delta_m[j];  // the wheel's share of the linear network (Clapeyron)
      else  // Hertz: ∫ C δ^{3/2} dδ = (2/5) F δ, plus the residual springs' share (approximate with cross terms)
        e += 0.4 * f * std::max(ws.delta[j], 0.0) + 0.5 * f * (ws.delta_m[j] - ws.delta[j]);
    }
  }
  return e;
}

double dissipated_power(const Model& m, const Workspace& ws, const State& x) {
  const StateLayout& L = m.layout;
  const int nr = m.rail.size();
  double p = 0.0;
  for (int r = 0; r < 2; ++r) {
    const auto v = x.segment(L.rail_v(r), nr);
    p += v.dot(m.rail.coeff.c.cwiseProduct(v));
  }
  for (int i = 0; i < m.num_sleepers(); ++i) {
    const SleeperSite& site = m.sleepers[i];
    const SleeperType& type = m.sleeper_types[site.type];
    const auto v = x.segment(L.sleeper_v() + site.q_offset, type.size());
    p += v.dot(type.coeff.c.cwiseProduct(v));
    const auto q = x.segment(L.sleeper_q() + site.q_offset, type.size());
    for (int r = 0; r < 2; ++r) {  // [padphys] the pad's damper in series with r0: c_s chi_dot^2
      const double chi = ws.seat_u[r][i] - type.seat.row(r).dot(q);
      const double chi_dot = ws.seat_v[r][i] - type.seat.row(r).dot(v);
      p += contact::series_pad(site.pad, chi, m.rail.residual_flexibility).damping * chi_dot * chi_dot;
    }
    for (std::size_t b = 0; b < site.bed.size(); ++b) {
      const contact::SupportPoint& sp = site.bed[b];
      const double zd_s = type.bed.row(static_cast<Eigen::Index>(b)).dot(v);
      if (sp.node_is_state()) {
        const double z_s = type.bed.row(static_cast<Eigen::Index>(b)).dot(q);
        const double z_n = x[L.nodes() + site.node[b]];
        const contact::SupportResponse resp = contact::evaluate(sp, z_s, zd_s, z_n);
        p += sp.c_usp * (zd_s - resp.node_rate) * (zd_s - resp.node_rate) +
             sp.c_ballast * resp.node_rate * resp.node_rate;
      } else if (!sp.has_usp) {
        p += sp.c_ballast * zd_s * zd_s;
      }
    }
  }
  if (m.num_wheelsets() > 0) {
    const Eigen::VectorXd v = x.segment(L.vehicle_v(), L.n_vehicle());
    p += v.dot(m.vehicle->damping() * v);
  }
  return p;
}

}  // namespace trackdyn::core
