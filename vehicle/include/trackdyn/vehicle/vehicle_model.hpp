#pragma once
// Lumped-mass vehicle: rigid bodies (bounce; pitch and roll where they have inertia) joined by linear
// spring-dampers, wheelsets with two wheels. Equation of motion (docs/model.md §3 "Vehicle"; Nielsen & Igeland 1995,
// "Vertical dynamic interaction between train and track - influence of wheel and track imperfections",
// J. Sound Vib. 187(5), §2.1):
//
//   M q'' + D q' + K q = f_g + f_c
//
// Conventions (docs/model.md §2): x forward in the vehicle's own frame, y to the right, z DOWN. The point (x, y) of a body
// with centre x_b moves by  z(x, y) = z_b + y phi - (x - x_b) theta  (roll phi lowers the right side, pitch theta
// raises the front). Rail 0 = left wheel at y = -rail_distance/2, rail 1 = right wheel at y = +rail_distance/2.
// A contact force F >= 0 (compression) pushes the wheel UP: f_c = -F * d z_wheel / d q.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "trackdyn/core/error.hpp"

namespace trackdyn::vehicle {

/// g [m/s^2] used for the weight of every vehicle body (the value of the railway literature).
inline constexpr double kGravity = 9.81;

/// One rigid body of the general model; a wheelset when is_wheelset.
struct Body {
  std::string name;            ///< unique within the vehicle, non-empty
  double mass = 0.0;           ///< m [kg], > 0
  double pitch_inertia = 0.0;  ///< J_y [kg m^2], >= 0; 0: no pitch coordinate; must be 0 for a wheelset
  double roll_inertia = 0.0;   ///< J_x [kg m^2], >= 0; 0: no roll coordinate
  double x = 0.0;              ///< centre of mass in the vehicle frame [m], positive forward, finite
  double load = 0.0;           ///< constant downward force [N], finite; applied even when gravity is off
  bool is_wheelset = false;    ///< a wheelset: two wheels at y = -/+ rail_distance/2, no pitch
  double radius = 0.0;         ///< wheelset rolling radius [m], > 0 for a wheelset (unused otherwise)

  /// Every problem, keys relative to the vehicle table (e.g. "body.carbody.mass").
  std::vector<InputProblem> validate() const;
};

/// Linear spring-damper on the vertical relative displacement of its two attachment points (both at (x, y)).
/// Compression (positive) s = z_upper(x, y) - z_lower(x, y); force on the upper body -k s - c s' (z down), on the
/// lower body +k s + c s'. Potential energy k s^2 / 2.
struct Suspension {
  std::string name;        ///< unique within the vehicle, non-empty
  std::string upper;       ///< name of the upper body
  std::string lower;       ///< name of the lower body, != upper
  double x = 0.0;          ///< attachment in the vehicle frame [m], finite
  double y = 0.0;          ///< lateral attachment [m], finite (acts on roll where a body has it)
  double stiffness = 0.0;  ///< k [N/m], >= 0
  double damping = 0.0;    ///< c [N s/m], >= 0

  std::vector<InputProblem> validate() const;
};

/// The general vehicle description (docs/case-format.md type = "bodies"); builders.hpp produces the common ones.
struct VehicleDescription {
  std::string name;              ///< used as the dof prefix in a train
  double rail_distance = 1.5;    ///< distance between the rails' centre lines [m], > 0
  std::vector<Body> bodies;      ///< at least one wheelset
  std::vector<Suspension> suspensions;

  /// Every problem: each body and suspension, unique names, suspension ends that exist, a wheelset present.
  std::vector<InputProblem> validate() const;
};

/// Coordinates of one body in q (-1 where the body has no such coordinate).
struct BodyDofs {
  int bounce = -1;
  int pitch = -1;
  int roll = -1;
  double x = 0.0;  ///< centre in the model frame (front-most wheelset at x = 0) [m]
};

/// The constant, built model. Coordinates: per body in description order bounce, pitch (if J_y > 0), roll (if
/// J_x > 0); names "<body>.bounce", "<body>.pitch", "<body>.roll". Wheelsets are numbered from the front
/// (index 0 = largest x); all x are shifted so the front-most wheelset is at x = 0 (the others have x < 0).
class VehicleModel {
 public:
  /// Throws InputError with every problem of description.validate().
  explicit VehicleModel(const VehicleDescription& description);

  int num_dofs() const { return static_cast<int>(mass_.size()); }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  int num_wheelsets() const { return static_cast<int>(wheelset_body_.size()); }
  int num_suspensions() const { return static_cast<int>(suspensions_.size()); }
  const std::string& name() const { return name_; }
  double rail_distance() const { return rail_distance_; }

