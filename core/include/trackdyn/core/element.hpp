#pragma once
// Elements: what couples the substructures (rails, sleepers, the vehicle, the fixed ground). One class per kind
// of element holds the laws of all its instances and supplies, to every algorithm that needs it:
//   add_forces              the right-hand side: its forces into the substructures' modal force accumulators
//                           (Workspace::force) and the rates of its own internal states; project_forces, after
//                           every element's add_forces, for point forces another element may still change;
//   add_tangent             the static Newton (and Jacobian products): d(rates)/d(displacements, first-order
//                           states) of its forces at x, from the same laws as add_forces (tangent.hpp);
//   stiffest_rate           the stability estimate: the largest rate its stiffest admissible tangent can give;
//   add_dynamic_stiffness   the receptance: its linearised complex stiffness in the track's modal coordinates;
//   stored_energy,
//   dissipated_power        the energy balance;
//   validate                its own parameters (called by build_model, so by `run` and `check`);
//   open_output             its own datasets of the run file (part_output.hpp);
//   residual_scales         for internal states only: what turns their rates into forces (static solver).
// The static solver solves the right-hand side's equilibrium (static_solver.hpp) with the assembled tangents.
// The model's elements are evaluated in order (Model::elements): the wheel–rail contact reads and updates the
// pads' spring parts (the residual cross terms), so it follows the pads. An element takes the Model and the
// Scenario as arguments and holds no pointer into them, so a Model stays copyable.
// Adding an element: one class deriving from Element, appended to Model::elements (see tests/sim/test_toy_element
// for a linear spring between a rail point and a sleeper).
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "trackdyn/contact/railpad.hpp"
#include "trackdyn/core/part_output.hpp"
#include "trackdyn/core/state_layout.hpp"

namespace trackdyn::core {

struct Model;
struct Scenario;
struct Workspace;
class Tangent;
using State = Eigen::VectorXd;

/// A point of a mass-normalised modal substructure (a rail, a sleeper): its displacement is phi . q and a force F
/// there adds phi F to the substructure's modal forces. A point without a block is the fixed ground.
struct ModalPoint {
  int q = -1;           ///< state offset of the substructure's displacement block; -1: the fixed ground
  int v = -1;           ///< state offset of its velocity block
  Eigen::VectorXd phi;  ///< mode values at the point [1/sqrt(kg)]

  bool ground() const { return q < 0; }
  double displacement(const State& x) const {  ///< [m], z down
    return ground() ? 0.0 : phi.dot(x.segment(q, phi.size()));
  }
  double velocity(const State& x) const {  ///< [m/s]
    return ground() ? 0.0 : phi.dot(x.segment(v, phi.size()));
  }
  /// Adds a force f [N] (z down) at the point to the modal forces `force` (indexed like the state: the rows of
  /// the substructure's velocity block, Workspace::force).
  void add_force(double f, Eigen::VectorXd& force) const {
    if (!ground()) force.segment(v, phi.size()).noalias() += phi * f;
  }
};

/// A spring between points a and b as outer products: (p_a − p_b)(p_a − p_b)^T = Σ_ij s_i s_j p_i p_j^T with
/// s = (1, −1); calls outer(p_i, p_j, s_i s_j) for each of the four (DynamicStiffness, Tangent).
template <class Outer>
void spring_outer_products(const ModalPoint& a, const ModalPoint& b, Outer&& outer) {
  const ModalPoint* p[2] = {&a, &b};
  const double sign[2] = {1.0, -1.0};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) outer(*p[i], *p[j], sign[i] * sign[j]);
}
/// The symmetric coupling of two springs' compressions d_1 = p_a1 − p_b1, d_2 = p_a2 − p_b2 as outer products:
/// d_1 d_2^T + d_2 d_1^T; calls outer(row point, column point, sign) for each of the eight.
template <class Outer>
void coupling_outer_products(const ModalPoint& a1, const ModalPoint& b1, const ModalPoint& a2, const ModalPoint& b2,
                             Outer&& outer) {
  const ModalPoint* p1[2] = {&a1, &b1};
  const ModalPoint* p2[2] = {&a2, &b2};
  const double sign[2] = {1.0, -1.0};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      outer(*p1[i], *p2[j], sign[i] * sign[j]);
      outer(*p2[j], *p1[i], sign[i] * sign[j]);
    }
}

/// The modal point of rail r at x, and of a sleeper's modal block at mode values phi (model.hpp's Model).
ModalPoint rail_point(const Model& m, int rail, double x);
ModalPoint sleeper_point(const Model& m, int sleeper, const Eigen::VectorXd& phi);
/// The two ends of the pad at sleeper i, rail r: the rail above the seat (its precomputed seat modes) and the seat.
ModalPoint rail_seat_point(const Model& m, int sleeper, int rail);
ModalPoint seat_point(const Model& m, int sleeper, int rail);

/// The largest rate an element gives the explicit integrator [1/s] and what sets it (for `check`).
struct StiffestRate {
  double rho = 0.0;
  std::string source;
};

