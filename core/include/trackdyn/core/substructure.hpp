#pragma once
// Substructures: the bodies whose state the model integrates (the two rails, the sleepers, the vehicle). Each one
// owns its blocks of the state (state_layout.hpp) and supplies:
//   kinematics        the right-hand side's first half: q' = v, its displacements and velocities at the points the
//                     elements need (Workspace), and its modal forces set to its weight;
//   dynamics          the second half: its equations of motion from the forces the elements gathered;
//   energy, power     its kinetic and strain energy and its own (modal, suspension) damping;
//   add_tangent       for the static solver: d(its own rates)/d(its displacements) (tangent.hpp);
//   residual_scales   for the static solver: what turns a residual of its equations into a force;
//   weight            for the static solver's tolerance;
//   highest_rate      for the stability estimate: its highest natural frequency;
//   add_dynamic_stiffness  for the receptance: its modal dynamic stiffness diag(omega_n^2 − omega^2 + i omega c_n);
//   open_output       its own datasets of the run file (part_output.hpp).
// The right-hand side is: every substructure's kinematics, every element's forces (element.hpp), every
// substructure's dynamics. Like elements, a substructure takes the Model as an argument and holds no pointer into
// it.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "trackdyn/core/element.hpp"

namespace trackdyn::core {

class Substructure {
 public:
  virtual ~Substructure() = default;
  virtual std::string name() const = 0;
  virtual void kinematics(const Model& m, const Scenario& s, const State& x, double t, Workspace& ws,
                          State& dxdt) const = 0;
  virtual void dynamics(const Model& m, const Scenario& s, const State& x, Workspace& ws, State& dxdt) const = 0;
  /// Kinetic and strain energy of its own modes or springs [J] (not the potential of its weight).
  virtual double energy(const Model& m, const State& x) const = 0;
  /// Power of its own damping [W].
  virtual double dissipated_power(const Model& m, const State& x) const = 0;
  /// Adds the derivative of its own rates (−ω² of its modes, −M^-1 K of the vehicle) by its displacements at x to J;
  /// the elements add theirs.
  virtual void add_tangent(const Model& m, const Scenario& s, const State& x, Tangent& J) const = 0;
  /// The state offsets of its displacement blocks whose tangent is dense: every point on it spans all its modes
  /// (the rails). The static solve eliminates everything else onto them (tangent.hpp).
  virtual std::vector<int> dense_blocks(const Model& /*m*/) const { return {}; }
  /// Writes, for each entry of its displacement blocks, the factor that turns the residual of its equation into a
  /// force [N] (sqrt of the modal mass; the mass of a physical coordinate).
  virtual void residual_scales(const Model& m, Eigen::VectorXd& scale) const = 0;
  /// Its weight [N] under the scenario's gravity (and any dead load it carries).
  virtual double weight(const Model& m, const Scenario& s) const = 0;
  /// Its highest natural circular frequency [rad/s] (0 when it has no modes of its own).
  virtual StiffestRate highest_rate(const Model& m) const = 0;
  /// Adds its own dynamic stiffness at circular frequency omega [rad/s] (only modal substructures of the track).
  virtual void add_dynamic_stiffness(const Model& m, double omega, DynamicStiffness& k) const = 0;
  /// Its datasets of the run file, opened on h5 (part_output.hpp); nullptr when it stores nothing.
  virtual PartOutputPtr open_output(const Model& /*m*/, H5Writer& /*h5*/) const { return nullptr; }
};

using SubstructureList = std::vector<std::shared_ptr<const Substructure>>;

/// The built-in substructures in the layout's order: the rails, the sleepers, the vehicle (core/src/substructures/).
SubstructureList builtin_substructures();

}  // namespace trackdyn::core
