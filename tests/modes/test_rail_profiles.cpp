#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "approx.hpp"
#include "trackdyn/core/error.hpp"
#include "trackdyn/modes/rail_profiles.hpp"

using trackdyn::modes::rail_profile;
using trackdyn::modes::rail_profile_names;

TEST_CASE("rail profiles: lookup, aliases, case-insensitivity", "[unit]") {
  CHECK(&rail_profile("UIC60") == &rail_profile("60E1"));
  CHECK(&rail_profile("uic 60") == &rail_profile("60e1"));
  CHECK(&rail_profile("S49") == &rail_profile("49E1"));
  CHECK(&rail_profile("136-RE") == &rail_profile("136RE"));
  CHECK(rail_profile("60E1").head_radius == 0.30);  // docs/model.md §3 "Wheel–rail contact": 60E1 0.30 m
  for (const char* n : {"60E1", "54E1", "49E1", "R65", "136RE", "115RE", "U33"}) {
    const auto& p = rail_profile(n);
    CHECK(p.name == n);
    CHECK(!p.source.empty());
    CHECK(p.shear_coefficient == 0.4);
    CHECK(p.head_radius > 0.1);
    // independent consistency: the tabulated mass per metre is the area times the density the standard used
    // (7850 EN, 7830 GOST, 7840 AREMA), so it must match 7850 A within 0.5 %
    CHECK_THAT(p.mass_per_metre, Catch::Matchers::WithinRel(7850.0 * p.area, 5e-3));
    // the radius of gyration of a rail section lies between 4 and 8 cm
    const double r = std::sqrt(p.second_moment / p.area);
    CHECK(r > 0.04);
    CHECK(r < 0.08);
  }
  CHECK(rail_profile_names().size() == 7);
}

TEST_CASE("unknown rail profile lists the known ones", "[input]") {
  try {
    rail_profile("UIC61");
    FAIL("no exception");
  } catch (const trackdyn::InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("UIC61") != std::string::npos);
    for (const auto& n : rail_profile_names()) CHECK(m.find(n) != std::string::npos);
  }
}
