#include "trackdyn/core/case_reader.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <fstream>

#include "approx.hpp"
#include "case_test_support.hpp"

using namespace trackdyn::core;
using Catch::Matchers::Contains;
using trackdyn::InputError;
using trackdyn::test::kMinimalCase;
using trackdyn::test::read_error;
using trackdyn::test::source_dir;

namespace {
// Values below are decimal inputs times exact powers of ten or one division (km/h): a few ulp.
constexpr double kRel = 1e-15;
bool near(double a, double b) { return trackdyn::test::close(a, b, kRel); }
}  // namespace

TEST_CASE("case: every default of docs/case-format.md", "[unit][case]") {
  const Case c = read_case_string(kMinimalCase, "minimal.toml");
  const SimulationSettings& s = c.simulation;
  CHECK(s.analysis == Analysis::dynamic);
  CHECK(near(s.speed, 100.0 / 3.6));
  CHECK(s.integrator == Integrator::rk4);
  CHECK(s.auto_step);  // time_step = "auto": chosen on the built model (time_step.hpp)
  CHECK(s.time_step == 0.0);
  CHECK_FALSE(s.resolve_rail_modes);
  CHECK(near(s.abs_tolerance, 1e-9));
  CHECK(near(s.rel_tolerance, 1e-7));
  CHECK(near(s.output_rate, 10e3));
  CHECK_FALSE(s.start);
  CHECK_FALSE(s.end);
  CHECK(near(s.static_step, 0.15));
  CHECK(s.gravity);
  CHECK(s.initial == InitialState::static_);

  CHECK(c.rail.profile == "60E1");
  CHECK(c.rail.theory == BeamTheory::timoshenko);
  CHECK_FALSE(c.rail.youngs_modulus);
  CHECK_FALSE(c.rail.head_radius);
  CHECK(near(c.rail.damping.ratio, 0.01));
  CHECK(c.rail.damping.proportional == DampingKind::constant);
  CHECK(near(c.rail.max_frequency, 3000.0));

  const SleeperSettings& sl = c.sleeper;
  CHECK(sl.model == SleeperModel::beam);
  CHECK(near(sl.length, 2.6));
  CHECK(near(sl.youngs_modulus, 38e9));
  CHECK(near(sl.shear_modulus, 15.8e9));
  CHECK(near(sl.density, 2500.0));
  CHECK(near(sl.area, 0.0415));
  CHECK(near(sl.second_moment, 1.184e-4));
  CHECK(near(sl.shear_coefficient, 0.833));
  CHECK(near(sl.damping.ratio, 0.02));
  CHECK(near(sl.max_frequency, 2000.0));
  CHECK_FALSE(sl.bed_points);  // absent: the builder's rule (bed_layout)
  CHECK(sl.support == SupportKind::uniform);
  CHECK(trackdyn::test::close(sl.mass, 2500.0 * 0.0415 * 2.6, 1e-14));  // ρAL, two products

  CHECK(near(c.track.rail_distance, 1.5));
  CHECK(near(c.track.overhang, 0.3));
  CHECK(near(c.track.end_clearance, 6.0));

  REQUIRE(c.sections.size() == 1);
  CHECK(near(*c.sections[0].pad.stiffness, 120e6));
  CHECK(c.sections[0].pad.damping == 0.0);
  CHECK(c.sections[0].ballast.tensionless);
  CHECK_FALSE(c.sections[0].usp);
  CHECK_FALSE(c.sections[0].sleeper);

  REQUIRE(c.vehicles.size() == 1);
  CHECK(c.vehicles[0].type == VehicleType::wheelset);
  CHECK(near(c.vehicles[0].wheelset->load, 100e3));
  CHECK(c.vehicles[0].contact.model == ContactModel::hertz);
  CHECK_FALSE(c.vehicles[0].contact.constant);
  CHECK_FALSE(c.summary.window_start);
  CHECK_FALSE(c.summary.lowpass);
  CHECK(c.sweep.grid.empty());
}

