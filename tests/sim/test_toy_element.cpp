// An element added in one file (issue 10): a linear spring-damper between a rail point and a sleeper, defined here
// against element.hpp alone and appended to Model::elements. The static solve, the right-hand side, the receptance
// and the energy balance must all see it. The independent check: placed at a rail seat, in parallel with that seat's
// pad, two such springs (one per rail) are the same track as one whose pad at that sleeper is stiffer by exactly the
// spring's share, k'/(1 + k' r0) = k/(1 + k r0) + k_t and c'/(1 + k' r0)^2 = c/(1 + k r0)^2 + c_t (the pad sits in
// series with the rail's residual flexibility r0, the toy spring on the modal displacement alone). The pad-to-pad
// residual cross terms (second order in r0, Model::pad_pairs) would see the stiffer pad and not the spring, so both
// tracks are compared without them.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "approx.hpp"
#include "sim_support.hpp"
#include "trackdyn/core/element.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/receptance.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/static_solver.hpp"
#include "trackdyn/core/stability.hpp"
#include "trackdyn/core/tangent.hpp"

namespace {

namespace core = trackdyn::core;
using trackdyn::test::WithinRel;

/// F = k chi + c chi_dot, chi = u_a − u_b (compression positive: a is pushed up, b down).
class ToySpring final : public core::Element {
 public:
  ToySpring(core::ModalPoint a, core::ModalPoint b, double k, double c)
      : a_(std::move(a)), b_(std::move(b)), k_(k), c_(c) {}
  std::string name() const override { return "toy spring"; }
  void add_forces(const core::Model&, const core::Scenario&, const core::State& x, double, core::Workspace& ws,
                  core::State&) const override {
    const double f = force(x);
    a_.add_force(-f, ws.force);
    b_.add_force(f, ws.force);
  }
  // J += −k d d^T, d = p_a − p_b
  void add_tangent(const core::Model&, const core::Scenario&, const core::State&, double, const core::Workspace&,
                   core::Tangent& J) const override {
    J.add_spring(a_, b_, k_);
  }
  core::StiffestRate stiffest_rate(const core::Model&, const core::Scenario&) const override {
    return {std::sqrt(k_ * (a_.phi.squaredNorm() + b_.phi.squaredNorm())), "toy spring"};
  }
  void add_dynamic_stiffness(const core::Model&, double omega, const core::Linearisation&,
                             core::DynamicStiffness& k) const override {
    k.add_spring(a_, b_, {k_, omega * c_});
  }
  double stored_energy(const core::Model&, const core::Scenario&, const core::Workspace&,
                       const core::State& x) const override {
    const double chi = a_.displacement(x) - b_.displacement(x);
    return 0.5 * k_ * chi * chi;
  }
  double dissipated_power(const core::Model&, const core::Scenario&, const core::Workspace&,
                          const core::State& x) const override {
    const double rate = a_.velocity(x) - b_.velocity(x);
    return c_ * rate * rate;
  }
  std::vector<std::string> validate(const core::Model&) const override {
    if (k_ > 0.0 && c_ >= 0.0) return {};
    return {"stiffness: expected > 0 N/m and damping >= 0 N s/m"};
  }
  /// Its own dataset: one per toy spring (the test's two springs write /toy/force_1 and /toy/force_2).
  core::PartOutputPtr open_output(const core::Model&, core::H5Writer& h5) const override {
    return std::make_unique<Output>(*this, h5);
  }
  double force(const core::State& x) const {
    return k_ * (a_.displacement(x) - b_.displacement(x)) + c_ * (a_.velocity(x) - b_.velocity(x));
  }

 private:
  class Output final : public core::PartOutput {
   public:
    Output(const ToySpring& spring, core::H5Writer& h5)
        : spring_(spring), h5_(h5), series_(h5.create_series("/toy/force_" + std::to_string(++count()), {}, "N")) {}
    void record(const core::Model&, const core::Scenario&, double, const core::State& x, const core::State&,
                const core::Workspace&) override {
      const double f = spring_.force(x);
      h5_.append(series_, &f);
    }
    static int& count() {
      static int n = 0;
      return n;
    }

