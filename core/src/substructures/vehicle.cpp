// The vehicle: lumped masses and suspensions in physical coordinates (blocks vehicle.q/v, vehicle/), loaded by the
// wheel–rail contact forces: q' = v, M v' = −K q − D v + weights + wheel forces (VehicleModel::accelerations).
#include "../builtin_parts.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/scenario.hpp"
#include "trackdyn/core/tangent.hpp"

namespace trackdyn::core {

namespace {

/// /vehicle/position (the leading wheelset's x; in a static analysis it is the record coordinate itself),
/// /vehicle/displacement and /vehicle/rotation (its coordinates by unit: m and rad, named by the coordinates
/// translation_dof and rotation_dof) and their rates /vehicle/velocity and /vehicle/angular_velocity.
class VehicleOutput final : public PartOutput {
 public:
  VehicleOutput(const Model& m, H5Writer& h5) : h5_(h5) {
    const std::vector<std::string>& names = m.vehicle->dof_names();
    std::vector<std::string> translation, rotation;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const bool rotates = ends_with(names[i], ".pitch") || ends_with(names[i], ".roll");
      (rotates ? rotation : translation).push_back(names[i]);
      (rotates ? rotation_dofs_ : translation_dofs_).push_back(static_cast<int>(i));
    }
    if (h5.record_dimension() != "position") position_ = h5.create_series("/vehicle/position", {}, "m");
    h5.define_coordinate("translation_dof", translation, "vehicle coordinate (body.bounce): a translation");
    displacement_ = h5.create_series("/vehicle/displacement", {translation.size()}, "m", {"translation_dof"});
    velocity_ = h5.create_series("/vehicle/velocity", {translation.size()}, "m/s", {"translation_dof"});
    if (!rotation.empty()) {
      h5.define_coordinate("rotation_dof", rotation, "vehicle coordinate (body.pitch, body.roll): a rotation");
      rotation_ = h5.create_series("/vehicle/rotation", {rotation.size()}, "rad", {"rotation_dof"});
      rotation_velocity_ = h5.create_series("/vehicle/angular_velocity", {rotation.size()}, "rad/s",
                                            {"rotation_dof"});
    }
    buf_.resize(names.size() + 1);
  }
  void record(const Model& m, const Scenario& s, double t, const State& x, const State&,
              const Workspace&) override {
    if (position_ >= 0) {
      const double position = s.wheelset_position(m, 0, t);
      h5_.append(position_, &position);
    }
    const StateLayout& L = m.layout;
    append(displacement_, x, L.vehicle_q(), translation_dofs_);
    append(velocity_, x, L.vehicle_v(), translation_dofs_);
    if (rotation_ >= 0) {
      append(rotation_, x, L.vehicle_q(), rotation_dofs_);
      append(rotation_velocity_, x, L.vehicle_v(), rotation_dofs_);
    }
  }

 private:
  static bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  void append(int series, const State& x, int offset, const std::vector<int>& dofs) {
    for (std::size_t k = 0; k < dofs.size(); ++k) buf_[k] = x[offset + dofs[k]];
    h5_.append(series, buf_.data());
  }

  H5Writer& h5_;
  int position_ = -1, displacement_ = -1, velocity_ = -1, rotation_ = -1, rotation_velocity_ = -1;
  std::vector<int> translation_dofs_, rotation_dofs_;  ///< each dataset's columns: positions in the vehicle block
  std::vector<double> buf_;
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
