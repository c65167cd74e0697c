#include "trackdyn/core/static_solver.hpp"

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "trackdyn/core/error.hpp"
#include "trackdyn/vehicle/statics.hpp"

namespace trackdyn::core {

namespace {

/// The unknowns are the displacement and first-order blocks of the layout (BlockKind); each one's equation is
/// the rate of its velocity partner, or its own rate.
struct Unknowns {
  std::vector<int> state_index;  ///< state index of each unknown
  std::vector<int> rate_index;   ///< index in dxdt of the matching equation (acceleration or node rate)
  Eigen::VectorXd scale;         ///< converts each residual to a force [N]
  Eigen::VectorXd typical;       ///< size of the unknown for a 1 mm displacement (finite-difference step)
};

/// Per state entry: the factor that turns its equation's residual into a force [N] (modal: sqrt(modal mass);
/// vehicle: the coordinate's mass; interface node: its damping c_u + c_b, the node's rate times it is a force).
Eigen::VectorXd residual_scales(const Model& m) {
  const StateLayout& L = m.layout;
  Eigen::VectorXd s = Eigen::VectorXd::Ones(L.size());
  for (const auto& sub : m.substructures) sub->residual_scales(m, s);
  for (const auto& el : m.elements) el->residual_scales(m, s);
  return s;
}

Unknowns unknowns(const Model& m) {
  const StateLayout& L = m.layout;
  const Eigen::VectorXd weight = residual_scales(m);
  Unknowns u;
  std::vector<double> scale, typical;
  for (const Block& b : L.blocks()) {
    if (b.kind == BlockKind::kVelocity) continue;
    const int rate = b.kind == BlockKind::kDisplacement ? L.blocks()[static_cast<std::size_t>(b.partner)].offset
                                                        : b.offset;
    for (int i = 0; i < b.size; ++i) {
      u.state_index.push_back(b.offset + i);
      u.rate_index.push_back(rate + i);
      scale.push_back(weight[b.offset + i]);
      // a modal coordinate of a 1 mm displacement is 1e-3 sqrt(modal mass); others are in metres (or radians)
      typical.push_back(b.modal ? 1e-3 * weight[b.offset + i] : 1e-3);
    }
  }
  u.scale = Eigen::Map<Eigen::VectorXd>(scale.data(), static_cast<Eigen::Index>(scale.size()));
  u.typical = Eigen::Map<Eigen::VectorXd>(typical.data(), static_cast<Eigen::Index>(typical.size()));
  return u;
}

}  // namespace

double total_weight(const Model& m, const Scenario& scenario) {
  double w = 0.0;
  for (const auto& sub : m.substructures) w += sub->weight(m, scenario);
  return std::max(w, 1.0);
}

namespace {

StaticResult newton_static(const Model& m, const Scenario& scenario, Workspace& ws, State& x, double t,
                           const StaticOptions& options) {
  const StateLayout& L = m.layout;
  const Unknowns u = unknowns(m);
  const int n = static_cast<int>(u.state_index.size());
  const Rhs rhs(m, scenario, ws);
  for (const Block& b : L.blocks())  // at rest
    if (b.kind == BlockKind::kVelocity) x.segment(b.offset, b.size).setZero();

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
      for (int k = 0; k < nw; ++k) linear.contact_override.push_back(scenario.contact(m, k).secant_at_load(f));
      State trial = x;  // (ws is only a buffer: the Hertz solve below overwrites it)
      try {
        newton_static(m, linear, ws, trial, t, options);
        x = trial;
      } catch (const NumericalError&) {
        // keep x: the Hertz solve below starts cold and reports its own failure
      }
    }
  }
  return newton_static(m, scenario, ws, x, t, options);
}

}  // namespace trackdyn::core
