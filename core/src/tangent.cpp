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
  gww_.clear();
}

int Tangent::sparse_point(int start, const Eigen::VectorXd& phi) {
  const std::string_view bytes(reinterpret_cast<const char*>(phi.data()),
                               static_cast<std::size_t>(phi.size()) * sizeof(double));
  const std::size_t key = std::hash<std::string_view>{}(bytes) ^ (static_cast<std::size_t>(start) * 0x9e3779b97f4a7c15ULL);
  std::vector<int>& same = spoint_index_[key];
  for (int c : same) {
    const SparsePoint& w = spoints_[static_cast<std::size_t>(c)];
    if (w.start == start && w.phi.size() == phi.size() && w.phi == phi) return c;
  }
  spoints_.push_back({start, phi});
  same.push_back(static_cast<int>(spoints_.size()) - 1);
  return static_cast<int>(spoints_.size()) - 1;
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
    // Two bodies (unknowns that do not overlap): a coupling in W; within one body: direct entries of B.
    const int rs = local(r0), cs = local(c0);
    if (rs + nr <= cs || cs + nc <= rs) {
      gww_.push_back({sparse_point(rs, row.phi), sparse_point(cs, col.phi), c});
      return;
    }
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

std::vector<Tangent::Triplet> Tangent::all_ss() const {
  std::vector<Triplet> out = ss_;
  for (const Triplet& g : gww_) {
    const SparsePoint& a = spoints_[static_cast<std::size_t>(g.row)];
    const SparsePoint& b = spoints_[static_cast<std::size_t>(g.col)];
    for (Eigen::Index i = 0; i < a.phi.size(); ++i) {
      if (a.phi[i] == 0.0) continue;
      for (Eigen::Index j = 0; j < b.phi.size(); ++j)
        if (b.phi[j] != 0.0)
          out.push_back({a.start + static_cast<int>(i), b.start + static_cast<int>(j), g.value * a.phi[i] * b.phi[j]});
    }
  }
  return out;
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
  const Eigen::VectorXd ys = sparse(ns, m, csu_) * y + sparse(ns, ns, all_ss()) * qs;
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
  const Eigen::MatrixXd jss = sparse(ns, ns, all_ss());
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

bool Tangent::solve(const Eigen::VectorXd& b, Eigen::VectorXd& dq, SolveMethod* used) const {
  if (solve_blocks(b, dq)) {
    // The block elimination trusts each block's LU and the Woodbury correction; its answer is kept where
    // J dq = b holds to 1e-9 of |b| (round-off on the bench cases: 1e-16 to 1e-11), else one sparse LU decides.
    const double big = b.cwiseAbs().maxCoeff();
    if ((multiply(dq) - b).cwiseAbs().maxCoeff() <= 1e-9 * big) {
      if (used) *used = SolveMethod::kBlocks;
      return true;
    }
  }
  if (used) *used = SolveMethod::kSparseLU;
  return solve_sparse_lu(b, dq);
}

bool Tangent::solve_dense(const Eigen::VectorXd& bd, const Eigen::MatrixXd& y, const Eigen::MatrixXd& u,
                          Eigen::VectorXd& dd) const {
  const auto m = static_cast<Eigen::Index>(points_.size());
  Eigen::MatrixXd c = -y.leftCols(m);
  for (const Triplet& e : cuu_) c(e.row, e.col) += e.value;
  Eigen::MatrixXd schur = dd_;
  const Eigen::MatrixXd uc = u * c;
  schur.noalias() += uc * u.transpose();
  const Eigen::VectorXd rhs = bd - u * y.col(m);
  dd = schur.partialPivLu().solve(rhs);
  return dd.allFinite();
}

bool Tangent::solve_sparse_lu(const Eigen::VectorXd& b, Eigen::VectorXd& dq) const {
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
    lu.compute(sparse(ns, ns, all_ss()));
    if (lu.info() != Eigen::Success) return false;
    for (const Triplet& e : csu_) x_s(e.row, e.col) += e.value;
    x_s.col(m) = bs;
    x_s = lu.solve(x_s).eval();
    if (lu.info() != Eigen::Success) return false;
  }
  Eigen::VectorXd dd = Eigen::VectorXd::Zero(nd);
  if (nd > 0) {
    // C_US X: the sparse unknowns' answer seen from the points
    const Eigen::MatrixXd y = ns > 0 ? Eigen::MatrixXd(sparse(m, ns, cus_) * x_s) : Eigen::MatrixXd::Zero(m, m + 1);
    if (!solve_dense(bd, y, u, dd)) return false;
  }
  Eigen::VectorXd ds = Eigen::VectorXd::Zero(ns);
  if (ns > 0) {
    ds = x_s.col(m);
    if (nd > 0) ds.noalias() -= x_s.leftCols(m) * (u.transpose() * dd);
  }
  join(dd, ds, dq);
  return dq.allFinite();
}

bool Tangent::solve_blocks(const Eigen::VectorXd& b, Eigen::VectorXd& dq) const {
  const auto nd = static_cast<Eigen::Index>(dense_unknowns_.size());
  const auto ns = static_cast<Eigen::Index>(sparse_unknowns_.size());
  const auto m = static_cast<Eigen::Index>(points_.size());
  const auto p = static_cast<Eigen::Index>(spoints_.size());
  if (ns == 0) return false;
  Eigen::VectorXd bd, bs;
  split(b, bd, bs);

  // The blocks of B: connected sets of S unknowns (union-find over the direct entries).
  std::vector<int> parent(static_cast<std::size_t>(ns));
  for (Eigen::Index i = 0; i < ns; ++i) parent[static_cast<std::size_t>(i)] = static_cast<int>(i);
  auto root = [&parent](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      i = parent[static_cast<std::size_t>(i)];
    }
    return i;
  };
  for (const Triplet& e : ss_) {
    const int a = root(e.row), c = root(e.col);
    if (a != c) parent[static_cast<std::size_t>(std::max(a, c))] = std::min(a, c);
  }
  std::vector<int> block(static_cast<std::size_t>(ns)), pos(static_cast<std::size_t>(ns));
  std::vector<std::vector<int>> members;
  {
    std::vector<int> id(static_cast<std::size_t>(ns), -1);
    for (Eigen::Index i = 0; i < ns; ++i) {
      const int r = root(static_cast<int>(i));
      if (id[static_cast<std::size_t>(r)] < 0) {
        id[static_cast<std::size_t>(r)] = static_cast<int>(members.size());
        members.emplace_back();
      }
      const int k = id[static_cast<std::size_t>(r)];
      block[static_cast<std::size_t>(i)] = k;
      pos[static_cast<std::size_t>(i)] = static_cast<int>(members[static_cast<std::size_t>(k)].size());
      members[static_cast<std::size_t>(k)].push_back(static_cast<int>(i));
    }
  }
  const std::size_t nb = members.size();
  std::vector<Eigen::MatrixXd> bmat(nb);
  for (std::size_t k = 0; k < nb; ++k) {
    const auto s = static_cast<Eigen::Index>(members[k].size());
    bmat[k] = Eigen::MatrixXd::Zero(s, s);
  }
  for (const Triplet& e : ss_)
    bmat[static_cast<std::size_t>(block[static_cast<std::size_t>(e.row)])](pos[static_cast<std::size_t>(e.row)],
                                                                          pos[static_cast<std::size_t>(e.col)]) += e.value;
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> lu(nb);
  for (std::size_t k = 0; k < nb; ++k) {
    lu[k].compute(bmat[k]);
    // a block that only its couplings hold (or nothing): the sparse LU of the whole J_SS decides
    if (!(lu[k].rcond() > 1e-14)) return false;
  }
  // E v, in place
  auto apply_e = [&](Eigen::VectorXd& v) {
    for (std::size_t k = 0; k < nb; ++k) {
      const std::vector<int>& mk = members[k];
      Eigen::VectorXd r(static_cast<Eigen::Index>(mk.size()));
      for (std::size_t i = 0; i < mk.size(); ++i) r[static_cast<Eigen::Index>(i)] = v[mk[i]];
      r = lu[k].solve(r);
      for (std::size_t i = 0; i < mk.size(); ++i) v[mk[i]] = r[static_cast<Eigen::Index>(i)];
    }
  };

  // The columns R = [C_SU | W] and rows L = [C_US ; W^T], each entry filed under its block: global column
  // (row) c < m a point of U, m + q the point q of W.
  struct Entry {
    int local, global;
    double value;
  };
  std::vector<std::vector<Entry>> cols(nb), rows(nb);
  for (const Triplet& e : csu_)
    cols[static_cast<std::size_t>(block[static_cast<std::size_t>(e.row)])].push_back(
        {pos[static_cast<std::size_t>(e.row)], e.col, e.value});
  for (const Triplet& e : cus_)
    rows[static_cast<std::size_t>(block[static_cast<std::size_t>(e.col)])].push_back(
        {pos[static_cast<std::size_t>(e.col)], e.row, e.value});
  for (Eigen::Index q = 0; q < p; ++q) {
    const SparsePoint& w = spoints_[static_cast<std::size_t>(q)];
    for (Eigen::Index i = 0; i < w.phi.size(); ++i) {
      if (w.phi[i] == 0.0) continue;
      const int r = w.start + static_cast<int>(i);
      const std::size_t k = static_cast<std::size_t>(block[static_cast<std::size_t>(r)]);
      cols[k].push_back({pos[static_cast<std::size_t>(r)], static_cast<int>(m + q), w.phi[i]});
      rows[k].push_back({pos[static_cast<std::size_t>(r)], static_cast<int>(m + q), w.phi[i]});
    }
  }
  // A = L E [R | b_S], block by block: (m + p) x (m + p + 1), column m + p the right-hand side.
  const Eigen::Index na = m + p;
  std::vector<Eigen::Triplet<double>> a_t;
  std::vector<int> slot(static_cast<std::size_t>(na), -1);
  for (std::size_t k = 0; k < nb; ++k) {
    const std::vector<int>& mk = members[k];
    const auto s = static_cast<Eigen::Index>(mk.size());
    std::vector<int> cg, rg;  // the block's global columns and rows
    for (const Entry& e : cols[k])
      if (slot[static_cast<std::size_t>(e.global)] < 0) {
        slot[static_cast<std::size_t>(e.global)] = static_cast<int>(cg.size());
        cg.push_back(e.global);
      }
    Eigen::MatrixXd r = Eigen::MatrixXd::Zero(s, static_cast<Eigen::Index>(cg.size()) + 1);
    for (const Entry& e : cols[k]) r(e.local, slot[static_cast<std::size_t>(e.global)]) += e.value;
    for (int g : cg) slot[static_cast<std::size_t>(g)] = -1;
    for (Eigen::Index i = 0; i < s; ++i) r(i, r.cols() - 1) = bs[mk[static_cast<std::size_t>(i)]];
    const Eigen::MatrixXd x = lu[k].solve(r);
    for (const Entry& e : rows[k])
      if (slot[static_cast<std::size_t>(e.global)] < 0) {
        slot[static_cast<std::size_t>(e.global)] = static_cast<int>(rg.size());
        rg.push_back(e.global);
      }
    Eigen::MatrixXd l = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rg.size()), s);
    for (const Entry& e : rows[k]) l(slot[static_cast<std::size_t>(e.global)], e.local) += e.value;
    for (int g : rg) slot[static_cast<std::size_t>(g)] = -1;
    const Eigen::MatrixXd lx = l * x;
    for (Eigen::Index i = 0; i < lx.rows(); ++i) {
      for (Eigen::Index j = 0; j + 1 < lx.cols(); ++j)
        if (lx(i, j) != 0.0) a_t.emplace_back(rg[static_cast<std::size_t>(i)], cg[static_cast<std::size_t>(j)], lx(i, j));
      if (lx(i, lx.cols() - 1) != 0.0) a_t.emplace_back(rg[static_cast<std::size_t>(i)], na, lx(i, lx.cols() - 1));
    }
  }
  Sparse a(na, na + 1);
  a.setFromTriplets(a_t.begin(), a_t.end());
  // Columns of A: [0, m) the points of U, [m, m + p) those of W, m + p = na the right-hand side.
  Eigen::MatrixXd y(m, m + 1);  // C_US J_SS^-1 [C_SU | b_S]
  {
    const Sparse a_u = a.topRows(m);
    Eigen::MatrixXd dense_u(a_u);
    y.leftCols(m) = dense_u.leftCols(m);
    y.col(m) = dense_u.col(na);
  }
  Sparse g(p, p);
  Eigen::SparseLU<Sparse, Eigen::COLAMDOrdering<int>> lu_w;  // M = I + W^T E W G
  if (p > 0) {
    std::vector<Eigen::Triplet<double>> gt;
    for (const Triplet& e : gww_) gt.emplace_back(e.row, e.col, e.value);
    g.setFromTriplets(gt.begin(), gt.end());
    const Sparse a_w = a.bottomRows(p);  // [A_wu | A_ww | A_wb]
    Sparse mw = Sparse(a_w.middleCols(m, p)) * g;
    for (Eigen::Index i = 0; i < p; ++i) mw.coeffRef(i, i) += 1.0;
    mw.makeCompressed();
    lu_w.compute(mw);
    if (lu_w.info() != Eigen::Success) return false;
    // y −= A_uw G M^-1 [A_wu | A_wb]
    Eigen::MatrixXd rhs_w(p, m + 1);
    {
      const Eigen::MatrixXd dw(a_w);
      rhs_w.leftCols(m) = dw.leftCols(m);
      rhs_w.col(m) = dw.col(na);
    }
    const Eigen::MatrixXd z = lu_w.solve(rhs_w);
    if (lu_w.info() != Eigen::Success) return false;
    const Sparse a_uwg = Sparse(Sparse(a.topRows(m)).middleCols(m, p)) * g;
    y.noalias() -= a_uwg * z;
  }
  Eigen::VectorXd dd = Eigen::VectorXd::Zero(nd);
  const Eigen::MatrixXd u = nd > 0 ? basis() : Eigen::MatrixXd();
  if (nd > 0 && !solve_dense(bd, y, u, dd)) return false;
  // ds = J_SS^-1 (b_S − C_SU U^T dd), J_SS^-1 f = e − E W G M^-1 W^T e, e = E f
  Eigen::VectorXd f = bs;
  if (nd > 0 && m > 0) {
    const Eigen::VectorXd ud = u.transpose() * dd;
    for (const Triplet& e : csu_) f[e.row] -= e.value * ud[e.col];
  }
  apply_e(f);
  if (p > 0) {
    Eigen::VectorXd t(p);
    for (Eigen::Index q = 0; q < p; ++q) {
      const SparsePoint& w = spoints_[static_cast<std::size_t>(q)];
      t[q] = w.phi.dot(f.segment(w.start, w.phi.size()));
    }
    const Eigen::VectorXd s = g * Eigen::VectorXd(lu_w.solve(t));
    Eigen::VectorXd h = Eigen::VectorXd::Zero(ns);
    for (Eigen::Index q = 0; q < p; ++q) {
      const SparsePoint& w = spoints_[static_cast<std::size_t>(q)];
      h.segment(w.start, w.phi.size()) += w.phi * s[q];
    }
    apply_e(h);
    f -= h;
  }
  join(dd, f, dq);
  return dq.allFinite();
}

}  // namespace trackdyn::core
