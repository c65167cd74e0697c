// The rk4 step limit (core/stability.hpp): the stability region against its known points, the predicted limit
// against the measured one on four small cases (bench/cases/stab_*.toml; measured as bench/stable_step does,
// issue 11's criterion), and the one step rule for `run` on a case whose limit the pad damping sets.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "stable_step_measure.hpp"
#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/error.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/simulation.hpp"
#include "trackdyn/core/stability.hpp"
#include "trackdyn/vehicle/statics.hpp"

namespace fs = std::filesystem;
namespace core = trackdyn::core;
using Catch::Matchers::Contains;

namespace {

fs::path bench_cases() {
  const char* src = std::getenv("TRACKDYN_SOURCE_DIR");
  if (src && *src) return fs::path(src) / "bench" / "cases";
  return fs::path(__FILE__).parent_path().parent_path().parent_path() / "bench" / "cases";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The case text with its time_step replaced.
std::string with_step(std::string text, const std::string& step) {
  const std::string key = "time_step = \"10 us\"";
  const auto at = text.find(key);
  REQUIRE(at != std::string::npos);
  return text.replace(at, key.size(), "time_step = \"" + step + "\"");
}

}  // namespace

TEST_CASE("rk4 region: the boundary of |R(z)| <= 1, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24", "[stability]") {
  // Negative real axis: R(-x) = 1 <=> x^3 - 4 x^2 + 12 x - 24 = 0, x = 2.785293563405282 (Hairer & Wanner II,
  // §IV.2 Fig. 2.1); imaginary axis: |R(iy)|^2 = 1 - y^6/72 + y^8/576 = 1 at y = 2 sqrt 2.
  CHECK(core::rk4_stable_step(-1.0) == Approx(2.785293563405282).epsilon(1e-7));
  CHECK(core::rk4_stable_step(-1e5) * 1e5 == Approx(2.785293563405282).epsilon(1e-7));
  CHECK(core::rk4_stable_step({0.0, 1.0}) == Approx(std::sqrt(8.0)).epsilon(1e-7));
  CHECK(core::rk4_stable_step({0.0, -3e4}) * 3e4 == Approx(std::sqrt(8.0)).epsilon(1e-7));
  CHECK(std::isinf(core::rk4_stable_step(0.0)));
  // A real part > 0 counts as 0 (the exact solution grows; rk4 is not to blame).
  CHECK(core::rk4_stable_step({1e-3, 1.0}) == Approx(std::sqrt(8.0)).epsilon(1e-7));
  // Every ray into the left half-plane: |R| = 1 at the step found, > 1 just past it, < 1 at 0.999 of it.
  for (int k = 0; k <= 18; ++k) {
    const double theta = M_PI / 2 + k * (M_PI / 2) / 18;
    const std::complex<double> mu = std::polar(1.0, theta);
    const double s = core::rk4_stable_step(mu);
    INFO("theta = " << theta << ", s = " << s);
    CHECK(core::rk4_amplification(s * mu) == Approx(1.0).margin(1e-6));
    CHECK(core::rk4_amplification(1.001 * s * mu) > 1.0);
    CHECK(core::rk4_amplification(0.999 * s * mu) < 1.0);
    CHECK(core::rk4_stable_step(std::conj(mu)) == Approx(s).epsilon(1e-12));
    // the reach along a ray: 2.83 on the imaginary axis, up to 2.95 near 100 degrees, down to 2.62 near 125
    // degrees, 2.785 on the real axis
    CHECK(s > 2.61);
    CHECK(s < 2.96);
  }
}

TEST_CASE("stability: the predicted rk4 limit lies in [0.85, 1] x the measured one on four cases",
          "[verification]") {
  // Measured: the smallest step that turns the run non-finite or moves its contact-force extremes by more than
  // 1 % of the static wheel load from a run at half the step (bench/stable_step_measure.hpp), over 0.1 s.
  // The prediction passes and 1/0.85 of it fails: predicted / measured lies in [0.85, 1].
  struct Expect {
    const char* file;
    const char* block;    // the block holding most of the limiting Ritz vector
    const char* element;  // the nearest local estimate
  };
  const Expect cases[] = {
      {"stab_rail_modes.toml", "rail", "highest rail mode"},
      {"stab_pad_damping.toml", "rail", "railpad damper between rail and sleeper"},
      {"stab_usp_node.toml", "support_nodes", "USP interface node"},
      {"stab_stiff_contact.toml", "rail", "wheel-rail contact spring"},  // artificial: a linear 20000 kN/mm
  };
  for (const Expect& e : cases) {
    const core::Case c = core::read_case((bench_cases() / e.file).string());
    const core::BuiltModel b = core::build_model(c);
    const core::StabilityEstimate est = core::estimate_stability(b.model, b.scenario, c.simulation.time_step);
    INFO(e.file << ": predicted " << est.h_max * 1e6 << " us, " << est.source);
    REQUIRE(est.converged);
    CHECK_THAT(est.block, Contains(e.block));
    CHECK(est.element == e.element);
    trackdyn::bench::StepTrial trial(b.model, b.scenario, 0.1);
    CHECK_FALSE(trial.fails(est.h_max));
    CHECK(trial.fails(est.h_max / 0.85));
  }
}

TEST_CASE("stability: a step beyond the pad-damping limit is refused by run, naming the damper", "[input]") {
  // The ROSE-like pads (750 kN/mm, 977 kN s/m per seat on rigid sleepers): a real eigenvalue near -4.8e4 1/s
  // puts rk4's region at 58.5 us (measured 58.7 us), 55.6 us accepted. The former estimate (highest rail mode,
  // 2 kHz: h rho <= 2.5) accepted 199 us, and 100 us diverges.
  const std::string text = read_text(bench_cases() / "stab_pad_damping.toml");
  core::RunOptions opt;
  opt.output = (fs::temp_directory_path() / "trackdyn_stability_refused.h5").string();
  std::string message;
  try {
    core::run_case(core::read_case_string(with_step(text, "100 us"), "pad_damping"), opt);
  } catch (const trackdyn::InputError& e) {
    message = e.what();
  }
  INFO(message);
  CHECK_THAT(message, Contains("simulation.time_step: rk4 step too large: 100 us is beyond rk4's stability region"));
  CHECK_THAT(message, Contains("railpad damper between rail and sleeper"));
  CHECK_THAT(message, Contains("use at most 55."));
  CHECK_FALSE(fs::exists(opt.output));
}

TEST_CASE("stability: the linearisation state closes every bed point and puts curved pads on their steepest segment",
          "[stability]") {
  // A pad curve whose steepest segment is its second (300 kN/mm on [1, 2] mm; 50 and 19 kN/mm either side) and a void of 1 mm under sleeper
  // 6: at the linearisation state every bed point carries load, every pad's own compression e = chi_m - r0 S lies
  // in (1, 2) mm, and the contact is the linear law of the Hertz tangent at 2 x the static wheel load.
  const fs::path dir = fs::temp_directory_path() / ("trackdyn_stability_lin_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "pad.csv");
    csv << "0,0\n0.001,5e4\n0.002,3.5e5\n0.01,5e5\n";
  }
  std::string text = read_text(bench_cases() / "stab_rail_modes.toml");
  const std::string pad = "pad = { stiffness = \"120 kN/mm\", damping = \"15 kNs/m\" }";
  const auto at = text.find(pad);
  REQUIRE(at != std::string::npos);
  text.replace(at, pad.size(), "pad = { curve = \"pad.csv\", damping = \"15 kNs/m\" }");
  text += "[[void]]\nsleepers = 6\ngap = \"1 mm\"\n";
  const core::Case c = core::read_case_string(text, (dir / "case.toml").string());
  const core::BuiltModel b = core::build_model(c);
  const core::Model& m = b.model;
  const core::Linearised lin = core::linearisation_state(m, b.scenario);
  core::Workspace ws(m);
  const core::Rhs rhs(m, lin.scenario, ws);
  core::State d(lin.x.size());
  rhs(lin.x, d, 0.0);
  bool void_seen = false;
  for (int i = 0; i < m.num_sleepers(); ++i)
    for (std::size_t p = 0; p < m.sleepers[i].bed.size(); ++p) void_seen = void_seen || m.sleepers[i].bed[p].gap > 0;
  CHECK(void_seen);
  for (Eigen::Index k = 0; k < ws.bed_force.size(); ++k) {
    INFO("bed point " << k);
    CHECK(ws.bed_force[k] > 0.0);
  }
  const double r0 = m.rail.residual_flexibility;
  for (int i = 0; i < m.num_sleepers(); ++i)
    for (int r = 0; r < 2; ++r) {
      const double chi_m = ws.seat_u[r][i] - ws.sleeper_seat_u[2 * i + r];
      // the pad's own compression, as the railpads element finds it (contact::series_pad)
      const double e = chi_m - r0 * m.sleepers[i].pad.series_spring(chi_m, r0);
      INFO("sleeper " << i << ", rail " << r << ": e = " << e);
      CHECK(e > 0.001);
      CHECK(e < 0.002);
    }
  REQUIRE(lin.scenario.contact_override.size() == 1);
  CHECK(lin.scenario.contact_override[0].model == trackdyn::contact::ContactModel::kLinear);
  const double load = trackdyn::vehicle::static_wheel_loads(*m.vehicle, true)[0];
  CHECK(lin.scenario.contact_override[0].linear.stiffness ==
        Approx(m.contact[0].stiffness_at_load(core::kContactOverload * load)));
  fs::remove_all(dir);
}

TEST_CASE("stability: the switching bound of a USP interface node on ballast that can lift", "[stability]") {
  // contact/support.hpp's node: closed rate b = (k_u + k_b)/(c_u + c_b), open rate a = k_u/c_u. Values per sleeper
  // (the law is homogeneous in k and c together, so a bed point's share gives the same bound).
  auto stack = [](double ku, double cu, double kb, double cb) {
    trackdyn::contact::SupportPoint p;
    p.has_usp = true;
    p.k_usp = ku;
    p.c_usp = cu;
    p.k_ballast = kb;
    p.c_ballast = cb;
    p.tensionless = true;
    return p;
  };
  // The bridge stack of cases/transition.toml and cases/bench/transition_120.toml: an independent iteration of the
  // same scalar rk4 map (Python, 41 open starts, 3000 steps each, 25 bisections) gives h b = 1.7676; the full
  // transition_120 run holds 16 of a bridge sleeper's 20 nodes open at h b = 2.06 (VALIDATION.md "rk4 step limit").
  const trackdyn::contact::SupportPoint bridge = stack(1e8, 1e4, 9e8, 6e4);
  const double b = trackdyn::contact::node_rate_constant(bridge);
  CHECK(core::rk4_switching_step(bridge) * b == Approx(1.7676).margin(2e-3));
  // Scaled to a bed point's share (1/20): the same bound.
  CHECK(core::rk4_switching_step(stack(5e6, 5e2, 4.5e7, 3e3)) ==
        Approx(core::rk4_switching_step(bridge)).epsilon(1e-6));
  // A bracket on a grid of stacks: no rk4 stage overshoots a relaxation of rate rho while h rho < 1.2956 (the root
  // of the fourth stage's factor 1 + z + z^2/2 + z^3/4), so no spurious open state can form below that; and no
  // step beyond the region's reach on the stiffer branch, 2.7853 / max(a, b), is ever returned finite.
  for (double ku : {1e7, 1e8, 1e9})
    for (double cu : {1e3, 1e4, 6e4})
      for (double kb : {1e8, 9e8})
        for (double cb : {0.0, 1e4, 6e4, 1e5}) {
          const trackdyn::contact::SupportPoint p = stack(ku, cu, kb, cb);
          const double rho = std::max(trackdyn::contact::node_rate_constant(p), ku / cu);
          const double h = core::rk4_switching_step(p);
          INFO("ku " << ku << " cu " << cu << " kb " << kb << " cb " << cb << ": h rho = " << h * rho);
          CHECK(h * rho >= 1.2956);
          if (std::isfinite(h)) CHECK(h * rho <= 2.7853);
        }
  // No node that can open: no bound.
  trackdyn::contact::SupportPoint bilateral = bridge;
  bilateral.tensionless = false;
  CHECK(std::isinf(core::rk4_switching_step(bilateral)));
  trackdyn::contact::SupportPoint plain;
  plain.k_ballast = 9e8;
  plain.c_ballast = 6e4;
  CHECK(std::isinf(core::rk4_switching_step(plain)));
}
