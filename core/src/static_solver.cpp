#include "trackdyn/core/static_solver.hpp"

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "trackdyn/core/error.hpp"
#include "trackdyn/vehicle/statics.hpp"

namespace trackdyn::core {

namespace {

/// The unknowns are the displacement-like parts of the state: rail and sleeper q, support nodes, vehicle q.
struct Unknowns {
  std::vector<int> state_index;  ///< state index of each unknown
  std::vector<int> rate_index;   ///< index in dxdt of the matching equation (acceleration or node rate)
  Eigen::VectorXd scale;         ///< converts each residual to a force [N]
  Eigen::VectorXd typical;       ///< size of the unknown for a 1 mm displacement (finite-difference step)
};

Unknowns unknowns(const Model& m) {
  const StateLayout& L = m.layout;
  Unknowns u;
  std::vector<double> scale, typical;
  auto add = [&](int q, int rate, double s, double typ) {
    u.state_index.push_back(q);
    u.rate_index.push_back(rate);
    scale.push_back(s);
    typical.push_back(typ);
  };
  const double rail_mass = m.rail.mass > 0 ? m.rail.mass : 1.0;
  for (int r = 0; r < 2; ++r)
    for (int n = 0; n < L.n_rail(); ++n) add(L.rail_q(r) + n, L.rail_v(r) + n, std::sqrt(rail_mass), 1e-3 * std::sqrt(rail_mass));
  for (const SleeperSite& s : m.sleepers) {
    const SleeperType& t = m.sleeper_types[s.type];
    for (int n = 0; n < t.size(); ++n)
      add(L.sleeper_q() + s.q_offset + n, L.sleeper_v() + s.q_offset + n, std::sqrt(t.mass),
          1e-3 * std::sqrt(t.mass));
    for (std::size_t b = 0; b < s.bed.size(); ++b)
      if (s.node[b] >= 0)
        add(L.nodes() + s.node[b], L.nodes() + s.node[b], s.bed[b].c_usp + s.bed[b].c_ballast, 1e-3);
  }
  if (m.num_wheelsets() > 0)
    for (int i = 0; i < L.n_vehicle(); ++i)
      add(L.vehicle_q() + i, L.vehicle_v() + i, m.vehicle->mass()[i], 1e-3);
  u.scale = Eigen::Map<Eigen::VectorXd>(scale.data(), static_cast<Eigen::Index>(scale.size()));
  u.typical = Eigen::Map<Eigen::VectorXd>(typical.data(), static_cast<Eigen::Index>(typical.size()));
  return u;
}

}  // namespace

double total_weight(const Model& m, const Scenario& scenario) {
  double w = 0.0;
  if (scenario.gravity) {
    w += 2.0 * m.rail.mass * kGravity;
    for (const SleeperSite& s : m.sleepers) w += m.sleeper_types[s.type].mass * kGravity;
  }
  if (m.vehicle) w += m.vehicle->total_vertical_load(scenario.gravity);
  return std::max(w, 1.0);
}

namespace {

StaticResult newton_static(const Model& m, const Scenario& scenario, Workspace& ws, State& x, double t,
                           const StaticOptions& options) {
  const StateLayout& L = m.layout;
  const Unknowns u = unknowns(m);
  const int n = static_cast<int>(u.state_index.size());
  const Rhs rhs(m, scenario, ws);
  // velocities zero
  for (int r = 0; r < 2; ++r) x.segment(L.rail_v(r), L.n_rail()).setZero();
  x.segment(L.sleeper_v(), L.n_sleeper()).setZero();
  x.segment(L.vehicle_v(), L.n_vehicle()).setZero();

  State dxdt(L.size());
  Eigen::VectorXd res(n), res_trial(n), dq(n);
  Eigen::MatrixXd jac(n, n);
  auto residual = [&](const State& s, Eigen::VectorXd& out) {
    rhs(s, dxdt, t);
    for (int i = 0; i < n; ++i) out[i] = dxdt[u.rate_index[i]] * u.scale[i];
  };
  auto closed_set = [&]() {
    std::vector<bool> c;
    for (int j = 0; j < ws.contact_force.size(); ++j) c.push_back(ws.contact_force[j] > 0);
    for (int j = 0; j < ws.bed_force.size(); ++j) c.push_back(ws.bed_force[j] != 0);
    return c;
  };

  StaticResult result;
  result.weight = total_weight(m, scenario);
  const double tol = options.tolerance * result.weight;
  residual(x, res);
  std::vector<bool> active = closed_set();
  bool active_changed = true;
  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it;
    result.residual = res.cwiseAbs().maxCoeff();
    if (result.residual <= tol && !active_changed) return result;
    // Jacobian by forward differences, step relative to the state's scale.
    State xp = x;
    for (int j = 0; j < n; ++j) {
      const int k = u.state_index[j];
      const double h = 1e-7 * std::max(std::abs(x[k]), u.typical[j]);
      xp[k] = x[k] + h;
      residual(xp, res_trial);
      jac.col(j) = (res_trial - res) / h;
      xp[k] = x[k];
    }
    dq = jac.partialPivLu().solve(-res);
    if (!dq.allFinite()) {
      // The unknown with the weakest column is the one nothing holds (an unsupported body or mode).
      Eigen::Index weakest = 0;
      jac.colwise().norm().minCoeff(&weakest);
      const std::string block = L.block_of(u.state_index[static_cast<std::size_t>(weakest)]);
      throw NumericalError("static equilibrium: singular Jacobian in block " + block +
                               " (a body or mode without support?)",
                           t, block, 0.0);
    }
    // Backtracking line search on the residual norm.
    const double r0 = res.squaredNorm();
    double step = 1.0;
    State x_trial = x;
    for (int ls = 0; ls < 30; ++ls) {
      for (int i = 0; i < n; ++i) x_trial[u.state_index[i]] = x[u.state_index[i]] + step * dq[i];
      residual(x_trial, res_trial);
      if (res_trial.squaredNorm() < (1.0 - 1e-4 * step) * r0 || res_trial.squaredNorm() <= tol * tol)
        break;
      step *= 0.5;
    }
    x = x_trial;
    res = res_trial;
    std::vector<bool> now = closed_set();
    active_changed = now != active;
    active = std::move(now);
  }
  residual(x, res);
  Eigen::Index worst = 0;
  result.residual = res.cwiseAbs().maxCoeff(&worst);
  if (result.residual <= tol) return result;
  throw NumericalError("static equilibrium did not converge: largest residual " +
                           std::to_string(result.residual) + " N in block " +
                           L.block_of(u.state_index[static_cast<std::size_t>(worst)]),
                       t, L.block_of(u.state_index[static_cast<std::size_t>(worst)]),
                       result.residual);
}

}  // namespace

