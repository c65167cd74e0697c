// Samples and summary peaks from each rk4 step's cubic Hermite interpolant (core/src/simulation.cpp run_rk4,
// hermite.hpp), and the automatic step (time_step.hpp, docs/case-format.md "Step").
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>

#include "sim_support.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/hermite.hpp"
#include "trackdyn/core/simulation.hpp"
#include "trackdyn/core/stability.hpp"
#include "trackdyn/core/time_step.hpp"

namespace {

namespace fs = std::filesystem;
using trackdyn::core::State;

TEST_CASE("Hermite interpolant: exact for a cubic", "[unit]") {
  // p(t) = 1 + 2t - 3t^2 + t^3 and p' on [0.5, 0.5 + 0.25], two components (p and 2p)
  auto p = [](double t) { return 1 + 2 * t - 3 * t * t + t * t * t; };
  auto dp = [](double t) { return 2 - 6 * t + 3 * t * t; };
  const double t0 = 0.5, h = 0.25;
  State x0(2), f0(2), x1(2), f1(2), out(2);
  x0 << p(t0), 2 * p(t0);
  f0 << dp(t0), 2 * dp(t0);
  x1 << p(t0 + h), 2 * p(t0 + h);
  f1 << dp(t0 + h), 2 * dp(t0 + h);
  for (double s : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    trackdyn::core::hermite_interpolate(x0, f0, x1, f1, h, s, out);
    CHECK(out[0] == Approx(p(t0 + s * h)).epsilon(1e-14));
    CHECK(out[1] == Approx(2 * p(t0 + s * h)).epsilon(1e-14));
  }
}

/// Largest error of rk4 + Hermite sampling on x'' = -w^2 x, x = sin(w t), over one period with `per_period`
/// steps, sampled at 7 points inside every step (none on a step end).
double oscillator_error(int per_period) {
  const double w = 2 * M_PI;  // period 1
  const double h = 1.0 / per_period;
  trackdyn::test::Stepper stepper;
  auto sys = [w](const State& x, State& d, double) {
    d.resize(2);
    d[0] = x[1];
    d[1] = -w * w * x[0];
  };
  State x(2), f(2), x0(2), f0(2), xs(2);
  x << 0.0, w;
  double err = 0.0;
  for (int k = 0; k < per_period; ++k) {
    const double t = k * h;
    sys(x, f, t);
    x0 = x;
    f0 = f;
    stepper.do_step(sys, x, f, t, h);
    State f1(2);
    sys(x, f1, t + h);
    for (int i = 1; i <= 7; ++i) {
      const double s = i / 8.0 + 0.013;  // off any simple fraction of the step
      trackdyn::core::hermite_interpolate(x0, f0, x, f1, h, s, xs);
      err = std::max(err, std::abs(xs[0] - std::sin(w * (t + s * h))));
    }
  }
  return err;
}

TEST_CASE("Hermite sampling between rk4 steps of a linear oscillator: error O(h^4)", "[unit]") {
  const double e20 = oscillator_error(20), e40 = oscillator_error(40), e80 = oscillator_error(80);
  INFO("errors " << e20 << " " << e40 << " " << e80);
  // fourth order: halving h divides the error by 2^4 = 16 (measured 15.4 and 15.9)
  CHECK(e20 / e40 > 13.0);
  CHECK(e20 / e40 < 19.0);
  CHECK(e40 / e80 > 14.0);
  CHECK(e40 / e80 < 18.0);
  CHECK(e20 < 1e-3);  // 20 steps per period (kStepsPerPeriod): measured 4.9e-4 of the amplitude
}

/// One wheelset on 20 rigid sleepers from x = 4 m to 8 m at 100 km/h (window 7..8 m), with `extra` appended.
std::string small_case(const std::string& step, const std::string& rate, const std::string& extra) {
  std::ostringstream s;
  s << "title = \"hermite sampling\"\n[simulation]\nspeed = \"100 km/h\"\nstart = \"4 m\"\nend = \"8 m\"\n"
    << "time_step = \"" << step << "\"\noutput_rate = \"" << rate << "\"\n"
    << trackdyn::test::kRailTable << "max_frequency = \"1.5 kHz\"\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"270 kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\nend_clearance = \"1 m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = 20\nspacing = \"0.6 m\"\n"
    << "pad = { stiffness = \"200 kN/mm\", damping = \"30 kNs/m\" }\n"
    << "ballast = { stiffness = \"150 kN/mm\", damping = \"80 kNs/m\" }\n"
    << "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"1.8 t\", radius = \"0.46 m\", load = \"120 kN\" }\n"
    << extra;
  return s.str();
}

const char* kDip = "[[irregularity]]\nrails = \"both\"\nshape = \"cosine\"\nx = \"5.5 m\"\nlength = \"0.5 m\"\n"
                   "depth = \"0.3 mm\"\n";

struct Out {
  trackdyn::core::RunSummary summary;
  std::vector<double> time, force;
};

Out run(const std::string& text, const std::string& tag) {
  const fs::path out =
      fs::temp_directory_path() / ("trackdyn_hermite_" + std::to_string(getpid()) + "_" + tag + ".h5");
  trackdyn::core::RunOptions o;
  o.output = out.string();
  Out r;
  r.summary = trackdyn::core::run_case(trackdyn::core::read_case_string(text, "hermite"), o);
  r.time = trackdyn::core::read_dataset(o.output, "/time");
  r.force = trackdyn::core::read_dataset(o.output, "/contact/force");
  fs::remove(out);
  return r;
}

TEST_CASE("rk4 samples: a step that does not divide the sample interval", "[verification]") {
  // The reference: 2.5 us, 100 samples per 250 us interval, every sample on a step end. 7 us and 60 us do not
  // divide 250 us: a sample every 35.7 and 4.17 steps, inside a step (the pulse test below has 10 per step).
  const Out ref = run(small_case("2.5 us", "4 kHz", kDip), "ref");
  const double f_static = ref.summary.static_force[0];
  for (const char* step : {"7 us", "60 us"}) {
    INFO("step " << step);
    const Out r = run(small_case(step, "4 kHz", kDip), "odd");
    CHECK(r.summary.time_step == Approx(std::string(step) == "7 us" ? 7e-6 : 60e-6).epsilon(1e-15));
    REQUIRE(r.time.size() == ref.time.size());  // samples t_k = k / rate up to the last step end
    double d = 0.0;
    for (std::size_t k = 0; k < r.time.size(); ++k) {
      CHECK(r.time[k] == static_cast<double>(k) / 4000.0);
      d = std::max(d, std::abs(r.force[2 * k] - ref.force[2 * k]));
    }
    // rk4's own error at 60 us on the 0.5 m dip plus the O(h^4) interpolant between the steps: measured 7.3e-6
    // (60 us) and 1.2e-7 (7 us) of the static load on the samples, 1.1e-6 and 1e-9 on the summary maximum
    CHECK(d < 5e-5 * f_static);
    CHECK(std::abs(r.summary.max_force[0] - ref.summary.max_force[0]) < 1e-5 * f_static);
  }
}

TEST_CASE("rk4 summary peaks: a pulse shorter than a step is caught at the samples", "[verification]") {
  // A 20 um cosine bump (depth < 0) 0.2 v h long, centred 0.3 h into a step of h = 100 us: the step's stages sit
  // at 0, h/2 and h, so no step end and no stage sees it; the 100 kHz samples (every 0.1 h) do, from the
  // interpolated state and the exact excitation at their time.
  const double v = 100.0 / 3.6, h = 100e-6;
  const long k = 1260;  // wheel at x = 4 m + v k h = 7.5 m, inside the window 7..8 m
  const double length = 0.2 * v * h;
  const double x0 = 4.0 + v * (k + 0.3) * h - 0.5 * length;
  std::ostringstream bump;
  bump << std::setprecision(17) << "[[irregularity]]\nrails = \"both\"\nshape = \"cosine\"\nx = \"" << x0
       << " m\"\nlength = \"" << length << " m\"\ndepth = \"-20 um\"\n";
  const Out r = run(small_case("100 us", "100 kHz", bump.str()), "pulse");
  const Out smooth = run(small_case("100 us", "100 kHz", ""), "smooth");
  const double f_static = r.summary.static_force[0];
  double sampled = 0.0;  // the largest sampled force while the wheel is in the window 7..8 m
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const double x = 4.0 + v * r.time[i];
    if (x >= 7.0 && x <= 8.0) sampled = std::max(sampled, r.force[2 * i]);
  }
  INFO("static " << f_static << " max " << r.summary.max_force[0] << " without the bump "
                 << smooth.summary.max_force[0]);
  CHECK(r.summary.max_force[0] == sampled);  // the summary sees every sample
  // the bump's +20 um on the contact spring (about 1e9 N/m at this load): some 19 kN at the sample of its crest,
  // well above the smooth track's peak (before, the tracker saw step ends only and both maxima were equal)
  CHECK(r.summary.max_force[0] > smooth.summary.max_force[0] + 0.1 * f_static);
  // in_window still counts steps: (8 - 7) m / (v h) = 360 steps
  CHECK(std::abs(r.summary.in_window[0] - 1.0 / (v * h)) <= 1.0);
}

