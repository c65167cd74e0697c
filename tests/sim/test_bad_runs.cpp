// Runs that fail, each at its own stage (reader, model builder, rk4 stability check, static solver, a run
// that turns non-finite): every tests/sim/bad_runs/NAME.toml must fail in run_case with a message containing
// each line of NAME.expect, and no output file may be left marked complete (either none, or the root
// attribute status = "partial", docs/outputs.md). A control run of the same track that succeeds proves the harness
// can tell the two apart.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/error.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/simulation.hpp"

namespace fs = std::filesystem;

namespace {

fs::path bad_runs_dir() {
  const char* src = std::getenv("TRACKDYN_SOURCE_DIR");
  if (src && *src) return fs::path(src) / "tests" / "sim" / "bad_runs";
  return fs::path(__FILE__).parent_path() / "bad_runs";
}

/// A fresh temporary folder, removed at the end of the scope.
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("trackdyn_bad_runs_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// "" when the file does not exist, else its root status attribute.
std::string file_status(const fs::path& file) {
  if (!fs::exists(file)) return "";
  return trackdyn::core::read_string_attribute(file.string(), "/", "status");
}

}  // namespace

TEST_CASE("bad runs: each fails at its stage with its message and leaves no complete file", "[input]") {
  const fs::path dir = bad_runs_dir();
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 6);
  TempDir tmp;
  for (const fs::path& f : files) {
    const fs::path expect = fs::path(f).replace_extension(".expect");
    const fs::path out = tmp.path / f.filename().replace_extension(".h5");
    INFO(f.filename().string());
    REQUIRE(fs::exists(expect));
    std::string message = "(no error)";
    bool failed = false;
    try {
      trackdyn::core::RunOptions opt;
      opt.output = out.string();
      trackdyn::core::run_case(trackdyn::core::read_case(f.string()), opt);
    } catch (const trackdyn::Error& e) {
      failed = true;
      message = e.what();
    }
    INFO(message);
    std::cout << "[test_bad_runs] " << f.filename().string() << ": " << message.substr(0, message.find('\n'))
              << " | file: " << (fs::exists(out) ? "status " + file_status(out) : std::string("none")) << "\n";
    CHECK(failed);
    std::istringstream in(read_text(expect));
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      ++lines;
      // Expectations name the file relative to bad_runs/; the reader names it as given.
      std::string needle = line;
      if (needle.rfind(f.filename().string(), 0) == 0)
        needle = f.string() + needle.substr(f.filename().string().size());
      CHECK(message.find(needle) != std::string::npos);
    }
    CHECK(lines >= 1);
    // A failed run never takes the final path; what it wrote stays OUT.part, marked partial (docs/outputs.md).
    CHECK_FALSE(fs::exists(out));
    const std::string status = file_status(out.string() + ".part");
    INFO("output status '" << status << "'");
    CHECK((status.empty() || status == "partial"));
  }
}

TEST_CASE("bad runs: the control (the stability case with a stable step) completes", "[input]") {
  std::string text = read_text(bad_runs_dir() / "stability_step.toml");
  const std::string bad_step = "time_step = \"400 us\"";
  const auto at = text.find(bad_step);
  REQUIRE(at != std::string::npos);
  text.replace(at, bad_step.size(), "time_step = \"10 us\"");
  TempDir tmp;
  const fs::path out = tmp.path / "control.h5";
  trackdyn::core::RunOptions opt;
  opt.output = out.string();
  const trackdyn::core::RunSummary s =
      trackdyn::core::run_case(trackdyn::core::read_case_string(text, "control"), opt);
  CHECK(s.status == "complete");
  CHECK(file_status(out) == "complete");
}

TEST_CASE("bad runs: a state that turns non-finite stops the run with exit-2 semantics and a partial file",
          "[input]") {
  // No physical input the reader and the step check accept diverges reliably any more (the check now counts pad
  // curves by their steepest segment), so the non-finite path is driven through the API: the case's rail
  // damping ratio is set to -0.95 after reading (the reader refuses it), which makes every rail mode grow like
  // exp(0.95 omega t); at 50 km/h the run lasts 0.144 s and the 1.5 kHz modes overflow long before its end.
  std::string text = read_text(bad_runs_dir() / "stability_step.toml");
  const std::string bad_step = "time_step = \"400 us\"";
  const auto at = text.find(bad_step);
  REQUIRE(at != std::string::npos);
  text.replace(at, bad_step.size(), "time_step = \"10 us\"");
  trackdyn::core::Case c = trackdyn::core::read_case_string(text, "non-finite");
  c.rail.damping.ratio = -0.95;
  c.simulation.speed = 50.0 / 3.6;  // 0.144 s: exp(0.95 x 9.4e3 x 0.144) overflows whatever the seed
  TempDir tmp;
  const fs::path out = tmp.path / "non_finite.h5";
  trackdyn::core::RunOptions opt;
  opt.output = out.string();
  std::string message, block;
  try {
    trackdyn::core::run_case(c, opt);
  } catch (const trackdyn::NumericalError& e) {
    message = e.what();
    block = e.block();
  }
  INFO(message);
  CHECK(message.find("the state turned non-finite") != std::string::npos);
  CHECK((block.rfind("left_rail.", 0) == 0 || block.rfind("right_rail.", 0) == 0));  // the growing modes are a rail's
  CHECK_FALSE(fs::exists(out));  // only a complete run takes the final path
  CHECK(file_status(out.string() + ".part") == "partial");
}
