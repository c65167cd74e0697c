// Issue "nothing silently wrong" (findings 1, 8, 10, 11): bare numbers for dimensional keys, folders read as
// case files, implausible values and wrong or duplicated messages. Each test failed before its fix.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "case_test_support.hpp"
#include "trackdyn/core/case_keys.hpp"
#include "trackdyn/core/units.hpp"

using Catch::Matchers::Contains;
using trackdyn::test::kMinimalCase;
using trackdyn::test::read_error;
using namespace trackdyn::units;
namespace fs = std::filesystem;

namespace {
/// kMinimalCase with the first occurrence of `from` replaced by `to`.
std::string with(const std::string& from, const std::string& to) {
  std::string s = kMinimalCase;
  const std::size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("units: a bare number is an error for a dimensional quantity, with the key's example",
          "[unit][units][input]") {
  CHECK_THROWS_WITH(parse_quantity("100", kVelocity),
                    "100 has no unit; expected a velocity such as \"100 km/h\" or \"100 m/s\"");
  CHECK_THROWS_WITH(parse_quantity(" 38 ", kMass), "38 has no unit; expected a mass such as \"38 t\" or \"38 kg\"");
  CHECK_THROWS_WITH(parse_quantity("100", kStiffness), Contains("such as \"100 kN/mm\""));
  CHECK_THROWS_AS(parse_quantity("0.1", kAngle), UnitError);  // an angle needs rad or deg too
  CHECK(parse_quantity("0.05", kDimensionless) == 0.05);     // ratios stay bare
  CHECK(parse_quantity("100 km/h", kVelocity) == 100 / 3.6);
}

TEST_CASE("case: bare numbers in a file, an override and a window are input errors naming the key",
          "[input][case]") {
  CHECK_THROWS_WITH(trackdyn::core::read_case_string(with("speed = \"100 km/h\"", "speed = 160"), "x.toml"),
                    Contains("x.toml:3:9: simulation.speed: 160 has no unit; expected a velocity such as "
                             "\"160 km/h\""));
  CHECK_THROWS_WITH(trackdyn::core::read_case_string(with("mass = \"1.8 t\"", "mass = 38"), "x.toml"),
                    Contains("vehicle.wheelset.mass: 38 has no unit; expected a mass such as \"38 t\""));
  CHECK_THROWS_WITH(trackdyn::core::read_case_string(
                        with("pad = { stiffness = \"120 kN/mm\" }", "pad = { stiffness = 100 }"), "x.toml"),
                    Contains("section.a.pad.stiffness: 100 has no unit; expected a stiffness such as "
                             "\"100 kN/mm\""));
  CHECK_THAT(read_error(kMinimalCase, {"simulation.speed=100"}),
             Contains("simulation.speed: 100 has no unit; expected a velocity such as \"100 km/h\""));
  CHECK_THAT(read_error(kMinimalCase, {"simulation.speed=\"100\""}), Contains("100 has no unit"));
  CHECK_THAT(read_error(std::string(kMinimalCase) + "\n[summary]\nwindow = [1, \"5 m\"]\n"),
             Contains("summary.window: 1 has no unit; expected a length such as \"1 m\""));
  // Dimensionless keys keep bare numbers.
  CHECK(read_error(with("[[section]]", "[rail]\ndamping_ratio = 0.02\n\n[[section]]")) == "(no error)");
}

TEST_CASE("case: the resolved case carries units and reads back under the strict rules", "[unit][case]") {
  const trackdyn::core::Case c = trackdyn::core::read_case_string(kMinimalCase, "x.toml");
  CHECK_THAT(c.resolved_source, Contains("speed = '27.77777777777778 m/s'"));
  const trackdyn::core::Case r = trackdyn::core::read_case_string(c.resolved_source, "resolved.toml");
  CHECK(r.resolved_source == c.resolved_source);
  CHECK(r.simulation.speed == c.simulation.speed);
}

TEST_CASE("case: a folder is neither a case file nor an include", "[input][case]") {
  const fs::path dir = fs::temp_directory_path() / "trackdyn_folder_case";
  fs::create_directories(dir / "sub");
  CHECK_THROWS_WITH(trackdyn::core::read_case(dir.string()), Contains("expected a case file, got a folder"));
  const fs::path f = dir / "inc.toml";
  std::ofstream(f) << "include = [\"sub\"]\n" << kMinimalCase;
  CHECK_THROWS_WITH(trackdyn::core::read_case(f.string()), Contains("include: expected a file, got the folder"));
  fs::remove_all(dir);
}

TEST_CASE("case: implausible speeds, void gaps and empty runs are input errors", "[input][case]") {
  CHECK_THAT(read_error(kMinimalCase, {"simulation.speed=\"1e308 km/h\""}),
             Contains("simulation.speed: expected at most 1000 km/h (the wheel-rail record is 574.8 km/h), got "
                      "1e+308 km/h"));
  CHECK_THAT(read_error(kMinimalCase, {"simulation.speed=\"5000 km/h\""}), Contains("simulation.speed: expected"));
  CHECK(read_error(kMinimalCase, {"simulation.speed=\"574.8 km/h\""}) == "(no error)");
  const std::string voided = std::string(kMinimalCase) + "\n[[void]]\nsleepers = \"4..5\"\ngap = \"1.5 m\"\n";
  CHECK_THAT(read_error(voided), Contains("void[1].gap: expected in [0, 0.05] m, got 1.5"));
  CHECK(read_error(std::string(kMinimalCase) + "\n[[void]]\nsleepers = \"4..5\"\ngap = \"2 mm\"\n") ==
        "(no error)");
  CHECK_THAT(read_error(kMinimalCase, {"simulation.start=\"3 m\"", "simulation.end=\"3 m\""}),
             Contains("simulation.end: expected end > start (3 m), got 3 m"));
}

TEST_CASE("case: one message per problem, located where it is", "[input][case]") {
  // sleepers = 52.5: the type error only, no follow-on "got 0".
  const std::string frac = read_error(with("sleepers = 10", "sleepers = 52.5"));
  CHECK_THAT(frac, Contains("section.a.sleepers: expected an integer"));
  CHECK(count(frac, "sleepers:") == 1);
  // A sleeper shorter than the rail distance, reported once although two sections use it.
  const std::string two = std::string(kMinimalCase) +
                          "\n[[section]]\nname = \"b\"\nsleepers = 10\nspacing = \"0.6 m\"\n"
                          "pad = { stiffness = \"120 kN/mm\" }\nballast = { stiffness = \"180 kN/mm\" }\n"
                          "[sleeper]\nlength = \"1 m\"\n";
  CHECK(count(read_error(two), "must be longer than track.rail_distance") == 1);
  // An unknown rail profile names the file and line of the key.
  CHECK_THAT(read_error(with("[[section]]", "[rail]\nprofile = \"UIC61\"\n\n[[section]]")),
             Contains("x.toml:6:11: rail.profile: unknown rail profile \"UIC61\""));
}

TEST_CASE("case: an include cycle says so, and nothing about overrides", "[input][case]") {
  const fs::path dir = fs::temp_directory_path() / "trackdyn_include_cycle";
  fs::create_directories(dir);
  std::ofstream(dir / "a.toml") << "include = [\"b.toml\"]\n";
  std::ofstream(dir / "b.toml") << "include = [\"a.toml\"]\n";
  std::string message;
  try {
    trackdyn::core::read_case((dir / "a.toml").string());
  } catch (const trackdyn::InputError& e) {
    message = e.what();
  }
  CHECK_THAT(message, Contains("include cycle through"));
  CHECK(message.find("set by an override") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("case keys: the reader's own catalogue gives each key's kind, default, range and need",
          "[unit][case]") {
  const fs::path f = fs::temp_directory_path() / "trackdyn_keys_minimal.toml";
  std::ofstream(f) << kMinimalCase;
  const std::vector<trackdyn::core::KeyInfo> keys = trackdyn::core::case_keys({f.string()});
  fs::remove(f);
  auto find = [&](const std::string& k) -> const trackdyn::core::KeyInfo& {
    for (const auto& e : keys)
      if (e.key == k) return e;
    FAIL("no key " << k);
    throw;
  };
  const auto& pad = find("section[].pad.stiffness");
  CHECK(pad.type == "a stiffness [N/m]");
  CHECK(pad.range == "> 0 N/m");
  CHECK(find("simulation.time_step").default_value == "\"auto\"");
  CHECK(find("simulation.time_step").type == "a time [s] or \"auto\"");
  CHECK(find("section[].sleepers").required);
  CHECK(find("section[].sleepers").range == "1..100000");
  CHECK(find("simulation.integrator").type == "one of \"rk4\", \"dopri5\", \"rkf78\"");
  CHECK(find("rail.damping_ratio").type == "a dimensionless number");
  // Array tables are read only when a file has one, so docs/case-format.md is made from every bundled case.
  CHECK(std::none_of(keys.begin(), keys.end(), [](const auto& e) { return e.key.rfind("void[]", 0) == 0; }));
}