   private:
    const ToySpring& spring_;
    core::H5Writer& h5_;
    int series_;
  };
  core::ModalPoint a_, b_;
  double k_, c_;
};

constexpr int kSleeper = 7;          // where the springs sit (0-based), mid-track
constexpr double kToyK = 40e6;       // [N/m] per rail seat
constexpr double kToyC = 5e3;        // [N s/m] per rail seat
constexpr double kPadK = 150e6;      // the case's pads [N/m]
constexpr double kPadC = 20e3;       // [N s/m]

std::string track_text() {
  std::ostringstream s;
  s << "title = \"toy\"\n[simulation]\nspeed = \"100 km/h\"\ngravity = true\n"
    << trackdyn::test::kRailTable << "damping_ratio = 0.01\nmax_frequency = \"2 kHz\"\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"270 kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\nend_clearance = \"1 m\"\noverhang = \"0.3 m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = 15\nspacing = \"0.6 m\"\n"
    << "pad = { stiffness = \"" << kPadK << " N/m\", damping = \"" << kPadC << " N s/m\" }\n"
    << "ballast = { stiffness = \"100 MN/m\", damping = \"60 kN s/m\" }\n"
    << "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"1.8 t\", radius = \"0.46 m\" }\n";
  return s.str();
}

/// The track alone with the toy springs at sleeper kSleeper (rail r to seat r), and the equivalent track whose pad
/// at that sleeper carries them.
struct Pair {
  core::Model toy, equivalent;
  core::Scenario scenario;
};

Pair make_pair() {
  const core::BuiltModel b = trackdyn::test::build(track_text(), "toy");
  Pair p{core::track_alone(b.model), core::track_alone(b.model), b.scenario};
  p.toy.pad_pairs.clear();
  p.equivalent.pad_pairs.clear();
  core::Model& m = p.toy;
  const core::SleeperType& type = m.sleeper_types[m.sleepers[kSleeper].type];
  for (int r = 0; r < 2; ++r)
    m.elements.push_back(std::make_shared<ToySpring>(core::rail_point(m, r, m.sleepers[kSleeper].x),
                                                     core::sleeper_point(m, kSleeper, type.seat.row(r).transpose()),
                                                     kToyK, kToyC));
  // k'/(1 + k' r0) = k_s + k_t  =>  k' = K / (1 − K r0), K = k_s + k_t; c' = (c_s + c_t)(1 + k' r0)^2
  const double r0 = m.rail.residual_flexibility;
  const double big_k = kPadK / (1.0 + kPadK * r0) + kToyK;
  const double c_s = kPadC / ((1.0 + kPadK * r0) * (1.0 + kPadK * r0));
  trackdyn::contact::Railpad& pad = p.equivalent.sleepers[kSleeper].pad;
  pad.stiffness = big_k / (1.0 - big_k * r0);
  pad.damping = (c_s + kToyC) * (1.0 + pad.stiffness * r0) * (1.0 + pad.stiffness * r0);
  return p;
}

}  // namespace