StaticResult solve_static(const Model& m, const Scenario& scenario, Workspace& ws, State& x, double t,
                          const StaticOptions& options) {
  // A cold start (no wheel in contact) with Hertz contact: at delta = 0 the Hertz stiffness 1.5 C_H delta^0.5
  // is 0, so the Newton Jacobian sees a vehicle floating on nothing and its first steps are unreliable (it
  // failed for some USP cases). The state is first solved with a bilateral linear contact of the Hertz secant
  // stiffness at the mean static wheel load, k = C_H^(2/3) F^(1/3) (at delta = (F / C_H)^(2/3) both give F), and
  // the Hertz solve starts from there. The linear laws replace the Hertz ones in a copy of the scenario.
  const int nw = m.num_wheelsets();
  bool any_hertz = false;
  for (int k = 0; k < nw; ++k) any_hertz = any_hertz || scenario.contact(m, k).model == contact::ContactModel::kHertz;
  if (any_hertz && nw > 0) {
    const Rhs rhs(m, scenario, ws);
    State dxdt(x.size());
    rhs(x, dxdt, t);
    const bool cold = ws.contact_force.head(2 * nw).maxCoeff() <= 0.0;
    if (cold) {
      const Eigen::VectorXd loads = vehicle::static_wheel_loads(*m.vehicle, scenario.gravity);
      const double f = std::max(loads.mean(), 1.0);
      Scenario linear = scenario;
      linear.contact_override.clear();
      for (int k = 0; k < nw; ++k) linear.contact_override.push_back(scenario.contact(m, k));
      for (contact::WheelRailContact& law : linear.contact_override) {
        if (law.model != contact::ContactModel::kHertz) continue;
        law.model = contact::ContactModel::kLinear;
        law.linear.stiffness = std::cbrt(law.hertz.constant * law.hertz.constant * f);
      }
      Workspace wl(m);
      State trial = x;
      try {
        newton_static(m, linear, wl, trial, t, options);
        x = trial;
      } catch (const NumericalError&) {
        // keep x: the Hertz solve below starts cold and reports its own failure
      }
    }
  }
  return newton_static(m, scenario, ws, x, t, options);
}

}  // namespace trackdyn::core
