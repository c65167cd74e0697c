#include "trackdyn/core/tangent.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <functional>
#include <stdexcept>
#include <string_view>

#include "trackdyn/core/model.hpp"
#include "trackdyn/core/substructure.hpp"

namespace trackdyn::core {

namespace {
std::vector<int> dense_blocks(const Model& m) {
  std::vector<int> out;
  for (const auto& sub : m.substructures)
    for (int b : sub->dense_blocks(m)) out.push_back(b);
  return out;
}
}  // namespace

Tangent::Tangent(const Model& m) : Tangent(m.layout, dense_blocks(m)) {}

Tangent::Tangent(const StateLayout& layout, const std::vector<int>& dense_blocks)
    : unknown_(static_cast<std::size_t>(layout.size()), -1), equation_(static_cast<std::size_t>(layout.size()), -1) {
  for (const Block& b : layout.blocks()) {
    if (b.kind == BlockKind::kVelocity) continue;
    const int rate = b.kind == BlockKind::kDisplacement ? layout.blocks()[static_cast<std::size_t>(b.partner)].offset
                                                        : b.offset;
    const bool dense = b.kind == BlockKind::kDisplacement &&
                       std::find(dense_blocks.begin(), dense_blocks.end(), b.offset) != dense_blocks.end();
    for (int i = 0; i < b.size; ++i) {
      const int j = static_cast<int>(state_index_.size());
      state_index_.push_back(b.offset + i);
      rate_index_.push_back(rate + i);
      unknown_[static_cast<std::size_t>(b.offset + i)] = j;
      equation_[static_cast<std::size_t>(rate + i)] = j;
      dense_.push_back(dense ? 1 : 0);
      std::vector<int>& part = dense ? dense_unknowns_ : sparse_unknowns_;
      local_.push_back(static_cast<int>(part.size()));
      part.push_back(j);
    }
  }
  const auto nd = static_cast<Eigen::Index>(dense_unknowns_.size());
  dd_ = Eigen::MatrixXd::Zero(nd, nd);
}

void Tangent::clear() {
  dd_.setZero();
  cuu_.clear();
  cus_.clear();
  csu_.clear();
  ss_.clear();
}

int Tangent::basis_column(const ModalPoint& p) {
  // p's entries are contiguous unknowns of one block; in D its local rows start at `start`
  const int start = local(unknown_of_state(p.q));
  const std::string_view bytes(reinterpret_cast<const char*>(p.phi.data()),
                               static_cast<std::size_t>(p.phi.size()) * sizeof(double));
  const std::size_t key = std::hash<std::string_view>{}(bytes) ^ (static_cast<std::size_t>(start) * 0x9e3779b97f4a7c15ULL);
  std::vector<int>& same = point_index_[key];
  const auto nd = static_cast<Eigen::Index>(dense_unknowns_.size());
  for (int c : same) {
    const Eigen::VectorXd& u = points_[static_cast<std::size_t>(c)];
    if (u.segment(start, p.phi.size()) == p.phi && u.head(start).isZero(0.0) &&
        u.tail(nd - start - p.phi.size()).isZero(0.0))
      return c;
  }
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nd);
  u.segment(start, p.phi.size()) = p.phi;
  points_.push_back(std::move(u));
  same.push_back(static_cast<int>(points_.size()) - 1);
  return static_cast<int>(points_.size()) - 1;
}

void Tangent::add_outer(const ModalPoint& row, const ModalPoint& col, double c) {
  if (row.ground() || col.ground() || c == 0.0) return;
  // The rows of a point are the equations of its velocity block; those of a partnered block have the same local
  // order as its displacements, so a dense point's column of U serves as a row too.
  const int r0 = unknown_of_rate(row.v), c0 = unknown_of_state(col.q);
  if (r0 < 0 || c0 < 0) throw std::logic_error("Tangent: a point outside the static unknowns");
  const bool rd = in_dense(r0), cd = in_dense(c0);
  const Eigen::Index nr = row.phi.size(), nc = col.phi.size();
  if (rd && cd) {
    cuu_.push_back({basis_column(row), basis_column(col), c});
  } else if (rd) {
    const int ip = basis_column(row);
    for (Eigen::Index j = 0; j < nc; ++j)
      if (col.phi[j] != 0.0) cus_.push_back({ip, local(c0 + static_cast<int>(j)), c * col.phi[j]});
  } else if (cd) {
    const int iq = basis_column(col);
    for (Eigen::Index i = 0; i < nr; ++i)
      if (row.phi[i] != 0.0) csu_.push_back({local(r0 + static_cast<int>(i)), iq, c * row.phi[i]});
  } else {
    for (Eigen::Index i = 0; i < nr; ++i) {
      if (row.phi[i] == 0.0) continue;
      const int ri = local(r0 + static_cast<int>(i));
      for (Eigen::Index j = 0; j < nc; ++j)
        if (col.phi[j] != 0.0) ss_.push_back({ri, local(c0 + static_cast<int>(j)), c * row.phi[i] * col.phi[j]});
    }
  }
}

