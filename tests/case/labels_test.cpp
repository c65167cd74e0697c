// One numbering (docs/model.md §2 "Numbering", issue 20): case keys take labels from 1 (wheel_defect.wheelset,
// 1 = leading) and rails by name ("left", "right"), and the resolved case holds the label and the name. A value in
// the old count (wheelset 0, a rail 0 or 1) is an input error, never a silent shift. The reader keeps positions
// from 0 inside (WheelDefect::wheelset, Probe::rail).
#include <catch2/catch.hpp>
#include <string>

#include "case_test_support.hpp"
#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/error.hpp"

using namespace trackdyn::core;
using Catch::Matchers::Contains;
using trackdyn::test::kMinimalCase;
using trackdyn::test::read_error;

namespace {

/// kMinimalCase on a bogie (wheelsets 1 and 2), with `extra` appended.
std::string bogie_case(const std::string& extra) {
  std::string s = kMinimalCase;
  s.replace(s.find("[vehicle]"), std::string::npos,
            "[vehicle]\ntype = \"bogie\"\n"
            "bogie = { mass = \"2.6 t\", pitch_inertia = \"1.6e3 kg m^2\", load = \"100 kN\" }\n"
            "wheelset = { mass = \"1.8 t\", spacing = \"1.2 m\", radius = \"0.46 m\", roll_inertia = \"1000 kg m^2\" }\n"
            "primary = { stiffness = \"1.2 MN/m\", damping = \"20 kNs/m\" }\n");
  return s + extra;
}

const char* kFlat = "shape = \"flat\"\nlength = \"50 mm\"\ndepth = \"0.3 mm\"\n";

}  // namespace

TEST_CASE("labels: wheel_defect.wheelset is a label, 1 = leading, and the resolved case keeps it", "[unit][case]") {
  const Case second = read_case_string(bogie_case(std::string("[[wheel_defect]]\nwheelset = 2\n") + kFlat), "x.toml");
  REQUIRE(second.wheel_defects.size() == 1);
  CHECK(second.wheel_defects[0].wheelset == 1);  // position of the second wheelset
  CHECK_THAT(second.resolved_source, Contains("wheelset = 2\n"));
  const Case again = read_case_string(second.resolved_source, "resolved.toml");
  CHECK(again.wheel_defects[0].wheelset == 1);
  // Omitted: the leading wheelset, written as its label.
  const Case lead = read_case_string(bogie_case(std::string("[[wheel_defect]]\n") + kFlat), "x.toml");
  CHECK(lead.wheel_defects[0].wheelset == 0);
  CHECK_THAT(lead.resolved_source, Contains("wheelset = 1\n"));
}

TEST_CASE("labels: the old 0-based wheelset is an input error, not a shift onto the leading one", "[input][case]") {
  CHECK(read_error(bogie_case(std::string("[[wheel_defect]]\nwheelset = 0\n") + kFlat)) ==
        "x.toml:18:12: wheel_defect[1].wheelset: wheelsets are numbered from 1 (the leading wheelset is 1), got 0");
  CHECK(read_error(bogie_case(std::string("[[wheel_defect]]\nwheelset = -1\n") + kFlat)) ==
        "x.toml:18:12: wheel_defect[1].wheelset: wheelsets are numbered from 1 (the leading wheelset is 1), got -1");
  CHECK(read_error(bogie_case(std::string("[[wheel_defect]]\nwheelset = 3\n") + kFlat)) ==
        "x.toml:18:12: wheel_defect[1].wheelset: wheelset 3 does not exist (the train has wheelsets 1..2, 1 = "
        "leading)");
  // By an override too (no file line: the value came from --set).
  CHECK(read_error(bogie_case(std::string("[[wheel_defect]]\nwheelset = 2\n") + kFlat), {"wheel_defect.*.wheelset=0"}) ==
        "wheel_defect[1].wheelset: wheelsets are numbered from 1 (the leading wheelset is 1), got 0 (set by an "
        "override)");
}

TEST_CASE("labels: rails by name; the resolved case holds the name", "[unit][case]") {
  const Case c = read_case_string(
      bogie_case("[[probe]]\nname = \"p\"\nrail = \"right\"\nsleeper = 3\n[[irregularity]]\nrails = \"right\"\n"
                 "x = \"3 m\"\nlength = \"0.3 m\"\ndepth = \"0.1 mm\"\n[[wheel_defect]]\nwheel = \"right\"\n" +
                 std::string(kFlat)),
      "x.toml");
  CHECK(c.probes[0].rail == 1);
  CHECK(c.irregularities[0].rails == RailSelection::right);
  CHECK(c.wheel_defects[0].wheel == RailSelection::right);
  CHECK_THAT(c.resolved_source, Contains("rail = 'right'\n"));
  CHECK_THAT(c.resolved_source, Contains("rails = 'right'\n"));
  CHECK_THAT(c.resolved_source, Contains("wheel = 'right'\n"));
  const Case again = read_case_string(c.resolved_source, "resolved.toml");
  CHECK(again.probes[0].rail == 1);
  CHECK(again.wheel_defects[0].wheel == RailSelection::right);
  // Defaults: a probe on the left rail, an irregularity and a defect on both.
  const Case d = read_case_string(
      bogie_case("[[probe]]\nname = \"p\"\nsleeper = 3\n[[irregularity]]\nx = \"3 m\"\nlength = \"0.3 m\"\n"
                 "depth = \"0.1 mm\"\n[[wheel_defect]]\n" + std::string(kFlat)),
      "x.toml");
  CHECK(d.probes[0].rail == 0);
  CHECK(d.irregularities[0].rails == RailSelection::both);
  CHECK(d.wheel_defects[0].wheel == RailSelection::both);
  CHECK_THAT(d.resolved_source, Contains("rail = 'left'\n"));
  CHECK_THAT(d.resolved_source, Contains("rails = 'both'\n"));
}

TEST_CASE("labels: a rail given by its old number 0 or 1 is an input error naming the rail it meant",
          "[input][case]") {
  CHECK(read_error(bogie_case("[[probe]]\nname = \"p\"\nrail = 0\nsleeper = 3\n")) ==
        "x.toml:19:8: probe[1].rail: expected \"left\" or \"right\", got 0 (rails are named, not numbered: write "
        "\"left\" for 0, \"right\" for 1)");
  CHECK(read_error(bogie_case("[[irregularity]]\nrails = 1\nx = \"3 m\"\nlength = \"0.3 m\"\ndepth = \"0.1 mm\"\n")) ==
        "x.toml:18:9: irregularity[1].rails: expected \"left\", \"right\" or \"both\", got 1 (rails are named, not "
        "numbered: write \"left\" for 0, \"right\" for 1)");
  CHECK(read_error(bogie_case("[[wheel_defect]]\nwheel = 1\n" + std::string(kFlat))) ==
        "x.toml:18:9: wheel_defect[1].wheel: expected \"left\", \"right\" or \"both\", got 1 (rails are named, not "
        "numbered: write \"left\" for 0, \"right\" for 1)");
  // Not a rail at all.
  CHECK(read_error(bogie_case("[[probe]]\nname = \"p\"\nrail = \"both\"\nsleeper = 3\n")) ==
        "x.toml:19:8: probe[1].rail: expected \"left\" or \"right\", got \"both\"");
  CHECK(read_error(bogie_case("[[irregularity]]\nrails = \"centre\"\nx = \"3 m\"\nlength = \"0.3 m\"\n"
                              "depth = \"0.1 mm\"\n")) ==
        "x.toml:18:9: irregularity[1].rails: expected \"left\", \"right\" or \"both\", got \"centre\"");
}
