// Time to the first step, split into its parts: read the case, build the model, solve the static state (the
// structured Newton on the assembled tangents), each the minimum of --repeat runs; with --reference, also the
// reference Newton (Jacobian by forward differences over every unknown, dense LU) and how far its static state is
// from the structured one's: forces / total weight, displacements / largest displacement, active set.
//   static_bench [--repeat N] [--reference] [--set KEY=VALUE ...] CASE.toml
// No Google Benchmark: one solve takes long enough to time with a steady clock.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/static_solver.hpp"
#include "trackdyn/core/tangent.hpp"

namespace {
namespace core = trackdyn::core;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Solved {
  core::State x;
  core::StaticResult result;
  double seconds = 0;
};

Solved solve(const core::BuiltModel& b, const core::StaticOptions& o) {
  core::Workspace ws(b.model);
  Solved s;
  s.x = core::State::Zero(b.model.layout.size());
  const auto t0 = Clock::now();
  s.result = core::solve_static(b.model, b.scenario, ws, s.x, 0.0, o);
  s.seconds = seconds_since(t0);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  bool reference = false;
  std::vector<std::string> overrides;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::stoi(argv[++i]));
    else if (a == "--reference") reference = true;
    else if (a == "--set" && i + 1 < argc) overrides.push_back(argv[++i]);
    else path = a;
  }
  if (path.empty()) {
    std::fprintf(stderr, "usage: static_bench [--repeat N] [--reference] [--set KEY=VALUE ...] CASE.toml\n");
    return 2;
  }
  double t_read = std::numeric_limits<double>::infinity(), t_build = t_read, t_static = t_read;
  core::BuiltModel built;
  Solved fast;
  for (int k = 0; k < repeat; ++k) {
    auto t0 = Clock::now();
    const core::Case c = core::read_case(path, overrides);
    t_read = std::min(t_read, seconds_since(t0));
    t0 = Clock::now();
    built = core::build_model(c);
    t_build = std::min(t_build, seconds_since(t0));
    fast = solve(built, {});
    t_static = std::min(t_static, fast.seconds);
  }
  {  // one Newton iteration's parts at the static state: right-hand side, tangent assembly, structured solve
    core::Workspace ws(built.model);
    const core::Rhs rhs(built.model, built.scenario, ws);
    core::State d(fast.x.size());
    core::Tangent J(built.model);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(J.size()), dq;
    double t_rhs = 1e30, t_asm = 1e30, t_solve = 1e30;
    core::Tangent::SolveMethod used{};
    for (int k = 0; k < repeat; ++k) {
      auto t0 = Clock::now();
      rhs(fast.x, d, 0.0);
      t_rhs = std::min(t_rhs, seconds_since(t0));
      t0 = Clock::now();
      core::assemble_tangent(built.model, built.scenario, ws, fast.x, 0.0, J);
      t_asm = std::min(t_asm, seconds_since(t0));
      t0 = Clock::now();
      J.solve(b, dq, &used);
      t_solve = std::min(t_solve, seconds_since(t0));
    }
    std::printf("one iteration: rhs %.5f s  assemble %.5f s  solve %.5f s (%s)\n", t_rhs, t_asm, t_solve,
                used == core::Tangent::SolveMethod::kBlocks ? "block elimination" : "sparse LU");
  }
  std::printf("%s: %d states, %d Newton iterations, residual %.3g N of weight %.6g N\n", path.c_str(),
              built.model.layout.size(), fast.result.iterations, fast.result.residual, fast.result.weight);
  std::printf("read %.4f s  build %.4f s  statics %.4f s  total %.4f s  (min of %d)\n", t_read, t_build, t_static,
              t_read + t_build + t_static, repeat);
  if (!reference) return 0;
  core::StaticOptions o;
  o.finite_difference_jacobian = true;
  const Solved ref = solve(built, o);
  std::printf("reference (forward-difference Jacobian): statics %.4f s, %d iterations\n", ref.seconds,
              ref.result.iterations);
  core::Workspace wa(built.model), wr(built.model);
  core::State d(fast.x.size());
  core::Rhs(built.model, built.scenario, wa)(fast.x, d, 0.0);
  core::Rhs(built.model, built.scenario, wr)(ref.x, d, 0.0);
  const double weight = core::total_weight(built.model, built.scenario);
  double df = 0.0;
  df = std::max(df, (wa.contact_force - wr.contact_force).cwiseAbs().maxCoeff());
  df = std::max(df, (wa.pad_force - wr.pad_force).cwiseAbs().maxCoeff());
  if (wa.bed_force.size() > 0) df = std::max(df, (wa.bed_force - wr.bed_force).cwiseAbs().maxCoeff());
  int differ = 0;
  for (Eigen::Index j = 0; j < wa.bed_force.size(); ++j) differ += (wa.bed_force[j] != 0) != (wr.bed_force[j] != 0);
  for (Eigen::Index j = 0; j < wa.contact_force.size(); ++j)
    differ += (wa.contact_force[j] > 0) != (wr.contact_force[j] > 0);
  std::printf("structured vs reference: forces %.3g x weight, displacements %.3g x largest, active set %s\n",
              df / weight, (fast.x - ref.x).cwiseAbs().maxCoeff() / ref.x.cwiseAbs().maxCoeff(),
              differ == 0 ? "same" : (std::to_string(differ) + " differ").c_str());
  return 0;
}