void Tangent::add_spring(const ModalPoint& a, const ModalPoint& b, double k) {
  spring_outer_products(a, b, [&](const ModalPoint& p, const ModalPoint& q, double s) { add_outer(p, q, -k * s); });
}

void Tangent::add_coupling(const ModalPoint& a1, const ModalPoint& b1, const ModalPoint& a2, const ModalPoint& b2,
                           double c) {
  coupling_outer_products(a1, b1, a2, b2,
                          [&](const ModalPoint& p, const ModalPoint& q, double s) { add_outer(p, q, c * s); });
}

void Tangent::add(int rate, int state, double value) {
  if (value == 0.0) return;
  const int r = unknown_of_rate(rate), c = unknown_of_state(state);
  if (r < 0 || c < 0) throw std::logic_error("Tangent::add: an entry outside the static unknowns");
  if (in_dense(r) && in_dense(c)) dd_(local(r), local(c)) += value;
  else if (!in_dense(r) && !in_dense(c)) ss_.push_back({local(r), local(c), value});
  else throw std::logic_error("Tangent::add: an entry between a dense and a sparse block (use add_outer)");
}

void Tangent::add_block(int rate, int state, const Eigen::Ref<const Eigen::MatrixXd>& block) {
  for (Eigen::Index j = 0; j < block.cols(); ++j)
    for (Eigen::Index i = 0; i < block.rows(); ++i)
      add(rate + static_cast<int>(i), state + static_cast<int>(j), block(i, j));
}

void Tangent::split(const Eigen::VectorXd& v, Eigen::VectorXd& d, Eigen::VectorXd& s) const {
  d.resize(static_cast<Eigen::Index>(dense_unknowns_.size()));
  s.resize(static_cast<Eigen::Index>(sparse_unknowns_.size()));
  for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = v[dense_unknowns_[static_cast<std::size_t>(i)]];
  for (Eigen::Index i = 0; i < s.size(); ++i) s[i] = v[sparse_unknowns_[static_cast<std::size_t>(i)]];
}

void Tangent::join(const Eigen::VectorXd& d, const Eigen::VectorXd& s, Eigen::VectorXd& v) const {
  v.resize(size());
  for (Eigen::Index i = 0; i < d.size(); ++i) v[dense_unknowns_[static_cast<std::size_t>(i)]] = d[i];
  for (Eigen::Index i = 0; i < s.size(); ++i) v[sparse_unknowns_[static_cast<std::size_t>(i)]] = s[i];
}

Eigen::MatrixXd Tangent::basis() const {
  Eigen::MatrixXd u(static_cast<Eigen::Index>(dense_unknowns_.size()), static_cast<Eigen::Index>(points_.size()));
  for (std::size_t c = 0; c < points_.size(); ++c) u.col(static_cast<Eigen::Index>(c)) = points_[c];
  return u;
}

namespace {

using Sparse = Eigen::SparseMatrix<double>;

template <class T>
Sparse sparse(Eigen::Index rows, Eigen::Index cols, const std::vector<T>& entries) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(entries.size());
  for (const T& e : entries) t.emplace_back(e.row, e.col, e.value);
  Sparse s(rows, cols);
  s.setFromTriplets(t.begin(), t.end());
  return s;
}

}  // namespace

Eigen::VectorXd Tangent::multiply(const Eigen::VectorXd& dq) const {
  const auto ns = static_cast<Eigen::Index>(sparse_unknowns_.size());
  const auto m = static_cast<Eigen::Index>(points_.size());
  Eigen::VectorXd qd, qs;
  split(dq, qd, qs);
  const Eigen::MatrixXd u = basis();
  const Eigen::VectorXd y = u.transpose() * qd;
  const Eigen::VectorXd yd = dd_ * qd + u * (sparse(m, m, cuu_) * y + sparse(m, ns, cus_) * qs);
  const Eigen::VectorXd ys = sparse(ns, m, csu_) * y + sparse(ns, ns, ss_) * qs;
  Eigen::VectorXd out;
  join(yd, ys, out);
  return out;
}

