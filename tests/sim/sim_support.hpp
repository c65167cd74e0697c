#pragma once
// Shared helpers of the coupled-solver verification tests: case text, model building, rk4 stepping exactly as
// core/src/simulation.cpp does it (Boost.Odeint runge_kutta4 on Eigen::VectorXd, vector_space_algebra).
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <string>

#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/static_solver.hpp"

namespace trackdyn::test {

/// The rail section every test case states explicitly (60E1 values), so that the independent references use
/// the same numbers without reading them back from the code under test.
inline const char* kRailTable = R"(
[rail]
theory = "timoshenko"
youngs_modulus = "210 GPa"
shear_modulus = "81 GPa"
density = "7850 kg/m^3"
area = "76.7 cm^2"
second_moment = "3038 cm^4"
shear_coefficient = 0.4
)";

inline core::BuiltModel build(const std::string& toml, const std::string& name = "sim-test") {
  return core::build_model(core::read_case_string(toml, name));
}

using Stepper = boost::numeric::odeint::runge_kutta4<core::State, double, core::State, double,
                                                     boost::numeric::odeint::vector_space_algebra>;

/// Integrates x from t0 over n steps of h with rk4 (the production scheme), calling observe(x, t) after every
/// step with the workspace holding the forces at (x, t).
template <class Observer>
void integrate_rk4(const core::Model& m, const core::Scenario& scenario, core::Workspace& ws, core::State& x,
                   double t0, double h, long n, Observer&& observe) {
  const core::Rhs rhs(m, scenario, ws);
  auto system = [&rhs](const core::State& s, core::State& d, double t) { rhs(s, d, t); };
  Stepper stepper;
  core::State dxdt(x.size());
  for (long k = 0; k < n; ++k) {
    const double t = t0 + k * h;
    stepper.do_step(system, x, t, h);
    const double t1 = t0 + (k + 1) * h;
    rhs(x, dxdt, t1);
    observe(x, t1);
  }
}

}  // namespace trackdyn::test
