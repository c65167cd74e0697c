#pragma once
// Parameter sets shared by the vehicle tests.
#include "trackdyn/vehicle/builders.hpp"

namespace trackdyn::test {

/// The bundled passenger car (cases/vehicles/passenger_car.toml: car body 40 t, bogies 2.6 t at 17.5 m, wheelsets 1.8 t at 2.5 m).
inline vehicle::CarParams spec_car(double wheelset_roll_inertia = 1000.0, double carbody_roll_inertia = 0.0) {
  vehicle::CarParams p;
  p.carbody = {40e3, 2.0e6, carbody_roll_inertia};
  p.bogie = {2.6e3, 1.6e3, 0.0};
  p.bogie_spacing = 17.5;
  p.wheelset_spacing = 2.5;
  p.wheelset = {1.8e3, 0.46, wheelset_roll_inertia, 0.0};
  p.primary = {1.2e6, 20e3};
  p.secondary = {0.8e6, 40e3};
  p.rail_distance = 1.5;
  return p;
}

}  // namespace trackdyn::test
