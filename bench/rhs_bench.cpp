// Cost of the coupled right-hand side (one call) and of one rk4 step (four calls plus odeint's vector operations,
// Boost.Odeint runge_kutta4 on Eigen::VectorXd with vector_space_algebra, as core/src/simulation.cpp steps) for
// the bundled default case (cases/transition.toml) and the 120-bay benchmark case
// (cases/bench/transition_120.toml). The state is the static equilibrium with the vehicle at its start.
// Counters: rhs_per_s (RHS calls per second of CPU time), states (length of the state vector).
#include <benchmark/benchmark.h>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <map>
#include <memory>
#include <string>

#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/static_solver.hpp"

namespace {
namespace core = trackdyn::core;
namespace odeint = boost::numeric::odeint;

/// A case built once: model, workspace and its static state at t = 0.
struct Prepared {
  core::BuiltModel built;
  std::unique_ptr<core::Workspace> ws;
  core::State x0;
  double h = 0;  ///< the case's rk4 step [s]
};

const char* const kCases[] = {"cases/transition.toml", "cases/bench/transition_120.toml"};

const Prepared& prepared(int which) {
  static std::map<int, std::unique_ptr<Prepared>> cache;
  auto it = cache.find(which);
  if (it == cache.end()) {
    auto p = std::make_unique<Prepared>();
    const core::Case c = core::read_case(std::string(TRACKDYN_SOURCE_DIR) + "/" + kCases[which]);
    p->built = core::build_model(c);
    const core::Model& m = p->built.model;
    p->ws = std::make_unique<core::Workspace>(m);
    p->x0 = core::State::Zero(m.layout.size());
    core::solve_static(m, p->built.scenario, *p->ws, p->x0, 0.0);
    p->h = c.simulation.time_step;
    it = cache.emplace(which, std::move(p)).first;
  }
  return *it->second;
}

void BM_rhs(benchmark::State& state) {
  const Prepared& p = prepared(static_cast<int>(state.range(0)));
  const core::Rhs rhs(p.built.model, p.built.scenario, *p.ws);
  core::State dxdt(p.x0.size());
  for (auto _ : state) {
    rhs(p.x0, dxdt, 0.0);
    benchmark::DoNotOptimize(dxdt.data());
    benchmark::ClobberMemory();
  }
  state.counters["rhs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
  state.counters["states"] = static_cast<double>(p.x0.size());
}

void BM_rk4_step(benchmark::State& state) {
  using Stepper = odeint::runge_kutta4<core::State, double, core::State, double, odeint::vector_space_algebra>;
  // Steps on from the static state; every kRestart steps the run starts again at t = 0, so the vehicle stays
  // well inside the rails however many iterations the library chooses (the restart costs one copy).
  constexpr long kRestart = 2000;
  const Prepared& p = prepared(static_cast<int>(state.range(0)));
  const core::Rhs rhs(p.built.model, p.built.scenario, *p.ws);
  auto system = [&rhs](const core::State& s, core::State& d, double t) { rhs(s, d, t); };
  Stepper stepper;
  core::State x = p.x0, dxdt(p.x0.size());
  long k = 0;
  for (auto _ : state) {
    if (k == kRestart) {
      x = p.x0;
      k = 0;
    }
    const double t = static_cast<double>(k) * p.h;
    rhs(x, dxdt, t);  // the driver's own first stage (its forces feed the summary)
    stepper.do_step(system, x, dxdt, t, p.h);
    ++k;
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["rhs_per_s"] = benchmark::Counter(4.0 * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
  state.counters["states"] = static_cast<double>(p.x0.size());
}

}  // namespace

// Arg 0: cases/transition.toml, 1: cases/bench/transition_120.toml.
BENCHMARK(BM_rhs)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_rk4_step)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
