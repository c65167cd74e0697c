#include "trackdyn/core/element.hpp"

#include "builtin_parts.hpp"
#include "trackdyn/core/model.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/substructure.hpp"

namespace trackdyn::core {

ModalPoint rail_point(const Model& m, int rail, double x) {
  ModalPoint p{m.layout.rail_q(rail), m.layout.rail_v(rail), Eigen::VectorXd(m.rail.size())};
  m.rail.beam->evaluate(x, p.phi.data(), nullptr, nullptr, nullptr);
  return p;
}

ModalPoint sleeper_point(const Model& m, int sleeper, const Eigen::VectorXd& phi) {
  const SleeperSite& site = m.sleepers[static_cast<std::size_t>(sleeper)];
  return {m.layout.sleeper_q() + site.q_offset, m.layout.sleeper_v() + site.q_offset, phi};
}

DynamicStiffness::DynamicStiffness(const StateLayout& layout) : row_(static_cast<std::size_t>(layout.size()), -1) {
  int n = 0;
  for (const Block& b : layout.blocks())
    if (b.kind == BlockKind::kDisplacement && b.modal)
      for (int i = 0; i < b.size; ++i) row_[static_cast<std::size_t>(b.offset + i)] = n++;
  matrix_ = Eigen::MatrixXcd::Zero(n, n);
}

ModalPoint rail_seat_point(const Model& m, int sleeper, int rail) {
  return {m.layout.rail_q(rail), m.layout.rail_v(rail), m.rail.seat_modes.col(sleeper)};
}

ModalPoint seat_point(const Model& m, int sleeper, int rail) {
  const SleeperType& type = m.sleeper_types[m.sleepers[static_cast<std::size_t>(sleeper)].type];
  return sleeper_point(m, sleeper, type.seat.row(rail).transpose());
}

void DynamicStiffness::add_outer(const ModalPoint& p, const ModalPoint& q, std::complex<double> c) {
  if (p.ground() || q.ground()) return;  // each point's modes are contiguous rows
  matrix_.block(row(p.q), row(q.q), p.phi.size(), q.phi.size()) +=
      c * (p.phi * q.phi.transpose()).cast<std::complex<double>>();
}

void DynamicStiffness::add_spring(const ModalPoint& a, const ModalPoint& b, std::complex<double> kappa) {
  spring_outer_products(a, b, [&](const ModalPoint& p, const ModalPoint& q, double s) { add_outer(p, q, kappa * s); });
}

void DynamicStiffness::add_coupling(const ModalPoint& a1, const ModalPoint& b1, const ModalPoint& a2,
                                    const ModalPoint& b2, std::complex<double> c) {
  coupling_outer_products(a1, b1, a2, b2,
                          [&](const ModalPoint& p, const ModalPoint& q, double s) { add_outer(p, q, c * s); });
}

std::complex<double> DynamicStiffness::dot(const ModalPoint& p, const Eigen::VectorXcd& v) const {
  if (p.ground()) return 0.0;
  return p.phi.cast<std::complex<double>>().dot(v.segment(row(p.q), p.phi.size()));  // (phi real: no conjugate)
}

void DynamicStiffness::add_force(const ModalPoint& p, std::complex<double> f, Eigen::VectorXcd& v) const {
  if (!p.ground()) v.segment(row(p.q), p.phi.size()) += f * p.phi.cast<std::complex<double>>();
}

ElementList builtin_elements() { return {make_railpads(), make_wheel_rail_contacts(), make_support_stacks()}; }

SubstructureList builtin_substructures() { return {make_rails(), make_sleepers(), make_vehicle()}; }

void WorkspaceSeries::record(const Model&, const Scenario&, double, const State&, const State&,
                             const Workspace& ws) {
  h5_.append(series_, (ws.*field_).data());
}

}  // namespace trackdyn::core
