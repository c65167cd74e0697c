#include "trackdyn/core/receptance.hpp"

#include <Eigen/LU>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "trackdyn/core/error.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/static_solver.hpp"
#include "trackdyn/core/units.hpp"

namespace trackdyn::core {

namespace {

using Complex = std::complex<double>;
using Matrix2c = Eigen::Matrix2cd;

}  // namespace

std::vector<std::vector<bool>> self_weight_contact(const Model& m, const Scenario& scenario, bool* solved,
                                                   std::vector<contact::SeriesPad>* pads) {
  const int ns = m.num_sleepers();
  std::vector<std::vector<bool>> closed(static_cast<std::size_t>(ns));
  bool any_gap = false, any_curve = false;
  for (const SleeperSite& s : m.sleepers) {
    for (const contact::SupportPoint& p : s.bed) any_gap = any_gap || p.gap > 0.0;
    any_curve = any_curve || s.pad.curve != nullptr;
  }
  const double r0 = m.rail.residual_flexibility;
  if (pads) {  // unloaded: chi = 0
    pads->assign(static_cast<std::size_t>(2 * ns), contact::SeriesPad{});
    for (int i = 0; i < ns; ++i)
      for (int r = 0; r < 2; ++r) (*pads)[2 * i + r] = contact::series_pad(m.sleepers[i].pad, 0.0, r0);
  }
  const bool solve = scenario.gravity && (any_gap || any_curve);
  if (solved) *solved = solve;
  if (!solve) {
    // No weight, or nothing whose state depends on it: a point touching the ballast (gap 0) is closed.
    for (int i = 0; i < ns; ++i)
      for (const contact::SupportPoint& p : m.sleepers[i].bed) closed[i].push_back(p.gap == 0.0);
    return closed;
  }
  // The track alone under its own weight (as model_builder.cpp does for voids given in the self-weight state).
  Model track = track_alone(m);
  Workspace ws(track);
  State x = State::Zero(track.layout.size());
  solve_static(track, scenario, ws, x, 0.0);
  State dxdt(x.size());
  Rhs(track, scenario, ws)(x, dxdt, 0.0);  // the workspace at the solution
  const StateLayout& L = track.layout;
  for (int i = 0; i < ns; ++i) {
    const SleeperSite& site = track.sleepers[i];
    const SleeperType& type = track.sleeper_types[site.type];
    const auto q = x.segment(L.sleeper_q() + site.q_offset, type.size());
    for (std::size_t b = 0; b < site.bed.size(); ++b) {
      const contact::SupportPoint& p = site.bed[b];
      const double z_s = type.bed.row(static_cast<Eigen::Index>(b)).dot(q);
      closed[i].push_back(p.bilateral() || contact::static_force(p, z_s, nullptr) > 0.0);
    }
    if (pads && site.pad.curve) {  // the law of elements/railpads.cpp at the modal compression chi
      for (int r = 0; r < 2; ++r) {
        const double chi = ws.seat_u[r][i] - ws.sleeper_seat_u[2 * i + r];
        (*pads)[2 * i + r] = contact::series_pad(site.pad, chi, r0);
      }
    }
  }
  return closed;
}

PointReceptance::PointReceptance(const Model& m, const Scenario& scenario, double x, int rail, bool use_symmetry)
    : m_(m), x_(x), rail_(rail), use_symmetry_(use_symmetry) {
  const double length = m.rail.beam->length();
  if (!(x >= 0.0 && x <= length)) {
    std::ostringstream msg;
    msg << std::setprecision(6) << "receptance: x = " << x << " m is not on the rail: expected 0 .. " << length
        << " m";
    throw InputError(msg.str());
  }
  if (rail != kBothRails && rail != 0 && rail != 1)
    throw InputError("receptance: rail position " + std::to_string(rail) +
                     ": expected 0 (left), 1 (right) or kBothRails");
  if (rail == 0) a_[1] = 0.0;
  if (rail == 1) a_[0] = 0.0;
  const int nr = m.rail.size();
  const int ns = m.num_sleepers();
  wx_.resize(nr);
  m.rail.beam->evaluate(x, wx_.data(), nullptr, nullptr, nullptr);
  r0_ = m.rail.residual_flexibility;
  cross_.resize(ns);
  for (int j = 0; j < ns; ++j) cross_[j] = m.rail.cross_flexibility(m.sleepers[j].x - x);

  lin_.closed = self_weight_contact(m, scenario, &solved_static_, &lin_.pads);
  for (const auto& e : m.elements) structured_ = structured_ && e->in_structured_receptance();
  const std::vector<std::vector<bool>>& closed = lin_.closed;
  const std::vector<contact::SeriesPad>& pads = lin_.pads;
  sleepers_.resize(static_cast<std::size_t>(ns));
  for (int j = 0; j < ns; ++j) {
    Sleeper& s = sleepers_[j];
    s.type = m.sleepers[j].type;
    for (int r = 0; r < 2; ++r) s.pad[r] = pads[2 * j + r];
    const SleeperType& type = m.sleeper_types[s.type];
    for (std::size_t b = 0; b < closed[j].size(); ++b) {
      if (!closed[j][b]) {
        ++open_;
        continue;
      }
      const contact::SupportPoint& p = m.sleepers[j].bed[b];
      const auto row = type.bed.row(static_cast<Eigen::Index>(b));
      std::size_t grp = 0;
      for (; grp < s.group_point.size(); ++grp) {
        const contact::SupportPoint& q = s.group_point[grp];
        if (q.has_usp == p.has_usp && q.k_ballast == p.k_ballast && q.c_ballast == p.c_ballast &&
            (!p.has_usp || (q.k_usp == p.k_usp && q.c_usp == p.c_usp)))
          break;
      }
      if (grp == s.group_point.size()) {
        s.group_point.push_back(p);
        s.group_bed.push_back(Eigen::MatrixXd::Zero(type.size(), type.size()));
      }
      s.group_bed[grp].noalias() += row.transpose() * row;
    }
  }
}

std::complex<double> PointReceptance::operator()(double frequency) const {
  if (!(frequency > 0.0) || !std::isfinite(frequency))
    throw InputError("receptance: frequency " + units::format_number(frequency) + " Hz: expected > 0");
  if (!structured_) return assembled(frequency);
  const double w = 2.0 * M_PI * frequency;
  const double w2 = w * w;
  const RailModel& rail = m_.rail;
  const int nr = rail.size();
  const int ns = m_.num_sleepers();

  // Rail: D_n = omega_n^2 - omega^2 + i omega c_n; G = Phi D^-1 Phi^T (seat-to-seat), g = Phi D^-1 w(x),
  // h00 = w(x)^T D^-1 w(x) (the free rail's receptance at x with the retained modes).
  Eigen::VectorXd dre(nr), dim(nr);
  for (int n = 0; n < nr; ++n) {
    const Complex d = 1.0 / Complex(rail.coeff.omega2[n] - w2, w * rail.coeff.c[n]);
    dre[n] = d.real();
    dim[n] = d.imag();
  }
  const Eigen::MatrixXd phi_re = rail.seat_modes.transpose() * dre.asDiagonal();
  const Eigen::MatrixXd phi_im = rail.seat_modes.transpose() * dim.asDiagonal();
  Eigen::MatrixXcd g_mat(ns, ns);
  g_mat.real().noalias() = phi_re * rail.seat_modes;
  g_mat.imag().noalias() = phi_im * rail.seat_modes;
  Eigen::VectorXcd g(ns);
  g.real().noalias() = phi_re * wx_;
  g.imag().noalias() = phi_im * wx_;
  const Complex h00(wx_.dot(dre.cwiseProduct(wx_)), wx_.dot(dim.cwiseProduct(wx_)));

  // Sleepers condensed on their seats: A = D_s + B^T K_b B + psi^T K psi, T = psi A^-1 psi^T,
  // F = (I - K T)(K u + K_e rho), K = diag(kappa_0, kappa_1), kappa = k_s + i omega c_s (railpad.hpp).
  std::vector<Matrix2c> z(static_cast<std::size_t>(ns)), y(static_cast<std::size_t>(ns)),
      t(static_cast<std::size_t>(ns)), kap(static_cast<std::size_t>(ns));
  for (int j = 0; j < ns; ++j) {
    const Sleeper& s = sleepers_[j];
    const SleeperType& type = m_.sleeper_types[s.type];
    const int n = type.size();
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(n, n);
    for (int k = 0; k < n; ++k) a(k, k) = Complex(type.coeff.omega2[k] - w2, w * type.coeff.c[k]);
    for (std::size_t grp = 0; grp < s.group_point.size(); ++grp)
      a += contact::complex_stiffness(s.group_point[grp], w) * s.group_bed[grp].cast<Complex>();
    Matrix2c kappa = Matrix2c::Zero(), ke = Matrix2c::Zero();
    for (int r = 0; r < 2; ++r) {
      kappa(r, r) = s.pad[r].complex_stiffness(w);
      ke(r, r) = s.pad[r].stiffness;
    }
    const Eigen::MatrixXcd psi = type.seat.cast<Complex>();  // 2 x n
    a.noalias() += psi.transpose() * kappa * psi;
    const Eigen::MatrixXcd x = a.partialPivLu().solve(psi.transpose());  // n x 2
    t[j] = psi * x;
    kap[j] = kappa;
    const Matrix2c i_kt = Matrix2c::Identity() - kappa * t[j];
    z[j] = i_kt * kappa;
    y[j] = i_kt * ke;
  }

  // Rail-seat displacements u (index r ns + i): (I + G^ Z) u = a g - G^ Y rho, rho the displacement that the pad
  // springs see beyond the modal one: rho_jr = r(d_j) a_r from the force at x, and the pad-to-pad cross
  // terms of elements/railpads.cpp, -Σ_l r(d_jl) k_s,l chi_l with chi_l = u_l - seat_l the pads' modal compressions.
  // Sleepers symmetric about the track's centre line (Z_00 = Z_11, Z_01 = Z_10, every sleeper): the rails'
  // sum and difference u_s,a = (u_0 ± u_1)/2 decouple, (I + G (Z_00 ± Z_01)) u_s,a = (rhs_0 ± rhs_1)/2, and
  // the difference vanishes for in-phase forcing.
  const int n2 = 2 * ns;
  bool symmetric = use_symmetry_;
  for (int j = 0; j < ns && symmetric; ++j) {
    const double tol = 1e-12 * z[j].cwiseAbs().maxCoeff();
    symmetric = std::abs(z[j](0, 0) - z[j](1, 1)) <= tol && std::abs(z[j](0, 1) - z[j](1, 0)) <= tol;
  }
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu[2];  // symmetric: sum and difference; else lu[0], the 2 ns system
  if (symmetric) {
    for (int k = 0; k < 2; ++k) {
      const double sign = k == 0 ? 1.0 : -1.0;
      Eigen::MatrixXcd sys = Eigen::MatrixXcd::Identity(ns, ns);
      for (int j = 0; j < ns; ++j) sys.col(j) += g_mat.col(j) * (z[j](0, 0) + sign * z[j](0, 1));
      lu[k].compute(sys);
    }
  } else {
    Eigen::MatrixXcd sys = Eigen::MatrixXcd::Identity(n2, n2);
    for (int r = 0; r < 2; ++r)
      for (int s = 0; s < 2; ++s) {
        // block (r, s): G_ij Z_j(r, s)
        auto blk = sys.block(r * ns, s * ns, ns, ns);
        for (int j = 0; j < ns; ++j) blk.col(j) += g_mat.col(j) * z[j](r, s);
      }
    lu[0].compute(sys);
  }
  auto solve = [&](const Eigen::VectorXcd& rhs) {
    if (!symmetric) return Eigen::VectorXcd(lu[0].solve(rhs));
    Eigen::VectorXcd u = Eigen::VectorXcd::Zero(n2);
    for (int k = 0; k < 2; ++k) {
      const double sign = k == 0 ? 1.0 : -1.0;
      const Eigen::VectorXcd b = 0.5 * (rhs.head(ns) + sign * rhs.tail(ns));
      if (b.cwiseAbs().maxCoeff() == 0.0) continue;
      const Eigen::VectorXcd part = lu[k].solve(b);
      u.head(ns) += part;
      u.tail(ns) += sign * part;
    }
    return u;
  };
  std::vector<Eigen::Vector2cd> rho_x(static_cast<std::size_t>(ns)), rho(static_cast<std::size_t>(ns));
  for (int j = 0; j < ns; ++j) rho_x[j] = Eigen::Vector2cd(cross_[j] * a_[0], cross_[j] * a_[1]);
  rho = rho_x;
  auto seat_of = [&](int j, const Eigen::Vector2cd& uj) {  // the sleeper at its seats
    return Eigen::Vector2cd(t[j] * (kap[j] * uj + Eigen::Vector2cd(sleepers_[j].pad[0].stiffness * rho[j][0],
                                                                  sleepers_[j].pad[1].stiffness * rho[j][1])));
  };
  Eigen::VectorXcd u(n2), rhs(n2), yrho(n2);
  auto solve_with_rho = [&] {
    for (int j = 0; j < ns; ++j) {
      const Eigen::Vector2cd yr = y[j] * rho[j];
      yrho[j] = yr[0];
      yrho[ns + j] = yr[1];
    }
    for (int r = 0; r < 2; ++r) rhs.segment(r * ns, ns) = a_[r] * g - g_mat * yrho.segment(r * ns, ns);
    u = solve(rhs);
  };
  solve_with_rho();
  // The cross terms couple the pads only weakly (k_s r(d) ~ 2e-4 per neighbour): a fixed-point
  // iteration on rho, one back-substitution each, contracts by ~4e-4 per pass.
  for (int pass = 0; pass < 20 && !m_.pad_pairs.empty(); ++pass) {
    std::vector<Eigen::Vector2cd> next = rho_x;
    for (const Model::PadPair& pp : m_.pad_pairs) {
      const int js[2] = {pp.i, pp.j};
      for (int e = 0; e < 2; ++e) {
        const int j = js[e], l = js[1 - e];
        const Eigen::Vector2cd ul(u[l], u[ns + l]);
        const Eigen::Vector2cd chi = ul - seat_of(l, ul);
        for (int r = 0; r < 2; ++r) next[j][r] -= pp.r * sleepers_[l].pad[r].stiffness * chi[r];
      }
    }
    double change = 0.0, size = 0.0;
    for (int j = 0; j < ns; ++j) {
      change = std::max(change, (next[j] - rho[j]).cwiseAbs().maxCoeff());
      size = std::max(size, next[j].cwiseAbs().maxCoeff());
    }
    rho = next;
    solve_with_rho();
    if (change <= 1e-12 * size) break;
  }

  // Back at x: U_r = a_r h00 - g^T F_r + a_r r0 - sum_j r(d_j) S_jr, S_j the spring force that the wheel sees in
  // elements/wheel_rail.cpp: k_s (chi_j + rho_x,j), without the pad-to-pad terms (which keeps the network symmetric).
  Complex num = 0.0;
  double den = 0.0;
  for (int r = 0; r < 2; ++r) {
    if (a_[r] == 0.0) continue;
    Complex ur = a_[r] * (h00 + r0_);
    for (int j = 0; j < ns; ++j) {
      const Eigen::Vector2cd uj(u[j], u[ns + j]);
      const Eigen::Vector2cd f = z[j] * uj + y[j] * rho[j];
      ur -= g[j] * f[r];
      if (cross_[j] != 0.0) {
        const Eigen::Vector2cd seat = seat_of(j, uj);
        const Complex spring = sleepers_[j].pad[r].stiffness * (uj[r] - seat[r] + rho_x[j][r]);
        ur -= cross_[j] * spring;
      }
    }
    num += a_[r] * ur;
    den += a_[r] * a_[r];
  }
  return num / den;
}

std::vector<std::complex<double>> PointReceptance::sweep(const std::vector<double>& frequency) const {
  std::vector<std::complex<double>> h;
  h.reserve(frequency.size());
  for (double f : frequency) h.push_back((*this)(f));
  return h;
}

}  // namespace trackdyn::core