TEST_CASE("A toy element in one file: static solve, RHS, receptance and energy all see it", "[verification]") {
  Pair p = make_pair();
  REQUIRE(p.toy.elements.size() == p.equivalent.elements.size() + 2);
  for (const auto& e : p.toy.elements) CHECK(e->validate(p.toy).empty());

  // Static solve (through the right-hand side): the same self-weight state as the equivalent track, and not the
  // state without the springs.
  core::Workspace ws_t(p.toy), ws_e(p.equivalent);
  core::State xt = core::State::Zero(p.toy.layout.size()), xe = xt;
  const core::StaticResult rt = core::solve_static(p.toy, p.scenario, ws_t, xt, 0.0);
  const core::StaticResult re = core::solve_static(p.equivalent, p.scenario, ws_e, xe, 0.0);
  // The Newton sees the springs' tangent: on this linear track it takes the equivalent track's iterations (without
  // the springs' tangent it converges linearly: 13 iterations against 2).
  CHECK(rt.iterations == re.iterations);
  {  // and the assembled tangent is the derivative of the toy model's rates (central difference, one direction)
    core::State d(xt.size()), dp(xt.size()), dm(xt.size());
    core::Rhs rhs(p.toy, p.scenario, ws_t);
    rhs(xt, d, 0.0);
    core::Tangent J(p.toy);
    core::assemble_tangent(p.toy, p.scenario, ws_t, xt, 0.0, J);
    Eigen::VectorXd v(J.size());
    core::State xp = xt, xm = xt;
    for (int j = 0; j < J.size(); ++j) {
      v[j] = 1e-6 * (1e-3 + std::abs(xt[J.state_index(j)])) * std::sin(0.9 * j + 0.2);
      xp[J.state_index(j)] += v[j];
      xm[J.state_index(j)] -= v[j];
    }
    rhs(xp, dp, 0.0);
    rhs(xm, dm, 0.0);
    const Eigen::VectorXd jv = J.multiply(v);
    double err = 0.0;
    for (int j = 0; j < J.size(); ++j)
      err = std::max(err, std::abs(jv[j] - (dp[J.rate_index(j)] - dm[J.rate_index(j)]) / 2.0));
    CHECK(err <= 1e-6 * jv.cwiseAbs().maxCoeff());  // linear: round-off only (test_tangents.cpp for the bound)
  }
  const double scale = xe.cwiseAbs().maxCoeff();
  // Both Newton solves stop at 1e-9 of the weight; the states then agree to about that relative size.
  CHECK((xt - xe).cwiseAbs().maxCoeff() <= 1e-7 * scale);
  const core::Model plain = core::track_alone(trackdyn::test::build(track_text(), "toy").model);
  core::Workspace ws_p(plain);
  core::State xp = core::State::Zero(plain.layout.size());
  core::solve_static(plain, p.scenario, ws_p, xp, 0.0);
  CHECK((xp - xe).cwiseAbs().maxCoeff() > 1e-4 * scale);  // the springs matter

  // RHS at an arbitrary moving state: identical rates (the linear network is the same).
  core::State x = xe;
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += 1e-5 * std::sin(0.37 * static_cast<double>(i) + 1.0);
  core::State dt(x.size()), de(x.size());
  core::Rhs(p.toy, p.scenario, ws_t)(x, dt, 0.0);
  core::Rhs(p.equivalent, p.scenario, ws_e)(x, de, 0.0);
  CHECK((dt - de).cwiseAbs().maxCoeff() <= 1e-9 * de.cwiseAbs().maxCoeff());

  // Energy and dissipated power: the same stored energy and the same damper power at that state.
  CHECK_THAT(core::mechanical_energy(p.toy, p.scenario, ws_t, x),
             WithinRel(core::mechanical_energy(p.equivalent, p.scenario, ws_e, x), 1e-10));
  CHECK_THAT(core::dissipated_power(p.toy, p.scenario, ws_t, x),
             WithinRel(core::dissipated_power(p.equivalent, p.scenario, ws_e, x), 1e-10));

  // The stability estimate sees it (it is not stiffer than the pads here, so it only has to be counted).
  CHECK(core::estimate_stability(p.toy, p.scenario, 1e-5).rho >= p.toy.elements.back()->stiffest_rate(p.toy, p.scenario).rho);

  // Receptance: the toy model takes the assembled solve, the equivalent one the structured solve. Excited two
  // sleepers away, beyond the residual kernel's reach of the toy's seat (the toy spring has no cross terms).
  const double x_exc = p.toy.sleepers[kSleeper + 2].x;
  REQUIRE(std::abs(x_exc - p.toy.sleepers[kSleeper].x) >= p.toy.rail.kernel_range);
  const core::PointReceptance ht(p.toy, p.scenario, x_exc), he(p.equivalent, p.scenario, x_exc);
  for (double f : {5.0, 80.0, 350.0, 1000.0}) {
    const std::complex<double> a = ht(f), b = he(f);
    INFO("f = " << f << " Hz");
    CHECK(std::abs(a - b) <= 1e-8 * std::abs(b));
  }
}

