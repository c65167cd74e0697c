// The largest usable rk4 step of a case, measured (bench/stable_step_measure.hpp: non-finite, or contact-force
// extremes more than 1 % of the static wheel load from a run at half the step), against the predicted one
// (core/stability.hpp's h_max). The measured limit is the smallest failing step, found by bisection to 0.5 %,
// starting from the prediction. The estimate is timed (min of 5 calls; of 20 with seconds = 0, which only times
// it, with one right-hand-side call for scale).
// Usage: stable_step CASE.toml [seconds]   (default 0.1 s of simulated time per trial run)
//        stable_step CASE.toml seconds scan K M   (every M-th step of a 1 % scan from the prediction, from the K-th)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "stable_step_measure.hpp"
#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/stability.hpp"

namespace core = trackdyn::core;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: stable_step CASE.toml [seconds]\n");
    return 2;
  }
  const double seconds = argc > 2 ? std::atof(argv[2]) : 0.1;
  const core::Case c = core::read_case(argv[1]);
  const core::BuiltModel built = core::build_model(c);
  const core::Model& m = built.model;
  const core::Scenario& sc = built.scenario;

  core::StabilityEstimate est;
  double best = INFINITY;
  const int repeats = seconds > 0 ? 5 : 20;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    est = core::estimate_stability(m, sc, c.simulation.time_step);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("states %d\n", m.layout.size());
  std::printf("predicted: %.6g us (region's limit %.6g us), lambda = %.6g %+.6gi 1/s (%s); %d Jacobian products, "
              "%.3g ms (min of %d)\n",
              est.h_max * 1e6, est.h_region * 1e6, est.lambda.real(), est.lambda.imag(), est.source.c_str(),
              est.products, best * 1e3, repeats);
  for (const core::RitzValue& r : est.ritz)
    std::printf("  ritz %.6g %+.6gi 1/s  h %.6g us  block %s\n", r.lambda.real(), r.lambda.imag(),
                r.h_stable * 1e6, r.block.c_str());
  std::fflush(stdout);
  if (!(seconds > 0)) {
    trackdyn::core::Workspace ws(m);
    const trackdyn::core::Rhs rhs(m, sc, ws);
    trackdyn::core::State x = trackdyn::core::State::Zero(m.layout.size()), d(m.layout.size());
    double call = INFINITY;
    for (int k = 0; k < 200; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      rhs(x, d, 0.0);
      call = std::min(call, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf("one right-hand side %.3g us (min of 200); estimate = %.1f right-hand sides\n", call * 1e6,
                best / call);
    return 0;
  }

  trackdyn::bench::StepTrial trial(m, sc, seconds);
  if (argc > 5 && std::string(argv[3]) == "scan") {
    // The deviation is not monotone in h where interface nodes switch (a step may fail and a larger one pass), so
    // the smallest failing step needs a scan: steps h_max (1 + 0.01 j) for j = k, k + M, k + 2M, ... up to the
    // region's limit (two processes with M = 2 share the scan).
    const int k0 = std::atoi(argv[4]), every = std::atoi(argv[5]);
    for (int j = k0;; j += every) {
      const double h = est.h_max * (1.0 + 0.01 * j);
      if (h > 1.005 * est.h_region) break;
      std::printf("scan %.6g us (%.3f x predicted, %.3f x region): extremes %.3g %% of the static wheel load\n",
                  h * 1e6, h / est.h_max, h / est.h_region, 100 * trial.deviation(h));
      std::fflush(stdout);
    }
    return 0;
  }
  if (std::isfinite(est.h_max))
    std::printf("at the predicted step: extremes %.3g %% of the static wheel load from a run at half of it\n",
                100 * trial.deviation(est.h_max));
  double lo = 0.5 * est.h_max, hi = 0;
  if (!std::isfinite(lo)) lo = c.simulation.time_step;
  if (trial.fails(lo)) {
    std::printf("half the predicted step %.6g us already fails\n", lo * 1e6);
    return 1;
  }
  for (double h = std::isfinite(est.h_max) ? est.h_max : 2 * lo;; h *= 1.25) {
    if (trial.fails(h)) {
      hi = h;
      break;
    }
    lo = h;
  }
  while (hi - lo > 5e-3 * lo) {
    const double mid = 0.5 * (lo + hi);
    (trial.fails(mid) ? hi : lo) = mid;
  }
  std::printf("measured: smallest failing step %.6g us (passes at %.6g us), over %g s; static wheel load %.6g kN\n",
              hi * 1e6, lo * 1e6, seconds, trial.wheel_load() / 1e3);
  std::printf("ratio predicted / measured = %.4f (region's limit / measured = %.4f)\n", est.h_max / hi,
              est.h_region / hi);
  return 0;
}
