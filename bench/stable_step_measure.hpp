#pragma once
// The measured rk4 limit of issue 11 (bench/stable_step.cpp and tests/sim/test_stability.cpp): rk4 (Boost.Odeint,
// as core/src/simulation.cpp steps) from the static state with the vehicle at its start, over `seconds` of the
// run. A step h fails when
//   - the state turns non-finite or grows beyond 1e3 times its static size (a divergence caught early), or
//   - the extremes (max and min over the run, every wheel and rail, at the step ends) of the contact force differ
//     by more than 1 % of the static wheel load from those of a run at h/2.
// It bypasses the input check (core/stability.hpp), so steps beyond the prediction run.
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>

#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/static_solver.hpp"

namespace trackdyn::bench {

class StepTrial {
 public:
  StepTrial(const core::Model& m, const core::Scenario& s, double seconds)
      : ws_(m), x0_(core::State::Zero(m.layout.size())), rhs_(m, s, ws_), seconds_(seconds) {
    core::solve_static(m, s, ws_, x0_, 0.0);
    scale_ = x0_.cwiseAbs().maxCoeff();
    core::State d(x0_.size());
    rhs_(x0_, d, 0.0);
    wheel_load_ = ws_.contact_force.size() ? ws_.contact_force.cwiseAbs().maxCoeff() : 1.0;
  }
  /// The largest static wheel force [N] (the 1 % criterion's reference).
  double wheel_load() const { return wheel_load_; }

  /// The larger difference of the contact-force extremes at h [s] from those at h/2, over the static wheel load;
  /// +inf when either run turns non-finite.
  double deviation(double h) {
    const Outcome a = run(h);
    if (!a.finite) return INFINITY;
    const Outcome b = run(0.5 * h);
    if (!b.finite) return INFINITY;
    return std::max(std::abs(a.max - b.max), std::abs(a.min - b.min)) / wheel_load_;
  }
  /// Whether step h [s] fails the criterion above.
  bool fails(double h) { return !(deviation(h) <= 0.01); }

 private:
  struct Outcome {
    bool finite = true;
    double max = -INFINITY, min = INFINITY;  // contact-force extremes [N]
  };
  Outcome run(double h) {
    Outcome o;
    long calls = 0;
    // every rk4 step's first stage evaluates the state at the step's start: the forces at the step ends
    auto system = [&](const core::State& x, core::State& d, double t) {
      rhs_(x, d, t);
      if (calls++ % 4 == 0)
        for (Eigen::Index j = 0; j < ws_.contact_force.size(); ++j) {
          o.max = std::max(o.max, ws_.contact_force[j]);
          o.min = std::min(o.min, ws_.contact_force[j]);
        }
    };
    boost::numeric::odeint::runge_kutta4<core::State, double, core::State, double,
                                         boost::numeric::odeint::vector_space_algebra>
        stepper;
    core::State x = x0_;
    const long n = std::lround(std::ceil(seconds_ / h));
    for (long k = 0; k < n; ++k) {
      stepper.do_step(system, x, static_cast<double>(k) * h, h);
      if (!(x.cwiseAbs().maxCoeff() <= 1e3 * scale_)) {
        o.finite = false;
        return o;
      }
    }
    return o;
  }

  core::Workspace ws_;
  core::State x0_;
  core::Rhs rhs_;
  double seconds_ = 0, scale_ = 0, wheel_load_ = 1;
};

}  // namespace trackdyn::bench