/// The track's linearised dynamic stiffness in modal coordinates at one frequency (receptance): the rows and
/// columns are the entries of the modal displacement blocks of the state (Block::modal), in layout order.
class DynamicStiffness {
 public:
  explicit DynamicStiffness(const StateLayout& layout);
  int size() const { return static_cast<int>(matrix_.rows()); }
  /// The row of state index i; -1 when i is not a modal displacement.
  int row(int state_index) const { return row_[static_cast<std::size_t>(state_index)]; }
  /// K += kappa (p_a − p_b)(p_a − p_b)^T: a spring of complex stiffness kappa [N/m] between two points (either may
  /// be the ground).
  void add_spring(const ModalPoint& a, const ModalPoint& b, std::complex<double> kappa);
  /// K += c (d_1 d_2^T + d_2 d_1^T), d_1 = p_a1 − p_b1, d_2 = p_a2 − p_b2: a symmetric coupling between two
  /// springs' compressions (the pad-to-pad residual cross terms).
  void add_coupling(const ModalPoint& a1, const ModalPoint& b1, const ModalPoint& a2, const ModalPoint& b2,
                    std::complex<double> c);
  Eigen::MatrixXcd& matrix() { return matrix_; }
  const Eigen::MatrixXcd& matrix() const { return matrix_; }
  /// p^T v for v indexed by this matrix's rows (0 for the ground): the displacement at p of a solution v.
  std::complex<double> dot(const ModalPoint& p, const Eigen::VectorXcd& v) const;
  /// v += f p: a force f at p into a load vector indexed by this matrix's rows.
  void add_force(const ModalPoint& p, std::complex<double> f, Eigen::VectorXcd& v) const;

 private:
  /// K += c p q^T on the rows of p and the columns of q (nothing when either is the ground).
  void add_outer(const ModalPoint& p, const ModalPoint& q, std::complex<double> c);
  std::vector<int> row_;
  Eigen::MatrixXcd matrix_;
};

/// What a linearisation about the track's self-weight state knows (receptance.hpp's self_weight_contact): the
/// closed bed points and each rail seat's pad law in series with r0 (k_s, c_s: contact::series_pad).
struct Linearisation {
  std::vector<std::vector<bool>> closed;  ///< per sleeper and bed point: the ballast carries load
  std::vector<contact::SeriesPad> pads;   ///< per rail seat (2 i + r)
};

class Element {
 public:
  virtual ~Element() = default;
  /// What it is, for messages: "railpad", "support stack", ...
  virtual std::string name() const = 0;
  /// Adds its forces at state x, time t to ws.force (and what it reports to the workspace's named buffers), and
  /// writes the rates of its internal states into dxdt. Allocation-free.
  virtual void add_forces(const Model& m, const Scenario& s, const State& x, double t, Workspace& ws,
                          State& dxdt) const = 0;
  /// Called after every element's add_forces: projects point forces that another element may still have changed
  /// onto the modal forces (the pads, which the wheels' residual cross terms load), in one product per body.
  /// Nothing for an element that projected its forces in add_forces.
  virtual void project_forces(const Model& /*m*/, Workspace& /*ws*/) const {}
  /// Adds d(rates)/d(unknowns) of its forces and of its internal states' rates at x, t to J (tangent.hpp); ws
  /// holds the right-hand side's buffers at x (it was called at x). Velocities enter only through the branch a
  /// law takes (a contact's opening); the unknowns are displacements and first-order states.
  virtual void add_tangent(const Model& m, const Scenario& s, const State& x, double t, const Workspace& ws,
                           Tangent& J) const = 0;
  /// Its stiffest admissible tangent as a rate [1/s] (gaps closed, Hertz at the largest expected load, the
  /// steepest segment of a curve), measured against the modal masses at its points.
  virtual StiffestRate stiffest_rate(const Model& m, const Scenario& s) const = 0;
  /// Adds its complex stiffness at circular frequency omega [rad/s], linearised as `lin` says, to k.
  virtual void add_dynamic_stiffness(const Model& m, double omega, const Linearisation& lin,
                                     DynamicStiffness& k) const = 0;
  /// Strain energy [J] at x; the workspace holds the forces at x (the right-hand side was called at x).
  virtual double stored_energy(const Model& m, const Scenario& s, const Workspace& ws, const State& x) const = 0;
  /// Power dissipated [W] at x (workspace as for stored_energy).
  virtual double dissipated_power(const Model& m, const Scenario& s, const Workspace& ws, const State& x) const = 0;
  /// For an element with internal first-order states: writes, for each of them, the factor that turns its rate
  /// into a force [N] (static solver). Nothing without internal states.
  virtual void residual_scales(const Model& /*m*/, Eigen::VectorXd& /*scale*/) const {}
  /// The receptance's structured solve (receptance.hpp) knows this element's equations; any other element makes
  /// it use the general assembled solve, which only needs add_dynamic_stiffness.
  virtual bool in_structured_receptance() const { return false; }
  /// Every problem with its parameters, each "what: expected ..., got ...".
  virtual std::vector<std::string> validate(const Model& m) const = 0;
  /// Its datasets of the run file, opened on h5 (part_output.hpp); nullptr when it stores nothing.
  virtual PartOutputPtr open_output(const Model& /*m*/, H5Writer& /*h5*/) const { return nullptr; }
};

using ElementList = std::vector<std::shared_ptr<const Element>>;

/// The built-in elements of a track, in the order the right-hand side needs them: railpads, wheel–rail contact,
/// support stacks (core/src/elements/).
ElementList builtin_elements();

}  // namespace trackdyn::core
