// A label round trip (docs/model.md §2 "Numbering", issue 20): a wheel flat given on wheelset 2, rail "right" in
// the case shows in the run's contact force of the second wheelset's right wheel (dataset position [1][1]). A
// rounded flat 0.3 mm deep at 20 m/s lifts that wheel off (Hertz force exactly 0) and brings it back with an
// impact; the other wheelset's wheel on the same rail feels the impact through the rail, the other rail's wheels
// hardly at all (through the sleepers and the axle's roll).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "sim_support.hpp"
#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/simulation.hpp"

namespace {

/// A bogie (wheelsets 2.5 m apart) over 20 rigid sleepers; the flat is on wheelset `wheelset`, wheel `wheel`,
/// and comes round to the rail after 1 m of rolling (angle = 1 m / R).
std::string flat_case(const std::string& wheelset, const std::string& wheel) {
  std::ostringstream s;
  s << "title = \"labels\"\n[simulation]\nspeed = \"20 m/s\"\nstart = \"4 m\"\nend = \"6.5 m\"\n"
    << "time_step = \"20 us\"\noutput_rate = \"10 kHz\"\n"
    << trackdyn::test::kRailTable << "max_frequency = \"1.5 kHz\"\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"270 kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\nend_clearance = \"1 m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = 20\nspacing = \"0.6 m\"\n"
    << "pad = { stiffness = \"120 kN/mm\", damping = \"15 kNs/m\" }\n"
    << "ballast = { stiffness = \"180 kN/mm\", damping = \"60 kNs/m\" }\n"
    << "[vehicle]\ntype = \"bogie\"\n"
    << "bogie = { mass = \"2.6 t\", pitch_inertia = \"1.6e3 kg m^2\", load = \"100 kN\" }\n"
    << "wheelset = { mass = \"1.8 t\", spacing = \"2.5 m\", radius = \"0.46 m\", roll_inertia = \"1000 kg m^2\" }\n"
    << "primary = { stiffness = \"1.2 MN/m\", damping = \"20 kNs/m\" }\n"
    << "[summary]\nwindow = [\"1 m\", \"11 m\"]\n";
  if (!wheelset.empty())
    s << "[[wheel_defect]]\nwheelset = " << wheelset << "\nwheel = " << wheel
      << "\nshape = \"flat\"\nrounded = true\nlength = \"60 mm\"\ndepth = \"0.3 mm\"\nangle = \"" << 1.0 / 0.46
      << " rad\"\n";
  return s.str();
}

/// The run's /contact/force (time x wheelset x rail, row-major).
std::vector<double> contact_force(const std::string& text, const std::string& file) {
  trackdyn::core::RunOptions opt;
  opt.output = file;
  trackdyn::core::run_case(trackdyn::core::read_case_string(text, "labels.toml"), opt);
  std::vector<hsize_t> shape;
  std::vector<double> f = trackdyn::core::read_dataset(file, "/contact/force", &shape);
  std::remove(file.c_str());
  REQUIRE(shape.size() == 3);
  REQUIRE(shape[1] == 2);  // wheelsets
  REQUIRE(shape[2] == 2);  // rails
  return f;
}

/// Per wheel (2 w + r): what the flat adds, max over time of |F_flat(t) - F_plain(t)|, and the least force.
struct Effect {
  std::vector<double> added = std::vector<double>(4, 0.0), least = std::vector<double>(4, 1e300);
};
Effect flat_effect(const std::vector<double>& flat, const std::vector<double>& plain) {
  REQUIRE(flat.size() == plain.size());
  Effect e;
  for (std::size_t i = 0; i < flat.size(); ++i) {
    e.added[i % 4] = std::max(e.added[i % 4], std::abs(flat[i] - plain[i]));
    e.least[i % 4] = std::min(e.least[i % 4], flat[i]);
  }
  return e;
}

/// The wheel at `hit` (2 w + r) flies (its Hertz force drops to 0) and takes the flat's effect; the others stay
/// loaded, the other wheelset's wheel on that rail gets at most 0.4 of it through the rail, the other rail's wheels
/// at most 0.05. (Measured: 0.24-0.27 and 0.003-0.007 of about 40 kN.)
void check_hit(const Effect& e, std::size_t hit, double static_force) {
  INFO("wheel " << hit << " hit; max |F - F_plain| [kN]: " << e.added[0] / 1e3 << ", " << e.added[1] / 1e3 << ", "
                << e.added[2] / 1e3 << ", " << e.added[3] / 1e3 << "; least F [kN]: " << e.least[0] / 1e3 << ", "
                << e.least[1] / 1e3 << ", " << e.least[2] / 1e3 << ", " << e.least[3] / 1e3);
  CHECK(e.least[hit] < 1e-4 * static_force);  // in flight (samples between steps come from the interpolated state)
  CHECK(e.added[hit] > 0.5 * static_force);
  for (std::size_t j = 0; j < 4; ++j) {
    if (j == hit) continue;
    CHECK(e.least[j] > 0.5 * static_force);
    CHECK(e.added[j] < (j % 2 == hit % 2 ? 0.4 : 0.05) * e.added[hit]);
  }
}

}  // namespace

TEST_CASE("labels: a flat on wheelset 2, right wheel, shows in the second wheelset's right contact force",
          "[verification]") {
  const std::string file =
      (std::filesystem::temp_directory_path() / ("trackdyn_labels_" + std::to_string(::getpid()) + ".h5")).string();
  const std::vector<double> plain = contact_force(flat_case("", ""), file);
  const double static_force = plain[0];  // the run starts in static equilibrium, every wheel alike
  INFO("wheelset = 2, wheel = \"right\"");
  check_hit(flat_effect(contact_force(flat_case("2", "\"right\""), file), plain), 2 * 1 + 1, static_force);
  // The leading wheelset by its label 1, the left wheel.
  INFO("wheelset = 1, wheel = \"left\"");
  check_hit(flat_effect(contact_force(flat_case("1", "\"left\""), file), plain), 0, static_force);
}