TEST_CASE("case: sleeper positions and rail length follow docs/model.md §2", "[unit][case]") {
  TrackSettings t;
  t.overhang = 0.25;
  Section a, b;
  a.sleepers = 3;
  a.spacing = 0.6;
  b.sleepers = 2;
  b.spacing = 0.5;
  const std::vector<double> x = sleeper_positions(t, {a, b});
  // Hand-computed: 0.25, 0.85, 1.45, then spacing of section b: 1.95, 2.45; length 2.45 + 0.25.
  const double expected[] = {0.25, 0.85, 1.45, 1.95, 2.45};
  REQUIRE(x.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) CHECK(trackdyn::test::close(x[i], expected[i], 1e-15, 1e-15));
  // Independent form: 2·overhang + Σ bays, bays = 2 × 0.6 + 2 × 0.5.
  CHECK(trackdyn::test::close(rail_length(t, {a, b}), 2 * 0.25 + 2 * 0.6 + 2 * 0.5, 1e-15));
  CHECK(sleeper_sections({a, b}) == std::vector<std::size_t>{0, 0, 0, 1, 1});
}

TEST_CASE("case: the bundled cases/transition.toml reads cleanly", "[unit][case]") {
  const Case c = read_case(source_dir() + "/cases/transition.toml");
  CHECK(c.title == "Embankment-bridge transition, USP under the bridge");
  REQUIRE(c.sections.size() == 2);
  CHECK(c.sections[1].name == "bridge");
  REQUIRE(c.sections[1].usp);
  CHECK(near(c.sections[1].usp->stiffness, 100e6));
  CHECK(near(c.sections[0].ballast.damping, 60e3));
  REQUIRE(c.vehicles.size() == 1);
  const VehicleSettings& v = c.vehicles[0];  // from the include
  CHECK(v.type == VehicleType::car);
  CHECK(near(v.carbody->mass, 40e3));
  CHECK(near(*v.carbody->pitch_inertia, 2.0e6));
  CHECK(near(v.bogie->spacing, 17.5));
  CHECK(near(v.secondary->stiffness, 0.8e6));
  CHECK(c.includes.size() == 1);
  CHECK(near(c.simulation.speed, 200.0 / 3.6));
  REQUIRE(c.voids.size() == 1);
  CHECK(c.voids[0].sleepers == std::vector<int>{58, 59, 60});
  REQUIRE(c.probes.size() == 1);
  const std::vector<double> x = sleeper_positions(c.track, c.sections);
  CHECK(near(c.probes[0].x, 0.5 * (x[58] + x[59])));
  CHECK(c.wheel_defects.empty());
  CHECK(c.source_text.find("include = [\"vehicles/passenger_car.toml\"]") != std::string::npos);
  // The car (outer wheelsets 20 m apart) plus 2 × end_clearance fits on the rail.
  CHECK(rail_length(c.track, c.sections) >
        v.bogie->spacing + v.wheelset->spacing + 2 * c.track.end_clearance);
}

TEST_CASE("case: the resolved TOML reads back to the same case", "[unit][case]") {
  const Case c = read_case(source_dir() + "/cases/transition.toml");
  const Case r = read_case_string(c.resolved_source, "resolved.toml");
  CHECK(r.resolved_source == c.resolved_source);  // a fixed point: defaults filled, SI quantities with units
  CHECK(r.simulation.speed == c.simulation.speed);
  CHECK(r.sections[1].usp->stiffness == c.sections[1].usp->stiffness);
  CHECK(r.vehicles[0].wheelset->radius == c.vehicles[0].wheelset->radius);
  CHECK(r.voids[0].gap_to == c.voids[0].gap_to);
  CHECK(r.probes[0].x == c.probes[0].x);
  CHECK(r.sleeper.mass == c.sleeper.mass);
  CHECK(c.resolved_source.find("include") == std::string::npos);
  CHECK(c.resolved_source.find("end_clearance = '6 m'") != std::string::npos);
}

TEST_CASE("case: units in the file convert, wrong units are located", "[unit][case][input]") {
  const std::string text = std::string(kMinimalCase) + "[track]\noverhang = \"300 mm\"\n";
  CHECK(near(read_case_string(text, "x.toml").track.overhang, 0.3));
  const std::string bad = std::string(kMinimalCase) + "[track]\noverhang = \"300 kN\"\n";
  CHECK_THAT(read_error(bad),
             Contains("x.toml:16:12: track.overhang: expected a length [m], got \"300 kN\" [N]"));
}

