// `analysis = "static"` (equilibrium at each load position, docs/case-format.md [simulation]) against the dynamic solver
// run so slowly that it is quasi-static: a wheelset with a dead load rolls two bays at 1 km/h (rk4 from the
// static state at the start) and passes the static analysis' positions; its contact force and rail deflection
// under the wheel there must be the static ones.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "approx.hpp"
#include "sim_support.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/simulation.hpp"
#include "trackdyn/core/stability.hpp"

namespace {

constexpr double kSpeed = 1.0 / 3.6;  // 1 km/h [m/s]
/// Two bays, from sleeper 9 to sleeper 11, so that positions over sleepers are among those compared: there the
/// wheel-pad cross terms of pads 0.6 m away are at the edge of their range (with the sharp cut they had before
/// the taper, the slow run was 0.47 % off statics there).
constexpr double kStart = 5.1;  // [m]
constexpr double kEnd = 6.3;    // [m]
constexpr double kStaticStep = 0.1;   // [m]: 13 positions
constexpr double kStep = 20e-6;       // rk4 step [s]

/// The target. What separates the slow run from statics is of order V: the pad and ballast dampers
/// see the deflection's rate V du/dx (c V |du/dx| ~ 15 kNs/m x 0.28 m/s x 1e-3 ~ 4 N of ~40 kN pad force,
/// 1e-4) and inertia of order (V / c_wave)^2, far smaller.
constexpr double kQuasiStaticRel = 1e-3;

std::string case_text(bool static_analysis) {
  std::ostringstream s;
  s.precision(17);
  s << "title = \"static analysis vs slow dynamics\"\n[simulation]\nanalysis = \""
    << (static_analysis ? "static" : "dynamic") << "\"\nspeed = \"" << kSpeed << " m/s\"\nstart = \"" << kStart
    << " m\"\nend = \"" << kEnd << " m\"\nstatic_step = \"" << kStaticStep << " m\"\ntime_step = \"" << kStep << " s\"\n"
    << trackdyn::test::kRailTable << "max_frequency = \"1.5 kHz\"\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"270 kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\nend_clearance = \"1 m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = 21\nspacing = \"0.6 m\"\n"
    << "pad = { stiffness = \"120 kN/mm\", damping = \"15 kNs/m\" }\n"
    << "ballast = { stiffness = \"180 kN/mm\", damping = \"60 kNs/m\" }\n"
    << "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"1.8 t\", radius = \"0.46 m\", load = \"150 kN\" }\n";
  return s.str();
}

}  // namespace

TEST_CASE("static analysis: a wheelset rolling two bays at 1 km/h reproduces analysis = static",
          "[verification]") {
  // The static analysis through the production driver, read back from its HDF5 file.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("trackdyn_static_analysis_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "static.h5").string();
  trackdyn::core::RunOptions opt;
  opt.output = file;
  trackdyn::core::run_case(trackdyn::core::read_case_string(case_text(true), "static"), opt);
  REQUIRE(trackdyn::core::read_string_attribute(file, "/", "status") == "complete");
  std::vector<hsize_t> shape;
  const std::vector<double> position = trackdyn::core::read_dataset(file, "/vehicle/position");
  const std::vector<double> force = trackdyn::core::read_dataset(file, "/contact/force", &shape);
  const std::vector<double> rail = trackdyn::core::read_dataset(file, "/rail/displacement_under_wheel");
  std::filesystem::remove_all(dir);
  const int npos = static_cast<int>(std::lround((kEnd - kStart) / kStaticStep)) + 1;
  REQUIRE(static_cast<int>(position.size()) == npos);
  REQUIRE(shape.size() == 3);
  REQUIRE(shape[0] == static_cast<hsize_t>(npos));

  // The slow dynamic run, sampled when the wheel passes each static position (t_k = k static_step / V).
  const auto built = trackdyn::test::build(case_text(false));
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  REQUIRE(trackdyn::core::estimate_stability(m, scenario, kStep).h_rho <= trackdyn::core::kRk4StabilityLimit);
  trackdyn::core::Workspace ws(m);
  trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size());
  trackdyn::core::solve_static(m, scenario, ws, x, 0.0);
  const long per_position = std::lround(kStaticStep / kSpeed / kStep);
  REQUIRE(std::abs(per_position * kStep * kSpeed - kStaticStep) < 1e-12);
  std::vector<double> dyn_force = {0.0}, dyn_rail = {0.0}, dyn_x = {0.0};
  {
    trackdyn::core::State d(x.size());
    trackdyn::core::Rhs(m, scenario, ws)(x, d, 0.0);
    dyn_force[0] = ws.contact_force[0];
    dyn_rail[0] = ws.rail_u_wheel[0];
    dyn_x[0] = ws.wheel_x[0];
  }
  long k = 0;
  trackdyn::test::integrate_rk4(m, scenario, ws, x, 0.0, kStep, per_position * (npos - 1),
                                [&](const trackdyn::core::State&, double) {
                                  if (++k % per_position) return;
                                  dyn_force.push_back(ws.contact_force[0]);
                                  dyn_rail.push_back(ws.rail_u_wheel[0]);
                                  dyn_x.push_back(ws.wheel_x[0]);
                                });
  REQUIRE(static_cast<int>(dyn_force.size()) == npos);
  double worst_f = 0, worst_u = 0;
  const std::size_t stride = shape[1] * shape[2];  // wheelset 0, rail 0 of each position
  for (int i = 0; i < npos; ++i) {
    const double fs = force[i * stride], us = rail[i * stride];
    INFO("x = " << position[i] << " m (dynamic " << dyn_x[i] << " m): force static " << fs << " N, dynamic "
                << dyn_force[i] << " N; rail static " << us << " m, dynamic " << dyn_rail[i] << " m");
    CHECK_THAT(dyn_x[i], trackdyn::test::WithinAbs(position[i], 1e-9));
    CHECK_THAT(dyn_force[i], trackdyn::test::WithinRel(fs, kQuasiStaticRel));
    CHECK_THAT(dyn_rail[i], trackdyn::test::WithinRel(us, kQuasiStaticRel));
    worst_f = std::max(worst_f, std::abs(dyn_force[i] - fs) / fs);
    worst_u = std::max(worst_u, std::abs(dyn_rail[i] - us) / us);
  }
  std::cout << "[test_static_analysis] " << npos << " positions " << kStart << ".." << kEnd
            << " m: static force range " << *std::min_element(force.begin(), force.end()) << ".."
            << *std::max_element(force.begin(), force.end()) << " N; largest relative difference, contact force "
            << worst_f << ", rail deflection under the wheel " << worst_u << "\n";
}
