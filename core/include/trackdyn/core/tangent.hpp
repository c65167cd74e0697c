#pragma once
// The tangent of the static equations: J = d(rates)/d(unknowns) at a state x, assembled from every substructure's
// and element's own contribution (Substructure::add_tangent, Element::add_tangent), for the static Newton
// (static_solver.cpp) and for Jacobian products (the stability estimate may use multiply()).
//
// The unknowns are the displacement and first-order blocks of the layout, in layout order; each one's equation is
// the rate of its velocity partner (an acceleration, or a modal force per unit modal mass) or its own rate (an
// interface node). A force f at a ModalPoint p adds phi_p f to the rates of p's velocity block, and p's displacement
// is phi_p . q, so an element's force law gives outer products of points:
//   a spring k between points a, b (force k (u_a − u_b) pushing a up, b down):  J += −k d d^T,  d = p_a − p_b.
// Storage follows the track's structure. The blocks a substructure calls dense (Substructure::dense_blocks: the
// rails, whose every point spans all their modes) are the unknowns D; everything else (sleepers, nodes, vehicle)
// is sparse, S. Outer products that touch D are kept in a basis of point vectors U (one column per distinct point:
// the rail seats and the wheels), J_DD = J_DD,direct + U C_UU U^T, J_DS = U C_US, J_SD = C_SU U^T, so a pad adds a
// handful of numbers and not a 252 x 252 block. Likewise an outer product between two S points whose unknowns do
// not overlap (a pad pair's two sleepers, a wheel and the sleepers under it) is kept in a basis W of S points:
// J_SS = B + W G W^T, B the direct entries and the outer products within one body, so B is block-diagonal (one
// block per sleeper with its nodes, one for the vehicle). solve() eliminates S block by block,
//   J_SS^-1 = E − E W G (I + W^T E W G)^-1 W^T E,  E = B^-1 (dense LU per block),
// so C_US J_SS^-1 C_SU is products of small blocks and one sparse LU of the order of the points, and then solves the
// Schur complement onto the rail modes, J_DD − J_DS J_SS^-1 J_SD = J_DD,direct + U (C_UU − C_US J_SS^-1 C_SU) U^T,
// densely. Where a block of B cannot be factored (a body that only its couplings hold) or the answer fails the
// check J dq = b, the whole of J_SS is factored by one sparse LU (COLAMD) instead.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <unordered_map>
#include <vector>

#include "trackdyn/core/element.hpp"
#include "trackdyn/core/state_layout.hpp"

namespace trackdyn::core {

class Tangent {
 public:
  /// The model's partition: its substructures' dense_blocks are D.
  explicit Tangent(const Model& m);
  /// dense_blocks: the state offsets of the displacement blocks in D (tests compare partitions).
  Tangent(const StateLayout& layout, const std::vector<int>& dense_blocks);

  /// The number of unknowns (and equations).
  int size() const { return static_cast<int>(state_index_.size()); }
  /// The state index of unknown j, and the index in dxdt of its equation.
  int state_index(int j) const { return state_index_[static_cast<std::size_t>(j)]; }
  int rate_index(int j) const { return rate_index_[static_cast<std::size_t>(j)]; }
  /// Zeroes every entry (the point basis is kept: the same points come back at the next state).
  void clear();

  /// J += c phi_row phi_col^T: rates of row's velocity block (row.v; for a first-order state its own index) by
  /// displacements of col's block (col.q). Nothing when either is the ground.
  void add_outer(const ModalPoint& row, const ModalPoint& col, double c);
  /// J += −k d d^T, d = p_a − p_b: a spring k [N/m] between two points (either may be the ground).
  void add_spring(const ModalPoint& a, const ModalPoint& b, double k);
  /// J += c (d_1 d_2^T + d_2 d_1^T), d_1 = p_a1 − p_b1, d_2 = p_a2 − p_b2: a coupling between two springs'
  /// compressions (the pad-to-pad residual cross terms).
  void add_coupling(const ModalPoint& a1, const ModalPoint& b1, const ModalPoint& a2, const ModalPoint& b2,
                    double c);
  /// J(rate, state) += value: one entry, by the index in dxdt of the equation and the state index of the unknown.
  void add(int rate, int state, double value);
  /// J(rate + i, state + j) += block(i, j): a dense block of entries (a sleeper's bed stiffness, the vehicle's K).
  void add_block(int rate, int state, const Eigen::Ref<const Eigen::MatrixXd>& block);