TEST_CASE("Every part writes its own datasets, a toy element included", "[verification]") {
  // Each substructure and element opens its own series (open_output) and appends a row per sample; here two
  // samples at the static state and at a moving state, read back and compared with the workspace and the toy's
  // own law.
  Pair p = make_pair();
  const core::Model& m = p.toy;
  core::Workspace ws(m);
  core::State x0 = core::State::Zero(m.layout.size());
  core::solve_static(m, p.scenario, ws, x0, 0.0);
  core::State x1 = x0;
  for (Eigen::Index i = 0; i < x1.size(); ++i) x1[i] += 1e-5 * std::cos(0.21 * static_cast<double>(i));
  const std::string path = (std::filesystem::temp_directory_path() / "trackdyn_part_output.h5").string();
  std::vector<double> pads, toy;
  {
    core::H5Writer h5(path);
    std::vector<core::PartOutputPtr> parts;
    for (const auto& s : m.substructures)
      if (core::PartOutputPtr o = s->open_output(m, h5)) parts.push_back(std::move(o));
    for (const auto& e : m.elements)
      if (core::PartOutputPtr o = e->open_output(m, h5)) parts.push_back(std::move(o));
    // rails, sleepers (the track alone has no vehicle and no wheels), pads, support stacks, two toy springs
    REQUIRE(parts.size() == 6);
    core::State dxdt(m.layout.size());
    const core::Rhs rhs(m, p.scenario, ws);
    for (const core::State* x : {&x0, &x1}) {
      rhs(*x, dxdt, 0.0);
      for (auto& o : parts) o->record(m, p.scenario, 0.0, *x, dxdt, ws);
      pads.insert(pads.end(), ws.pad_force.data(), ws.pad_force.data() + ws.pad_force.size());
      const auto& spring = dynamic_cast<const ToySpring&>(*m.elements.back());
      toy.push_back(spring.force(*x));
    }
  }
  std::vector<hsize_t> shape;
  CHECK(core::read_dataset(path, "/rail/pad_force", &shape) == pads);  // stored as computed, bit for bit
  CHECK(shape == std::vector<hsize_t>{2, static_cast<hsize_t>(m.num_sleepers()), 2});
  CHECK(core::read_dataset(path, "/toy/force_2") == toy);
  CHECK(core::read_dataset(path, "/sleeper/ballast_force", &shape).size() == 2 * static_cast<std::size_t>(m.num_sleepers()));
  CHECK(core::read_string_attribute(path, "/toy/force_1", "units") == "N");
  std::remove(path.c_str());
}

TEST_CASE("The assembled receptance agrees with the structured solve on the built-in elements", "[verification]") {
  // Two methods for one linear system: the structured solve condenses each sleeper onto its seats and works in the
  // 2 ns seat displacements (the Woodbury identity), the assembled one solves the whole modal system at once. Only
  // the LU solves' round-off differs (cond ~ 1e6 at the resonances): 1e-8 relative.
  const core::BuiltModel b = trackdyn::test::build(track_text(), "toy");
  const core::Model m = core::track_alone(b.model);
  for (double x : {m.sleepers[kSleeper].x, m.sleepers[kSleeper].x + 0.3, 2.0}) {
    const core::PointReceptance h(m, b.scenario, x);
    for (double f : {2.0, 60.0, 400.0, 1100.0, 1900.0}) {
      INFO("x = " << x << " m, f = " << f << " Hz");
      CHECK(std::abs(h.assembled(f) - h(f)) <= 1e-8 * std::abs(h(f)));
    }
  }
}

TEST_CASE("Elements validate their own parameters", "[unit][input]") {
  core::Model m = core::track_alone(trackdyn::test::build(track_text(), "toy").model);
  for (const auto& e : m.elements) CHECK(e->validate(m).empty());
  m.sleepers[3].pad.damping = -1.0;
  m.sleepers[5].bed[0].k_ballast = 0.0;
  std::vector<std::string> all;
  for (const auto& e : m.elements)
    for (const std::string& p : e->validate(m)) all.push_back(e->name() + ": " + p);
  REQUIRE(all.size() == 2);
  CHECK(all[0] == "railpad: sleeper 4: pad.damping: expected >= 0 N s/m, got -1");
  CHECK(all[1].rfind("support stack: sleeper 6 bed point 1: ballast stiffness: expected > 0 N/m", 0) == 0);
}
