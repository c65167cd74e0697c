#pragma once
// The run description: what one run does with a constant Model (where the vehicle starts, how fast it goes,
// whether gravity acts). build_model fills one from the case (BuiltModel::scenario); a run that varies them
// (the static analysis's load positions, a test that switches gravity off) copies and edits the Scenario, never
// the Model. Every algorithm takes (Model, Scenario, Workspace, ...).
#include <vector>

#include "trackdyn/contact/hertz.hpp"
#include "trackdyn/core/model.hpp"

namespace trackdyn::core {

struct Scenario {
  double speed = 0;     ///< V [m/s], >= 0 (0 in a static analysis)
  double x_start = 0;   ///< x of the first wheelset at t = 0 [m]
  bool gravity = true;  ///< the weight of every mass acts (dead loads act either way)
  /// Per wheelset: the law used instead of Model::contact when not empty (the static solver's cold start solves
  /// with a linear contact first).
  std::vector<contact::WheelRailContact> contact_override;

  /// The wheel-rail contact law of wheelset w.
  const contact::WheelRailContact& contact(const Model& m, int w) const {
    const auto k = static_cast<std::size_t>(w);
    return contact_override.empty() ? m.contact[k] : contact_override[k];
  }
  /// x of wheelset w at time t: x_start + V t + (its x in the vehicle frame, <= 0) [m].
  double wheelset_position(const Model& m, int w, double t) const {
    return x_start + speed * t + m.vehicle->wheelset_x(w);
  }
};

}  // namespace trackdyn::core
