#pragma once
// Built-in library of rail profiles (section properties for vertical bending). Each entry cites its source.
#include <string>
#include <vector>

#include "trackdyn/modes/beam.hpp"

namespace trackdyn::modes {

struct RailProfile {
  std::string name;          ///< canonical name, e.g. "60E1"
  double area;               ///< A [m^2], > 0
  double second_moment;      ///< I about the horizontal axis (vertical bending) [m^4], > 0
  double mass_per_metre;     ///< [kg/m], > 0 (as tabulated by the standard)
  double shear_coefficient;  ///< kappa [-], > 0
  double head_radius;        ///< transverse radius of the rail-head crown [m], > 0 (for Hertz contact)
  std::string source;        ///< where the numbers come from
};

/// Profile by name or alias, case-insensitive ("uic60" = "60E1"); throws InputError listing the known names.
const RailProfile& rail_profile(const std::string& name);
/// Canonical names of all profiles.
std::vector<std::string> rail_profile_names();
/// The names a case may give for the profile `name` (canonical or alias), normalised: lower case, without blanks,
/// '-' or '_' (rail_profile() ignores case and those characters).
std::vector<std::string> rail_profile_aliases(const std::string& name);
/// A BeamSection of the profile with the material defaults E = 210 GPa, G = 81 GPa, rho = 7850 kg/m^3.
BeamSection rail_section(const RailProfile& profile);

}  // namespace trackdyn::modes