  const std::vector<std::string>& dof_names() const { return dof_names_; }
  int dof_index(const std::string& dof_name) const;  ///< -1 when absent
  int body_index(const std::string& body_name) const;  ///< -1 when absent
  const std::string& body_name(int body) const { return body_names_[body]; }
  const BodyDofs& body_dofs(int body) const { return bodies_[body]; }

  const Eigen::VectorXd& mass() const { return mass_; }          ///< diagonal of M [kg or kg m^2]
  const Eigen::MatrixXd& stiffness() const { return stiffness_; }  ///< K, symmetric PSD
  const Eigen::MatrixXd& damping() const { return damping_; }      ///< D, symmetric PSD
  /// f_g: m g (when gravity) + load on every bounce coordinate; zero on pitch and roll (loads act at the centre).
  const Eigen::VectorXd& gravity_force(bool gravity) const { return gravity ? f_gravity_ : f_load_; }
  /// Sum of the vertical forces of f_g [N] (= the total static wheel load).
  double total_vertical_load(bool gravity) const;

  double wheelset_x(int ws) const { return wheelset_x_[ws]; }  ///< [m], 0 for ws = 0, decreasing
  double wheelset_radius(int ws) const { return wheelset_radius_[ws]; }
  int wheelset_body(int ws) const { return wheelset_body_[ws]; }
  double wheel_y(int rail) const { return rail == 0 ? -0.5 * rail_distance_ : 0.5 * rail_distance_; }

  /// G ((2 nw) x nd): z_wheel = G q, row 2 ws + rail. The contact generalised force is f_c = -G^T F.
  const Eigen::MatrixXd& wheel_matrix() const { return wheel_matrix_; }
  /// z of wheel (ws, rail) [m] = z_w + y_rail phi_w. Also the wheel velocity when given q'.
  double wheel_displacement(const double* q, int ws, int rail) const;
  double wheel_displacement(const Eigen::VectorXd& q, int ws, int rail) const {
    return wheel_displacement(q.data(), ws, rail);
  }
  /// f += -F dz_wheel/dq : a compressive contact force F [N] on wheel (ws, rail) pushes it up.
  void add_wheel_force(int ws, int rail, double force, double* f) const;

  /// z of the point (x, y) of a body [m] (x in the model frame).
  double point_displacement(const Eigen::VectorXd& q, int body, double x, double y) const;
  /// Suspension compression s = z_upper - z_lower at its attachment [m] (rate when given q').
  double suspension_compression(const Eigen::VectorXd& q, int suspension) const;
  /// Suspension force k s + c s' [N], positive in compression.
  double suspension_force(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int suspension) const;
  const std::string& suspension_name(int suspension) const { return suspensions_[suspension].name; }

  /// q'' = M^-1 (f_g + f_c - K q - D q'), wheel_forces[2 ws + rail] = contact force (compression > 0) [N].
  /// No allocation (M is diagonal); q, qd, qdd have num_dofs() entries and qdd must not alias q or qd.
  void accelerations(const double* q, const double* qd, const double* wheel_forces, double* qdd,
                     bool gravity) const;

  double kinetic_energy(const Eigen::VectorXd& qd) const;  ///< q'^T M q' / 2 [J]
  double potential_energy(const Eigen::VectorXd& q) const;  ///< springs only, q^T K q / 2 [J]

 private:
  struct Attachment {
    std::string name;
    int upper = 0;
    int lower = 0;
    double x = 0.0;
    double y = 0.0;
    double stiffness = 0.0;
    double damping = 0.0;
  };
  double point_z(const double* q, int body, double x, double y) const;

  std::string name_;
  double rail_distance_ = 0.0;
  std::vector<std::string> body_names_;
  std::vector<BodyDofs> bodies_;
  std::vector<Attachment> suspensions_;
  std::vector<std::string> dof_names_;
  Eigen::VectorXd mass_;
  Eigen::MatrixXd stiffness_;
  Eigen::MatrixXd damping_;
  Eigen::VectorXd f_gravity_;
  Eigen::VectorXd f_load_;
  std::vector<int> wheelset_body_;
  std::vector<double> wheelset_x_;
  std::vector<double> wheelset_radius_;
  std::vector<int> wheel_bounce_;  ///< per wheelset
  std::vector<int> wheel_roll_;    ///< per wheelset, -1 without roll
  Eigen::MatrixXd wheel_matrix_;
};

}  // namespace trackdyn::vehicle
