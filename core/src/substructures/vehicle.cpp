// The vehicle: lumped masses and suspensions in physical coordinates (blocks vehicle.q/v, vehicle/), loaded by the
// wheel–rail contact forces: q' = v, M v' = −K q − D v + weights + wheel forces (VehicleModel::accelerations).
#include "../builtin_parts.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/scenario.hpp"
#include "trackdyn/core/tangent.hpp"

namespace trackdyn::core {

namespace {

/// /vehicle/position (the leading wheelset's x), /vehicle/displacement and /vehicle/velocity (its coordinates, named
/// by /vehicle/dof_names).
class VehicleOutput final : public PartOutput {
 public:
  VehicleOutput(const Model& m, H5Writer& h5) : h5_(h5) {
    const hsize_t nd = static_cast<hsize_t>(m.layout.n_vehicle());
    position_ = h5.create_series("/vehicle/position", {}, "m");
    displacement_ = h5.create_series("/vehicle/displacement", {nd}, "m or rad (see dof_names)");
    velocity_ = h5.create_series("/vehicle/velocity", {nd}, "m/s or rad/s (see dof_names)");
  }
  void record(const Model& m, const Scenario& s, double t, const State& x, const State&,
              const Workspace&) override {
    const double position = s.wheelset_position(m, 0, t);
    h5_.append(position_, &position);
    h5_.append(displacement_, x.data() + m.layout.vehicle_q());
    h5_.append(velocity_, x.data() + m.layout.vehicle_v());
  }

 private:
  H5Writer& h5_;
  int position_ = -1, displacement_ = -1, velocity_ = -1;
};

class Vehicle final : public Substructure {
 public:
  std::string name() const override { return "vehicle"; }

  void kinematics(const Model& m, const Scenario&, const State& x, double, Workspace&,
                  State& dxdt) const override {
    const StateLayout& L = m.layout;
    if (m.num_wheelsets() > 0) dxdt.segment(L.vehicle_q(), L.n_vehicle()) = x.segment(L.vehicle_v(), L.n_vehicle());
  }

  void dynamics(const Model& m, const Scenario& s, const State& x, Workspace& w, State& dxdt) const override {
    if (m.num_wheelsets() == 0) return;
    const StateLayout& L = m.layout;
    m.vehicle->accelerations(x.data() + L.vehicle_q(), x.data() + L.vehicle_v(), w.contact_force.data(),
                             dxdt.data() + L.vehicle_v(), s.gravity);
  }

  // d(q'')/dq = −M^-1 K (the wheel forces are the contact's)
  void add_tangent(const Model& m, const Scenario&, const State&, Tangent& J) const override {
    if (m.num_wheelsets() == 0) return;
    const Eigen::MatrixXd k = m.vehicle->mass().cwiseInverse().asDiagonal() * m.vehicle->stiffness();
    J.add_block(m.layout.vehicle_v(), m.layout.vehicle_q(), -k);
  }

  double energy(const Model& m, const State& x) const override {
    if (m.num_wheelsets() == 0) return 0.0;
    const StateLayout& L = m.layout;
    const Eigen::VectorXd q = x.segment(L.vehicle_q(), L.n_vehicle());
    const Eigen::VectorXd v = x.segment(L.vehicle_v(), L.n_vehicle());
    return m.vehicle->kinetic_energy(v) + m.vehicle->potential_energy(q);
  }

  double dissipated_power(const Model& m, const State& x) const override {
    if (m.num_wheelsets() == 0) return 0.0;
    const Eigen::VectorXd v = x.segment(m.layout.vehicle_v(), m.layout.n_vehicle());
    return v.dot(m.vehicle->damping() * v);
  }

  void residual_scales(const Model& m, Eigen::VectorXd& scale) const override {
    if (m.num_wheelsets() > 0) scale.segment(m.layout.vehicle_q(), m.layout.n_vehicle()) = m.vehicle->mass();
  }

  double weight(const Model& m, const Scenario& s) const override {
    return m.vehicle ? m.vehicle->total_vertical_load(s.gravity) : 0.0;
  }

  // The suspension's own modes are slow; the wheel on its contact spring is the contact element's rate.
  StiffestRate highest_rate(const Model&) const override { return {}; }

  void add_dynamic_stiffness(const Model&, double, DynamicStiffness&) const override {}

  PartOutputPtr open_output(const Model& m, H5Writer& h5) const override {
    if (m.num_wheelsets() == 0) return nullptr;
    return std::make_unique<VehicleOutput>(m, h5);
  }
};

}  // namespace

std::shared_ptr<const Substructure> make_vehicle() { return std::make_shared<Vehicle>(); }

}  // namespace trackdyn::core
