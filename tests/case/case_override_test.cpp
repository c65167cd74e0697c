#include "trackdyn/core/case_override.hpp"

#include <catch2/catch.hpp>

#include "approx.hpp"
#include "case_test_support.hpp"
#include "trackdyn/core/case_reader.hpp"

using namespace trackdyn::core;
using Catch::Matchers::Contains;
using trackdyn::InputError;
using trackdyn::test::read_error;

namespace {
constexpr double kRel = 1e-15;  // decimal inputs times exact powers of ten
bool near(double a, double b) { return trackdyn::test::close(a, b, kRel); }

const char* kTwoSections = R"(
[simulation]
speed = "100 km/h"
[[section]]
name = "embankment"
sleepers = 10
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[[section]]
name = "bridge"
sleepers = 5
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm" }
ballast = { stiffness = "900 kN/mm", damping = "60 kNs/m" }
usp = { stiffness = "100 kN/mm", damping = "10 kNs/m" }
[vehicle]
type = "wheelset"
wheelset = { mass = "1.8 t", radius = "0.46 m" }
)";
}  // namespace

TEST_CASE("override: a plain key, with and without TOML quoting", "[unit][case]") {
  CHECK(near(
      read_case_string(kTwoSections, "o.toml", {"simulation.speed=\"300 km/h\""}).simulation.speed,
      300 / 3.6));
  CHECK(
      near(read_case_string(kTwoSections, "o.toml", {"simulation.speed=300 km/h"}).simulation.speed,
           300 / 3.6));
  CHECK(read_case_string(kTwoSections, "o.toml", {"sleeper.bed_points=10"}).sleeper.bed_points ==
        10);
  CHECK(read_case_string(kTwoSections, "o.toml", {"simulation.integrator=dopri5"})
            .simulation.integrator == Integrator::dopri5);
}

TEST_CASE("override: one section by name, every section by *", "[unit][case]") {
  const Case one =
      read_case_string(kTwoSections, "o.toml", {"section.bridge.pad.stiffness=\"60 kN/mm\""});
  CHECK(near(*one.sections[0].pad.stiffness, 120e6));
  CHECK(near(*one.sections[1].pad.stiffness, 60e6));
  const Case all =
      read_case_string(kTwoSections, "o.toml", {"section.*.pad.stiffness=\"60 kN/mm\""});
  CHECK(near(*all.sections[0].pad.stiffness, 60e6));
  CHECK(near(*all.sections[1].pad.stiffness, 60e6));
}

TEST_CASE("override: none deletes a table, a missing table is created", "[unit][case]") {
  const Case no_usp = read_case_string(kTwoSections, "o.toml", {"section.bridge.usp=none"});
  CHECK_FALSE(no_usp.sections[1].usp);
  const Case created = read_case_string(kTwoSections, "o.toml",
                                        {"section.embankment.usp.stiffness=\"50 kN/mm\"",
                                         "section.embankment.usp.damping=\"5 kNs/m\""});
  REQUIRE(created.sections[0].usp);
  CHECK(near(created.sections[0].usp->stiffness, 50e6));
  const Case sleeper =
      read_case_string(kTwoSections, "o.toml", {"section.bridge.sleeper.length=\"2.8 m\""});
  REQUIRE(sleeper.sections[1].sleeper);
  CHECK(near(sleeper.sections[1].sleeper->length, 2.8));
  CHECK(near(sleeper.sections[1].sleeper->density, 2500.0));  // the rest inherited from [sleeper]
  const Case track = read_case_string(kTwoSections, "o.toml", {"track.overhang=\"0.5 m\""});
  CHECK(near(track.track.overhang, 0.5));
}

TEST_CASE("override: a path that matches nothing is an error naming it", "[unit][case][input]") {
  CHECK_THAT(read_error(kTwoSections, {"section.viaduct.pad.stiffness=\"100 kN/mm\""}),
             Contains("section.viaduct.pad.stiffness: matches nothing in the case"));
  CHECK_THAT(read_error(kTwoSections, {"section.embankment.usp=none"}),
             Contains("section.embankment.usp: matches nothing to delete"));
  CHECK_THAT(read_error(kTwoSections, {"simulation.speed.x=1"}),
             Contains("\"speed\" is a value, not a table"));
  CHECK_THAT(read_error(kTwoSections, {"simulation.sped=1"}),
             Contains("simulation.sped: unknown key (set by an override)"));
  CHECK_THAT(read_error(kTwoSections, {"no-equals-sign"}), Contains("must read KEY=VALUE"));
  // The same validation as in the file.
  CHECK_THAT(
      read_error(kTwoSections, {"section.bridge.pad.stiffness=\"-1e8 N/m\""}),
      Contains("section.bridge.pad.stiffness: expected > 0 N/m, got -1e+08 (set by an override)"));
}

TEST_CASE("override: apply_override on a tree, for the sweep engine", "[unit][case]") {
  toml::table t = toml::parse(std::string_view(kTwoSections), std::string_view("o.toml"));
  apply_override(t, "section.*.ballast.tensionless", "false");
  apply_override(t, "title=\"swept\"");
  for (const toml::node& s : *t["section"].as_array())
    CHECK(s.as_table()->at_path("ballast.tensionless").value<bool>() == false);
  CHECK(t["title"].value<std::string>() == "swept");
  CHECK_THROWS_AS(apply_override(t, "section.x.pad", "none"), InputError);
}