  /// J dq, dq indexed by the unknowns.
  Eigen::VectorXd multiply(const Eigen::VectorXd& dq) const;
  /// The whole J, densely (tests and messages).
  Eigen::MatrixXd dense() const;

  /// How solve() found dq: the block elimination of S, or (where that does not apply) one sparse LU of J_SS.
  enum class SolveMethod { kBlocks, kSparseLU };
  /// Solves J dq = b (both indexed by the unknowns). False when a factorization meets a zero pivot or dq is not
  /// finite (a body or mode without support). *used (when given) says which method gave dq.
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& dq, SolveMethod* used = nullptr) const;

 private:
  struct Triplet {
    int row, col;
    double value;
  };
  /// The index in U of the point (registered on first use); -1 for a point outside D.
  int basis_column(const ModalPoint& p);
  int unknown_of_state(int state) const { return unknown_[static_cast<std::size_t>(state)]; }
  int unknown_of_rate(int rate) const { return equation_[static_cast<std::size_t>(rate)]; }
  /// Local index in D or S of unknown j.
  int local(int j) const { return local_[static_cast<std::size_t>(j)]; }
  bool in_dense(int j) const { return dense_[static_cast<std::size_t>(j)]; }
  Eigen::MatrixXd basis() const;
  /// The index in W of the S point with local entries start .. start + phi.size() − 1 (registered on first use).
  int sparse_point(int start, const Eigen::VectorXd& phi);
  /// The entries of J_SS: the direct ones and those of W G W^T.
  std::vector<Triplet> all_ss() const;
  /// J dq = b by block elimination of S (false where it does not apply: see above), and by one sparse LU of J_SS.
  bool solve_blocks(const Eigen::VectorXd& b, Eigen::VectorXd& dq) const;
  bool solve_sparse_lu(const Eigen::VectorXd& b, Eigen::VectorXd& dq) const;
  /// The D part of the solve, given y = C_US J_SS^-1 [C_SU | b_S] (m x (m + 1)): dd.
  bool solve_dense(const Eigen::VectorXd& bd, const Eigen::MatrixXd& y, const Eigen::MatrixXd& u,
                   Eigen::VectorXd& dd) const;
  /// v (indexed by the unknowns) split into its D and S parts (local order), and joined back.
  void split(const Eigen::VectorXd& v, Eigen::VectorXd& d, Eigen::VectorXd& s) const;
  void join(const Eigen::VectorXd& d, const Eigen::VectorXd& s, Eigen::VectorXd& v) const;

  std::vector<int> state_index_, rate_index_;
  std::vector<int> unknown_, equation_;  ///< per state index: its unknown, the unknown whose equation it is (-1)
  std::vector<int> local_;
  std::vector<char> dense_;
  std::vector<int> dense_unknowns_, sparse_unknowns_;  ///< local index -> unknown

  Eigen::MatrixXd dd_;                   ///< J_DD,direct (nD x nD)
  std::vector<Eigen::VectorXd> points_;  ///< the columns of U, in D's local rows
  std::unordered_map<std::size_t, std::vector<int>> point_index_;
  std::vector<Triplet> cuu_, cus_, csu_, ss_;
  struct SparsePoint {
    int start;
    Eigen::VectorXd phi;
  };
  std::vector<SparsePoint> spoints_;  ///< the columns of W, in S's local rows
  std::unordered_map<std::size_t, std::vector<int>> spoint_index_;
  std::vector<Triplet> gww_;  ///< G: (row point in W, column point in W, c)
};

}  // namespace trackdyn::core