TEST_CASE("time_step = auto: h_auto = min(0.8 h_stable, h_switch, h_acc), each term named", "[unit]") {
  namespace core = trackdyn::core;
  auto choose = [](const std::string& text) {
    const core::Case c = core::read_case_string(text, "auto");
    const core::BuiltModel b = core::build_model(c);
    return std::make_pair(core::choose_time_step(c, b.model, b.scenario),
                          core::estimate_stability(b.model, b.scenario, 0.0));
  };
  const std::string base = small_case("auto", "10 kHz", "");
  {
    const auto [step, est] = choose(base);
    CHECK(step.automatic);
    CHECK(step.h_stable == Approx(0.8 * est.h_linear).epsilon(1e-15));
    REQUIRE(step.terms.size() == 1);
    CHECK(step.terms[0].what == "contact resonance (wheelset 1)");
    CHECK(step.h_acc == Approx(1.0 / (20.0 * step.terms[0].frequency)).epsilon(1e-15));
    const double expect = std::min(step.h_stable, step.h_acc);
    CHECK(step.h <= expect);
    CHECK(step.h > (1.0 - 1e-2) * expect);  // rounded down to three digits
  }
  {
    // a 20 mm dip at 100 km/h: v / l = 1389 Hz sets h_acc = 36 us
    const auto [step, est] = choose(
        base + "[[irregularity]]\nshape = \"cosine\"\nx = \"5.5 m\"\nlength = \"20 mm\"\ndepth = \"0.1 mm\"\n");
    REQUIRE(step.terms.size() == 2);
    CHECK(step.terms[0].frequency == Approx(100.0 / 3.6 / 0.02).epsilon(1e-14));
    CHECK(step.h == Approx(36e-6).epsilon(1e-12));
    CHECK(step.source == "accuracy: 20 steps per period of the irregularity 1 (cosine, 0.02 m) (1380 Hz)");
  }
  {
    // the summary low-pass and, with resolve_rail_modes, the rail modes up to the output's Nyquist frequency
    const auto [step, est] = choose(base + "[summary]\nlowpass = \"400 Hz\"\n");
    CHECK(step.terms.back().what == "summary.lowpass");
    CHECK(step.terms.back().frequency == 400.0);
    const std::string rail = small_case("auto", "2 kHz", "");
    const std::string with_rail =
        rail.substr(0, rail.find("start =")) + "resolve_rail_modes = true\n" + rail.substr(rail.find("start ="));
    const auto [r, e2] = choose(with_rail);
    CHECK(r.terms.back().frequency == 1000.0);  // output_rate / 2, below the 1.5 kHz rail modes
    CHECK(r.h == Approx(50e-6).epsilon(1e-12));
  }
  {
    // a fixed step is kept (require_stable_step judges it)
    const auto [step, est] = choose(small_case("7 us", "10 kHz", ""));
    CHECK_FALSE(step.automatic);
    CHECK(step.h == 7e-6);
    CHECK(step.source == "fixed (simulation.time_step)");
  }
}

}  // namespace
