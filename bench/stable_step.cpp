// The largest stable rk4 step of a case, measured: rk4 (Boost.Odeint, as core/src/simulation.cpp steps) from
// the static state with the vehicle at its start, over `seconds` of the run (default 0.5 s), for steps h found
// by bisection; a step counts as unstable when the state turns non-finite or grows beyond 1e3 times its static
// size. An unstable mode that grows by less than a factor 1e3 over the run (h within a fraction of a percent of
// the limit) passes, so the result is an upper bound within the bisection's 0.1 %. It bypasses the input check
// (core/stability.hpp), whose estimate it prints alongside.
// Usage: stable_step CASE.toml [seconds]
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/stability.hpp"
#include "trackdyn/core/static_solver.hpp"

namespace core = trackdyn::core;
namespace odeint = boost::numeric::odeint;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: stable_step CASE.toml [seconds]\n");
    return 2;
  }
  const double seconds = argc > 2 ? std::atof(argv[2]) : 0.5;
  const core::Case c = core::read_case(argv[1]);
  const core::BuiltModel built = core::build_model(c);
  const core::Model& m = built.model;
  const core::Scenario& sc = built.scenario;
  core::Workspace ws(m);
  core::State x0 = core::State::Zero(m.layout.size());
  core::solve_static(m, sc, ws, x0, 0.0);
  const double scale = x0.cwiseAbs().maxCoeff();
  const core::Rhs rhs(m, sc, ws);
  auto system = [&rhs](const core::State& s, core::State& d, double t) { rhs(s, d, t); };
  auto stable = [&](double h) {
    odeint::runge_kutta4<core::State, double, core::State, double, odeint::vector_space_algebra> stepper;
    core::State x = x0;
    const long n = std::lround(std::ceil(seconds / h));
    for (long k = 0; k < n; ++k) {
      stepper.do_step(system, x, k * h, h);
      if (!(x.cwiseAbs().maxCoeff() <= 1e3 * scale)) return false;
    }
    return true;
  };
  const core::StabilityEstimate est = core::estimate_stability(m, sc, c.simulation.time_step);
  std::printf("estimate: rho %.6g 1/s (%s), largest accepted step %.6g us (h rho = %g)\n", est.rho,
              est.source.c_str(), core::kRk4StabilityLimit / est.rho * 1e6, core::kRk4StabilityLimit);
  double lo = c.simulation.time_step, hi = lo;
  if (!stable(lo)) {
    std::printf("the case's own step %.6g us is unstable\n", lo * 1e6);
    return 1;
  }
  while (stable(hi)) {
    lo = hi;
    hi *= 1.5;
  }
  while (hi - lo > 1e-3 * lo) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  std::printf("measured: largest stable rk4 step %.6g us (unstable at %.6g us), over %g s\n", lo * 1e6, hi * 1e6,
              seconds);
  return 0;
}