Eigen::MatrixXd Tangent::dense() const {
  const auto nd = static_cast<Eigen::Index>(dense_unknowns_.size());
  const auto ns = static_cast<Eigen::Index>(sparse_unknowns_.size());
  const auto m = static_cast<Eigen::Index>(points_.size());
  const Eigen::MatrixXd u = basis();
  const Eigen::MatrixXd jdd = dd_ + u * Eigen::MatrixXd(sparse(m, m, cuu_)) * u.transpose();
  const Eigen::MatrixXd jds = u * Eigen::MatrixXd(sparse(m, ns, cus_));
  const Eigen::MatrixXd jsd = Eigen::MatrixXd(sparse(ns, m, csu_)) * u.transpose();
  const Eigen::MatrixXd jss = sparse(ns, ns, ss_);
  Eigen::MatrixXd out(size(), size());
  for (Eigen::Index i = 0; i < nd; ++i)
    for (Eigen::Index j = 0; j < nd; ++j) out(dense_unknowns_[i], dense_unknowns_[j]) = jdd(i, j);
  for (Eigen::Index i = 0; i < nd; ++i)
    for (Eigen::Index j = 0; j < ns; ++j) out(dense_unknowns_[i], sparse_unknowns_[j]) = jds(i, j);
  for (Eigen::Index i = 0; i < ns; ++i)
    for (Eigen::Index j = 0; j < nd; ++j) out(sparse_unknowns_[i], dense_unknowns_[j]) = jsd(i, j);
  for (Eigen::Index i = 0; i < ns; ++i)
    for (Eigen::Index j = 0; j < ns; ++j) out(sparse_unknowns_[i], sparse_unknowns_[j]) = jss(i, j);
  return out;
}

bool Tangent::solve(const Eigen::VectorXd& b, Eigen::VectorXd& dq) const {
  const auto nd = static_cast<Eigen::Index>(dense_unknowns_.size());
  const auto ns = static_cast<Eigen::Index>(sparse_unknowns_.size());
  const auto m = static_cast<Eigen::Index>(points_.size());
  Eigen::VectorXd bd, bs;
  split(b, bd, bs);
  const Eigen::MatrixXd u = nd > 0 ? basis() : Eigen::MatrixXd();  // (once: both halves below use it)
  // S first: X = J_SS^-1 [C_SU | b_S]
  Eigen::MatrixXd x_s = Eigen::MatrixXd::Zero(ns, m + 1);
  if (ns > 0) {
    Eigen::SparseLU<Sparse, Eigen::COLAMDOrdering<int>> lu;
    lu.compute(sparse(ns, ns, ss_));
    if (lu.info() != Eigen::Success) return false;
    for (const Triplet& e : csu_) x_s(e.row, e.col) += e.value;
    x_s.col(m) = bs;
    x_s = lu.solve(x_s).eval();
    if (lu.info() != Eigen::Success) return false;
  }
  Eigen::VectorXd dd = Eigen::VectorXd::Zero(nd);
  if (nd > 0) {
    // C_US X: the sparse unknowns' answer seen from the points
    Eigen::MatrixXd y = ns > 0 ? Eigen::MatrixXd(sparse(m, ns, cus_) * x_s) : Eigen::MatrixXd::Zero(m, m + 1);
    Eigen::MatrixXd c = -y.leftCols(m);
    for (const Triplet& e : cuu_) c(e.row, e.col) += e.value;
    Eigen::MatrixXd schur = dd_;
    const Eigen::MatrixXd uc = u * c;
    schur.noalias() += uc * u.transpose();
    const Eigen::VectorXd rhs = bd - u * y.col(m);
    dd = schur.partialPivLu().solve(rhs);
    if (!dd.allFinite()) return false;
  }
  Eigen::VectorXd ds = Eigen::VectorXd::Zero(ns);
  if (ns > 0) {
    ds = x_s.col(m);
    if (nd > 0) ds.noalias() -= x_s.leftCols(m) * (u.transpose() * dd);
  }
  join(dd, ds, dq);
  return dq.allFinite();
}

}  // namespace trackdyn::core
