#include "trackdyn/core/element.hpp"

#include "builtin_parts.hpp"
#include "trackdyn/core/model.hpp"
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

Eigen::VectorXd DynamicStiffness::vector(const ModalPoint& p) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(size());
  if (!p.ground())
    for (Eigen::Index n = 0; n < p.phi.size(); ++n) out[row(p.q + static_cast<int>(n))] = p.phi[n];
  return out;
}

void DynamicStiffness::add_spring(const ModalPoint& a, const ModalPoint& b, std::complex<double> kappa) {
  // K += kappa d d^T with d = p_a − p_b, written block by block (each point's modes are contiguous rows)
  const ModalPoint* pts[2] = {&a, &b};
  const double sign[2] = {1.0, -1.0};
  for (int i = 0; i < 2; ++i) {
    if (pts[i]->ground()) continue;
    const int ri = row(pts[i]->q);
    for (int j = 0; j < 2; ++j) {
      if (pts[j]->ground()) continue;
      const int rj = row(pts[j]->q);
      matrix_.block(ri, rj, pts[i]->phi.size(), pts[j]->phi.size()) +=
          (kappa * sign[i] * sign[j]) * (pts[i]->phi * pts[j]->phi.transpose()).cast<std::complex<double>>();
    }
  }
}

ElementList builtin_elements() { return {make_railpads(), make_wheel_rail_contacts(), make_support_stacks()}; }

SubstructureList builtin_substructures() { return {make_rails(), make_sleepers(), make_vehicle()}; }

}  // namespace trackdyn::core
