// Issue 9: the one exception-to-exit-status mapping (app/exit_status.hpp) and case_hash over the contents of the
// table files a case reads (pad curve, rail irregularity profile, wheel out-of-roundness profile).
#include <catch2/catch.hpp>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include "exit_status.hpp"
#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/error.hpp"
#include "trackdyn/core/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using namespace trackdyn;

template <typename E>
int status_of(const E& e) {
  try {
    throw e;
  } catch (...) {
    return app::report_current_exception();
  }
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << text;
  REQUIRE(f.good());
}

/// A folder of its own under the build's temporary directory, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "trackdyn_robust_XXXXXX").string();
    REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
    path = tmpl;
  }
  ~TempDir() { fs::remove_all(path); }
};

// The tiny track of tests/sweep/tiny.toml with a pad curve, a measured rail profile and a wheel profile.
constexpr const char* kCase = R"(title = "case_hash over table files"
[simulation]
speed = "100 km/h"
time_step = "50 us"
output_rate = "5 kHz"
start = "2 m"
end = "5 m"
[rail]
profile = "60E1"
max_frequency = "1 kHz"
[sleeper]
model = "rigid"
mass = "270 kg"
support = "rail-seats"
[track]
end_clearance = "1 m"
[[section]]
name = "a"
sleepers = 20
spacing = "0.6 m"
pad = { curve = "pad.csv", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[[irregularity]]
shape = "profile"
file = "rail.csv"
[[wheel_defect]]
shape = "profile"
file = "wheel.csv"
[vehicle]
type = "wheelset"
wheelset = { mass = "1.8 t", radius = "0.46 m", load = "150 kN" }
)";

}  // namespace

TEST_CASE("every exception maps to one documented exit status", "[robust][exit]") {
  CHECK(status_of(InputError("x")) == 1);
  CHECK(status_of(NumericalError("x")) == 2);
  CHECK(status_of(OutputError("x")) == 3);
  CHECK(status_of(std::bad_alloc()) == 4);
  CHECK(status_of(std::runtime_error("x")) == 4);
  CHECK(status_of(Error("x")) == 4);
  CHECK(status_of(42) == 4);
  CHECK(app::exit_status_for_signal(SIGINT) == 130);
  CHECK(app::exit_status_for_signal(SIGTERM) == 143);
}

TEST_CASE("case_hash covers the bytes of every table file, not only its path", "[robust][hash]") {
  const TempDir dir;
  write(dir.path / "case.toml", kCase);
  const std::string pad = "chi [m], F [N]\n0, 0\n0.001, 120000\n0.002, 260000\n";
  const std::string rail = "x [m], z [m]\n0, 0\n10, 0.0001\n20, 0\n";
  const std::string wheel = "angle [rad], depth [m]\n0, 0\n3.14159, 0.00005\n6.28318, 0\n";
  write(dir.path / "pad.csv", pad);
  write(dir.path / "rail.csv", rail);
  write(dir.path / "wheel.csv", wheel);
  const std::string path = (dir.path / "case.toml").string();
  const std::string h0 = core::case_hash(core::read_case(path));
  CHECK(core::case_hash(core::read_case(path)) == h0);  // deterministic

  // One number changed in each file in turn (same path, same length), then put back.
  const struct {
    const char* file;
    std::string text, edited;
  } edits[] = {{"pad.csv", pad, "chi [m], F [N]\n0, 0\n0.001, 130000\n0.002, 260000\n"},
               {"rail.csv", rail, "x [m], z [m]\n0, 0\n10, 0.0002\n20, 0\n"},
               {"wheel.csv", wheel, "angle [rad], depth [m]\n0, 0\n3.14159, 0.00006\n6.28318, 0\n"}};
  for (const auto& e : edits) {
    INFO(e.file);
    write(dir.path / e.file, e.edited);
    CHECK(core::case_hash(core::read_case(path)) != h0);
    write(dir.path / e.file, e.text);
    CHECK(core::case_hash(core::read_case(path)) == h0);
  }
}