TEST_CASE("case: unknown keys are errors with file and line", "[unit][case][input]") {
  const std::string text = std::string(kMinimalCase) + "[track]\noverhang = \"0.3 m\"\nover_hang = 0.4\n";
  CHECK_THAT(read_error(text), Contains("x.toml:17:1: track.over_hang: unknown key"));
  const std::string in_section = R"(
[simulation]
speed = "50 km/h"
[[section]]
name = "a"
sleepers = 10
spacing = "0.6 m"
pad = { stiffness = "100 kN/mm", dampin = "10 kNs/m" }
ballast = { stiffness = "100 kN/mm" }
[vehicle]
type = "wheelset"
wheelset = { mass = "1.8 t", radius = "0.46 m" }
)";
  CHECK_THAT(read_error(in_section), Contains("x.toml:8:34: section.a.pad.dampin: unknown key"));
}

TEST_CASE("case: all problems are collected and reported at once", "[unit][case][input]") {
  const char* text = R"(
[simulation]
speed = "-5 km/h"
integrator = "rk5"
[[section]]
name = "a"
sleepers = 0
spacing = "0 m"
pad = { stiffness = "-1e8 N/m" }
ballast = { damping = "5 kN" }
[[void]]
sleepers = "9..12"
gap = "-1 mm"
[vehicle]
type = "wheelset"
wheelset = { mass = "1.8 t" }
colour = "red"
)";
  try {
    read_case_string(text, "all.toml");
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Contains("all.toml:3:9: simulation.speed: expected > 0 m/s, got -1.3888"));
    CHECK_THAT(
        m,
        Contains(
            "all.toml:4:14: simulation.integrator: expected one of \"rk4\", \"dopri5\", \"rkf78\", "
            "got \"rk5\""));
    CHECK_THAT(
        m, Contains("all.toml:7:12: section.a.sleepers: expected an integer in 1..100000, got 0"));
    CHECK_THAT(m, Contains("section.a.spacing: expected > 0 m, got 0"));
    CHECK_THAT(m, Contains("all.toml:9:21: section.a.pad.stiffness: expected > 0 N/m, got -1e+08"));
    CHECK_THAT(m, Contains("section.a.ballast.stiffness: missing (required)"));
    CHECK_THAT(m,
               Contains("section.a.ballast.damping: expected a damping [N s/m], got \"5 kN\" [N]"));
    CHECK_THAT(
        m, Contains(
               "void[1].sleepers: sleeper 9 does not exist"));  // sleepers = 0: the track has none
    CHECK_THAT(m, Contains("void[1].gap: expected in [0, 0.05] m, got -0.001"));
    CHECK_THAT(m, Contains("vehicle.wheelset.radius: missing (required)"));
    CHECK_THAT(m, Contains("all.toml:17:1: vehicle.colour: unknown key"));
    CHECK(e.problems().size() == 11);
  }
}

TEST_CASE("case: include merges, the including file wins, problems point into the included file",
          "[unit][case]") {
  const std::string dir = source_dir() + "/tests/case/data";
  const Case c = read_case(dir + "/with_include.toml");
  REQUIRE(c.vehicles.size() == 1);
  CHECK(near(c.vehicles[0].wheelset->mass, 1500.0));  // overridden by the including file
  CHECK(near(c.vehicles[0].wheelset->radius, 0.46));  // from the included file
  CHECK(near(c.vehicles[0].wheelset->load, 80e3));
  const std::string m = read_error(std::string("include = [\"bad_vehicle.toml\"]\n") + kMinimalCase,
                                   {}, dir + "/inline.toml");
  CHECK_THAT(m, Contains("bad_vehicle.toml:3:1: vehicle.wheels: unknown key"));
  CHECK_THAT(read_error("include = [\"nope.toml\"]\n", {}, dir + "/inline.toml"),
             Contains("cannot read the included file"));
}

TEST_CASE("case: an include reader supplies included files instead of the disk", "[unit][case]") {
  std::vector<std::string> asked;
  const IncludeReader from_memory = [&](const std::string& path) -> std::optional<std::string> {
    asked.push_back(path);
    if (path == "/mem/vehicle.toml")
      return std::string("[vehicle]\nwheelset = { radius = \"0.5 m\" }\n");
    return std::nullopt;
  };
  const Case c = read_case_string(std::string("include = [\"vehicle.toml\"]\n") + kMinimalCase,
                                  "/mem/main.toml", {}, from_memory);
  CHECK(near(c.vehicles[0].wheelset->radius, 0.46));  // the including file wins
  REQUIRE(c.includes.size() == 1);
  CHECK(c.includes[0].path == "/mem/vehicle.toml");
  // A device or a folder is never opened: the reader is asked, and its answer is final.
  try {
    read_case_string("include = [\"/dev/zero\", \".\"]\n", "/mem/main.toml", {}, from_memory);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("cannot read the included file \"/dev/zero\""));
    CHECK_THAT(e.what(), Contains("cannot read the included file \"/mem/\""));
  }
  CHECK(asked == std::vector<std::string>{"/mem/vehicle.toml", "/dev/zero", "/mem/"});
}

