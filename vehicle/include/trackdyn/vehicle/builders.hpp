#pragma once
// Builders of the common vehicle models (docs/case-format.md [vehicle] type = wheelset | bogie | car, and [[train.vehicle]]).
// Each returns the general description; build it with VehicleModel. Each throws InputError with every problem
// of its parameters' validate().
//
// Suspension layout: a spring-damper (k, c) between two bodies of which neither has a roll coordinate is one
// element at y = 0. When either body has a roll coordinate it is split into two elements (k/2, c/2) at
// y = -b/2 (left, ".left") and y = +b/2 (right, ".right"), b = the given lateral spacing (0: the rail distance),
// so that the bounce stiffness stays k and the roll stiffness is 2 (k/2)(b/2)^2 = k b^2 / 4 (the same for c).
// Primary suspension is per wheelset, secondary per bogie (docs/model.md §2).
#include <string>
#include <vector>

#include "trackdyn/core/error.hpp"
#include "trackdyn/vehicle/vehicle_model.hpp"

namespace trackdyn::vehicle {

/// A rigid body of a builder (car body, bogie frame).
struct RigidBodyParams {
  double mass = 0.0;           ///< m [kg], > 0
  double pitch_inertia = 0.0;  ///< J_y [kg m^2], > 0
  double roll_inertia = 0.0;   ///< J_x [kg m^2], >= 0; 0: no roll coordinate

  std::vector<InputProblem> validate(const std::string& key) const;
};

struct WheelsetParams {
  double mass = 0.0;          ///< m_w [kg], > 0
  double radius = 0.0;        ///< rolling radius R [m], > 0
  double roll_inertia = 0.0;  ///< J_w [kg m^2], >= 0; 0: no roll coordinate
  double load = 0.0;          ///< dead load on the wheelset, shared by its two wheels [N], >= 0

  std::vector<InputProblem> validate(const std::string& key) const;
};

struct SuspensionParams {
  double stiffness = 0.0;  ///< k [N/m], >= 0
  double damping = 0.0;    ///< c [N s/m], >= 0

  std::vector<InputProblem> validate(const std::string& key) const;
};

/// "Moving mass with static load": one wheelset carrying a dead load.
struct WheelsetVehicleParams {
  WheelsetParams wheelset;
  double rail_distance = 1.5;  ///< [m], > 0

  std::vector<InputProblem> validate() const;
};

/// A bogie frame on two wheelsets, with the car body's share as a dead load on the frame.
struct BogieParams {
  RigidBodyParams frame;                ///< bounce + pitch (+ roll)
  double frame_load = 0.0;              ///< dead load on the frame (car body as static load) [N], >= 0
  double wheelset_spacing = 0.0;        ///< distance between the wheelset centres 2a [m], > 0
  WheelsetParams wheelset;
  SuspensionParams primary;             ///< per wheelset
  double primary_lateral_spacing = 0.0; ///< b_p [m], >= 0; 0: the rail distance
  double rail_distance = 1.5;           ///< [m], > 0

  std::vector<InputProblem> validate() const;
};

/// A car: car body on two bogies, each on two wheelsets (docs/case-format.md type = "car").
struct CarParams {
  RigidBodyParams carbody;                ///< bounce + pitch (+ roll)
  double carbody_load = 0.0;              ///< payload on the car body [N], >= 0
  RigidBodyParams bogie;                  ///< each bogie frame: bounce + pitch (+ roll)
  double bogie_spacing = 0.0;             ///< distance between the bogie centres 2L [m], > 0
  double wheelset_spacing = 0.0;          ///< distance between the wheelset centres in a bogie 2a [m], > 0,
                                          ///< < bogie_spacing
  WheelsetParams wheelset;
  SuspensionParams primary;               ///< per wheelset
  SuspensionParams secondary;             ///< per bogie
  double primary_lateral_spacing = 0.0;   ///< b_p [m], >= 0; 0: the rail distance
  double secondary_lateral_spacing = 0.0; ///< b_s [m], >= 0; 0: the rail distance
  double rail_distance = 1.5;             ///< [m], > 0

  std::vector<InputProblem> validate() const;
};

/// Body "wheelset1" at x = 0. Dofs: wheelset1.bounce (+ .roll).
VehicleDescription make_wheelset(const WheelsetVehicleParams& params);

/// Bodies "frame" at x = -a, "wheelset1" at 0, "wheelset2" at -2a; suspensions "primary1", "primary2"
/// (split as above when a body has roll).
VehicleDescription make_bogie(const BogieParams& params);

/// Bodies "carbody", "bogie1" (front), "bogie2", "wheelset1".."wheelset4" (from the front); wheelset1 at x = 0,
/// bogie1 at -a, car body at -a - L, bogie2 at -a - 2L. Suspensions "primary1".."primary4" (bogie to wheelset),
/// "secondary1", "secondary2" (car body to bogie).
VehicleDescription make_car(const CarParams& params);

/// A train. offsets[i] [m] = distance by which vehicle i's front-most wheelset is behind the train's front
/// wheelset (that of vehicle 0), so offsets[0] = 0 and a later vehicle has a larger offset (docs/model.md §2, docs/case-format.md "its front
/// wheelset behind the train's"). Every vehicle's front wheelset must be behind the previous vehicle's rear
/// wheelset (so the wheelsets are numbered vehicle by vehicle), and all share one rail distance.
/// Bodies and suspensions are renamed "<vehicle name><i+1>.<name>" (i 0-based; "vehicle" when the name is
/// empty), e.g. "car1.carbody", "car2.wheelset3"; so dofs are "car2.wheelset3.bounce". The train's front
/// wheelset is at x = 0.
VehicleDescription make_train(const std::vector<VehicleDescription>& vehicles,
                              const std::vector<double>& offsets, const std::string& name = "train");

}  // namespace trackdyn::vehicle