TEST_CASE("case: a train of included vehicles", "[unit][case]") {
  const std::string dir = source_dir() + "/tests/case/data";
  const Case c = read_case(dir + "/train.toml");
  REQUIRE(c.vehicles.size() == 2);
  CHECK(c.vehicles[1].offset == 25.0);
  CHECK(near(c.vehicles[1].carbody->mass, 30e3));  // the entry's own key wins over the file's 40 t
  CHECK(near(c.vehicles[0].carbody->mass, 40e3));
}

TEST_CASE("case: sweep keys and variants come in file order", "[unit][case]") {
  const std::string text = std::string(kMinimalCase) + R"(
[sweep]
"simulation.speed" = ["100 km/h", "200 km/h"]
"section.a.pad.stiffness" = ["50 kN/mm", "1e8 N/m"]
"track.overhang" = ["0.4 m"]
"section.*.ballast.damping" = ["10 kNs/m"]

[[sweep.variant]]
name = "soft"
set = { "section.a.pad.stiffness" = "60 kN/mm", "section.a.ballast.stiffness" = "90 kN/mm" }
[[sweep.variant]]
name = "usp"
set = { "section.a.usp" = { stiffness = "100 kN/mm", damping = "10 kNs/m" } }
)";
  const Case c = read_case_string(text, "sweep.toml");
  REQUIRE(c.sweep.grid.size() == 4);
  // Sorted order would be section.*, section.a, simulation, track: file order differs from it.
  CHECK(c.sweep.grid[0].first == "simulation.speed");
  CHECK(c.sweep.grid[1].first == "section.a.pad.stiffness");
  CHECK(c.sweep.grid[2].first == "track.overhang");
  CHECK(c.sweep.grid[3].first == "section.*.ballast.damping");
  CHECK(c.sweep.grid[0].second == std::vector<std::string>{"\"100 km/h\"", "\"200 km/h\""});
  CHECK(c.sweep.grid[1].second[1] == "\"1e8 N/m\"");
  REQUIRE(c.sweep.variants.size() == 2);
  CHECK(c.sweep.variants[0].name == "soft");
  CHECK(c.sweep.variants[0].set[0].first == "section.a.pad.stiffness");
  CHECK(c.sweep.variants[0].set[1].first == "section.a.ballast.stiffness");
  // A value as stored re-applies through an override.
  const Case v =
      read_case_string(text, "sweep.toml", {"section.a.usp=" + c.sweep.variants[1].set[0].second});
  REQUIRE(v.sections[0].usp);
  CHECK(near(v.sections[0].usp->stiffness, 100e6));

  const std::string bad =
      std::string(kMinimalCase) + "[sweep]\n\"section.b.pad.stiffness\" = [1e8]\n";
  CHECK_THAT(read_error(bad), Contains("section.b.pad.stiffness: matches nothing in the case"));
  const std::string bad_value =
      std::string(kMinimalCase) + "[sweep]\n\"simulation.speed\" = [\"5 kN\"]\n";
  CHECK_THAT(read_error(bad_value),
             Contains("simulation.speed: expected a velocity [m/s], got \"5 kN\" [N]"));
}

TEST_CASE("case: time_step is auto or a time, and need not divide the sample interval", "[unit][case][input]") {
  // Samples come from each step's Hermite interpolant: the old rule time_step x output_rate = 1/integer is gone.
  const Case odd = read_case_string(kMinimalCase, "x.toml", {"simulation.time_step=\"30 us\""});
  CHECK_FALSE(odd.simulation.auto_step);
  CHECK(near(odd.simulation.time_step, 30e-6));
  CHECK(read_error(kMinimalCase, {"simulation.time_step=\"30 us\"", "simulation.output_rate=\"7 kHz\""}) ==
        "(no error)");
  CHECK(read_error(kMinimalCase, {"simulation.time_step=\"1 ms\"", "simulation.output_rate=\"10 kHz\""}) ==
        "(no error)");
  const Case automatic = read_case_string(kMinimalCase, "x.toml", {"simulation.time_step=\"auto\""});
  CHECK(automatic.simulation.auto_step);
  CHECK_THAT(automatic.resolved_source, Contains("time_step = 'auto'"));
  CHECK_THAT(read_error(kMinimalCase, {"simulation.time_step=\"30\""}), Contains("simulation.time_step"));
  CHECK_THAT(read_error(kMinimalCase, {"simulation.time_step=\"-1 us\""}),
             Contains("simulation.time_step: expected > 0 s"));
  CHECK_THAT(read_error(kMinimalCase, {"simulation.time_step=\"fast\""}), Contains("simulation.time_step"));
}

TEST_CASE("case: voids, probes and wheel defects are checked against the track",
          "[unit][case][input]") {
  const std::string base = kMinimalCase;
  CHECK_THAT(
      read_error(
          base +
          "[[void]]\nsleepers = [2, 3]\ngap = 0.001\n[[void]]\nsleepers = \"3..4\"\ngap = 0.001\n"),
      Contains("x.toml:19:12: void[2].sleepers: sleeper 3 is already in void 1"));
  const Case ramp = read_case_string(
      base + "[[void]]\nsleepers = \"2..4\"\ngap_from = \"1 mm\"\ngap_to = \"3 mm\"\n");
  const std::vector<double> g =
      void_gaps(ramp.voids[0], sleeper_positions(ramp.track, ramp.sections));
  REQUIRE(g.size() == 3);
  CHECK(trackdyn::test::close(g[1], 2e-3, 1e-15));  // the middle of a linear ramp
  // Rail of 10 sleepers at 0.6 m with 0.3 m overhang: 6.0 m long.
  CHECK_THAT(read_error(base + "[[probe]]\nname = \"p\"\nx = \"6.5 m\"\n"),
             Contains("probe[1].x: expected a point on the rail, in [0, 6] m, got 6.5"));
  CHECK_THAT(read_error(base + "[[probe]]\nname = \"p\"\nbay = 10\n"),
             Contains("bay 10 does not exist (1..9)"));
  CHECK_THAT(read_error(base + "[[wheel_defect]]\nwheelset = 2\nlength = 0.05\ndepth = 1e-4\n"),
             Contains("wheel_defect[1].wheelset: wheelset 2 does not exist (the train has wheelsets 1..1"));
}

TEST_CASE("case: a missing table is reported against the case file", "[unit][case][input]") {
  CHECK_THAT(read_error("[simulation]\nspeed = 10\n[vehicle]\ntype = \"wheelset\"\nwheelset = { "
                        "mass = 1, radius = 1 }\n"),
             Contains("x.toml:1:1: section: missing (required): at least one [[section]]"));
}

// Each file of a chain including the next one eight times made 8^depth reads: ten files, 10^8
// reads, took many minutes and gigabytes (an "include bomb"). The reads of one case are bounded.
TEST_CASE("case: includes that fan out are bounded", "[unit][case][input]") {
  const IncludeReader chain = [](const std::string& path) -> std::optional<std::string> {
    const int k = std::stoi(path.substr(path.find_last_of('/') + 1));
    if (k >= 10) return std::string("title = \"end\"\n");
    std::string text = "include = [\"" + std::to_string(k + 1) + "\"";
    for (int i = 1; i < 8; ++i) text += ", \"" + std::to_string(k + 1) + "\"";
    return text + "]\n";
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    read_case_string("include = [\"1\"]\n" + std::string(kMinimalCase), "/mem/main.toml", {},
                     chain);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("more than 256 included files"));
    CHECK(e.problems().size() == 1);
  }
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 1.0);
}

// Found by fuzzing (fuzz_case, AddressSanitizer: bad-free): a vehicle name that was not a string
// was read from an empty std::optional.
TEST_CASE("case: a vehicle name that is not a string is an input error", "[unit][case][input]") {
  const std::string base = std::string(kMinimalCase) + "name = ";
  for (const char* bad : {"{ stiffness = \"1.2 MN/m\" }", "5", "[\"a\"]"}) {
    const std::string m = read_error(base + bad + "\n");
    CHECK_THAT(m, Contains("vehicle.name: expected a string"));
  }
}
