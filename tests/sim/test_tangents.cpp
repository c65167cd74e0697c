// The element and substructure tangents (tangent.hpp) against a second method, a central finite difference of the
// right-hand side's own rates, on random directions; and the structured static Newton against the reference
// Newton whose Jacobian is forward differences over every unknown (StaticOptions::finite_difference_jacobian).
//
// Tolerance of the difference: the directions move every unknown by about 1e-6 of the largest static value of its
// block (so a Hertz compression of ~0.1 mm by ~1e-10 m). The central difference's truncation error is
// (h^2/6) f''' v^3: for Hertz, f''' / f' ~ δ^-2, so (1e-6)^2 relative; its round-off ~ eps |rates| / h ~ 1e-10 of
// J v. Agreement within 1e-6 of each equation block's largest |J v| therefore leaves a margin of 10^4 over the
// truncation, while a missing term (a pad pair's cross term is ~1e-3 of the pad's stiffness, a wheel's residual
// loads on the pads ~1e-2) fails it.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "sim_support.hpp"
#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/static_solver.hpp"
#include "trackdyn/core/tangent.hpp"

namespace {

namespace core = trackdyn::core;

constexpr double kTolerance = 1e-6;

std::string track(const std::string& sleeper, const std::string& sections, const std::string& vehicle,
                  const std::string& max_frequency = "2 kHz") {
  std::ostringstream s;
  s << "title = \"tangent\"\n[simulation]\nspeed = \"100 km/h\"\ngravity = true\nstart = \"5 m\"\n"
    << trackdyn::test::kRailTable << "damping_ratio = 0.01\nmax_frequency = \"" << max_frequency << "\"\n"
    << sleeper << "[track]\nend_clearance = \"1 m\"\noverhang = \"0.3 m\"\n"
    << sections << vehicle;
  return s.str();
}

const char* kRigid = "[sleeper]\nmodel = \"rigid\"\nmass = \"270 kg\"\nroll_inertia = \"120 kg m^2\"\nsupport = \"rail-seats\"\n";
const char* kBeam =
    "[sleeper]\nmodel = \"beam\"\nlength = \"2.6 m\"\nyoungs_modulus = \"38 GPa\"\nshear_modulus = \"15.8 GPa\"\n"
    "density = \"2500 kg/m^3\"\narea = \"0.0415 m^2\"\nsecond_moment = \"1.184e-4 m^4\"\nshear_coefficient = 0.833\n"
    "damping_ratio = 0.02\nmax_frequency = \"2 kHz\"\nbed_points = 6\nsupport = \"uniform\"\n";
const char* kPlain =
    "[[section]]\nname = \"a\"\nsleepers = 16\nspacing = \"0.6 m\"\n"
    "pad = { stiffness = \"120 kN/mm\", damping = \"15 kNs/m\" }\n"
    "ballast = { stiffness = \"180 kN/mm\", damping = \"60 kNs/m\" }\n";
const char* kWheelset = "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"1.8 t\", radius = \"0.46 m\", load = \"80 kN\" }\n";
// two wheelsets 1.2 m apart: their residual kernels reach common pads (the wheel-to-wheel terms of the contact)
const char* kBogie =
    "[vehicle]\ntype = \"bogie\"\nbogie = { mass = \"2.6 t\", pitch_inertia = \"1.6e3 kg m^2\", load = \"100 kN\" }\n"
    "wheelset = { mass = \"1.8 t\", spacing = \"1.2 m\", radius = \"0.46 m\", roll_inertia = \"1000 kg m^2\" }\n"
    "primary = { stiffness = \"1.2 MN/m\", damping = \"20 kNs/m\" }\n";

core::BuiltModel build(const std::string& text, const std::string& name = "tangent") {
  return trackdyn::test::build(text, name);
}

/// Unknown j's size scale: the largest static |x| in its block (1e-3 where the block is at zero).
Eigen::VectorXd block_scales(const core::Model& m, const core::Tangent& J, const core::State& x) {
  Eigen::VectorXd s(J.size());
  for (int j = 0; j < J.size(); ++j) {
    const int k = J.state_index(j);
    for (const core::Block& b : m.layout.blocks())
      if (k >= b.offset && k < b.offset + b.size) {
        const double big = x.segment(b.offset, b.size).cwiseAbs().maxCoeff();
        s[j] = big > 0 ? big : 1e-3;
      }
  }
  return s;
}

/// The largest, over equation blocks, of |J v − central difference| / (largest |J v| in the block), for n random
/// directions v at state x.
double tangent_error(const core::Model& m, const core::Scenario& s, const core::State& x, double t, int n,
                     core::Tangent* out = nullptr) {
  core::Workspace ws(m);
  const core::Rhs rhs(m, s, ws);
  core::State d(x.size()), dp(x.size()), dm(x.size());
  rhs(x, d, t);
  core::Tangent J(m);
  core::assemble_tangent(m, s, ws, x, t, J);
  const Eigen::VectorXd scale = block_scales(m, J, x);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int dir = 0; dir < n; ++dir) {
    Eigen::VectorXd v(J.size());
    for (int j = 0; j < J.size(); ++j) v[j] = 1e-6 * scale[j] * u(gen);
    core::State xp = x, xm = x;
    for (int j = 0; j < J.size(); ++j) {
      xp[J.state_index(j)] += v[j];
      xm[J.state_index(j)] -= v[j];
    }
    rhs(xp, dp, t);
    rhs(xm, dm, t);
    const Eigen::VectorXd jv = J.multiply(v);
    for (const core::Block& b : m.layout.blocks()) {
      if (b.kind == core::BlockKind::kDisplacement) continue;  // equations live in velocity and first-order blocks
      double big = 0.0, err = 0.0;
      for (int j = 0; j < J.size(); ++j) {
        const int r = J.rate_index(j);
        if (r < b.offset || r >= b.offset + b.size) continue;
        const double fd = (dp[r] - dm[r]) / 2.0;
        big = std::max(big, std::abs(jv[j]));
        err = std::max(err, std::abs(jv[j] - fd));
      }
      if (big > 0) worst = std::max(worst, err / big);
      else CHECK(err == 0.0);
    }
  }
  if (out) *out = J;
  return worst;
}

core::State static_state(const core::Model& m, const core::Scenario& s, const core::StaticOptions& o = {}) {
  core::Workspace ws(m);
  core::State x = core::State::Zero(m.layout.size());
  core::solve_static(m, s, ws, x, 0.0, o);
  return x;
}

}  // namespace

TEST_CASE("Tangents: pads, pad pairs, ballast and Hertz in contact against central differences", "[verification]") {
  const core::BuiltModel b = build(track(kRigid, kPlain, kWheelset));
  REQUIRE_FALSE(b.model.pad_pairs.empty());
  const core::State x = static_state(b.model, b.scenario);
  core::Workspace ws(b.model);
  core::State d(x.size());
  core::Rhs(b.model, b.scenario, ws)(x, d, 0.0);
  REQUIRE(ws.contact_force.minCoeff() > 0.0);
  CHECK(tangent_error(b.model, b.scenario, x, 0.0, 4) <= kTolerance);
  // and away from equilibrium (the rates are not zero there)
  core::State y = x;
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] *= 1.0 + 0.05 * std::sin(0.7 * static_cast<double>(i));
  CHECK(tangent_error(b.model, b.scenario, y, 0.0, 4) <= kTolerance);
}

TEST_CASE("Tangents: Hertz out of contact is 0, and the rest still agrees", "[verification]") {
  const core::BuiltModel b = build(track(kRigid, kPlain, kWheelset));
  core::State x = static_state(b.model, b.scenario);
  const core::StateLayout& L = b.model.layout;
  x.segment(L.vehicle_q(), L.n_vehicle()).array() -= 2e-3;  // lift the wheelset 2 mm (z down)
  core::Workspace ws(b.model);
  core::State d(x.size());
  core::Rhs(b.model, b.scenario, ws)(x, d, 0.0);
  REQUIRE(ws.contact_force.maxCoeff() == 0.0);
  core::Tangent J(b.model);
  CHECK(tangent_error(b.model, b.scenario, x, 0.0, 3, &J) <= kTolerance);
  // the vehicle's rows see only its own suspension (none for a lone wheelset): nothing from the rail
  const Eigen::MatrixXd full = J.dense();
  for (int i = 0; i < J.size(); ++i) {
    if (J.rate_index(i) < L.vehicle_v() || J.rate_index(i) >= L.vehicle_v() + L.n_vehicle()) continue;
    for (int j = 0; j < J.size(); ++j)
      if (J.state_index(j) < L.vehicle_q()) CHECK(full(i, j) == 0.0);
  }
}

TEST_CASE("Tangents: beam sleepers, USP nodes, closed and open gaps, two wheels sharing pads", "[verification]") {
  const std::string sections =
      std::string(kPlain) +
      "[[section]]\nname = \"b\"\nsleepers = 10\nspacing = \"0.6 m\"\n"
      "pad = { stiffness = \"120 kN/mm\", damping = \"15 kNs/m\" }\n"
      "ballast = { stiffness = \"900 kN/mm\", damping = \"60 kNs/m\" }\n"
      "usp = { stiffness = \"100 kN/mm\", damping = \"10 kNs/m\" }\n"
      "[[void]]\nsleepers = \"8..9\"\ngap = \"1 mm\"\ngap_reference = \"self-weight\"\n"
      "[[void]]\nsleepers = \"19..20\"\ngap = \"0.3 mm\"\n";
  const core::BuiltModel b = build(track(kBeam, sections, kBogie));
  REQUIRE(b.model.layout.n_nodes() > 0);
  REQUIRE(2.0 * b.model.rail.kernel_range > 1.2);  // the two wheels' kernels overlap
  const core::State x = static_state(b.model, b.scenario);
  core::Workspace ws(b.model);
  core::State d(x.size());
  core::Rhs(b.model, b.scenario, ws)(x, d, 0.0);
  int open = 0, closed = 0;
  for (Eigen::Index j = 0; j < ws.bed_force.size(); ++j) (ws.bed_force[j] != 0 ? closed : open) += 1;
  INFO("bed points closed " << closed << ", open " << open);
  REQUIRE(open > 0);
  REQUIRE(closed > 0);
  CHECK(tangent_error(b.model, b.scenario, x, 0.0, 4) <= kTolerance);
}

TEST_CASE("Tangents: a pad force curve in series with r0", "[verification]") {
  const auto dir = std::filesystem::temp_directory_path() / "trackdyn_test_tangents";
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "pad.csv");
    csv << "-0.001,-1.2e5\n0,0\n0.0002,2e4\n0.01,2.2e6\n";  // 100 kN/mm to 0.2 mm, then 222 kN/mm
  }
  const std::string sections =
      "[[section]]\nname = \"a\"\nsleepers = 16\nspacing = \"0.6 m\"\n"
      "pad = { curve = \"pad.csv\", damping = \"15 kNs/m\" }\n"
      "ballast = { stiffness = \"180 kN/mm\", damping = \"60 kNs/m\" }\n";
  const core::BuiltModel b = trackdyn::test::build(track(kRigid, sections, kWheelset), (dir / "case.toml").string());
  REQUIRE(b.model.sleepers[8].pad.curve != nullptr);
  const core::State x = static_state(b.model, b.scenario);
  CHECK(tangent_error(b.model, b.scenario, x, 0.0, 4) <= kTolerance);
  std::filesystem::remove_all(dir);
}

TEST_CASE("The Schur solve and the all-sparse solve of one tangent agree", "[verification]") {
  // Two factorizations of the same J: with the rails dense (Schur complement onto their modes) and with every
  // block sparse (one sparse LU); and J dq = b checked by the product.
  const core::BuiltModel b = build(track(kRigid, kPlain, kBogie, "3 kHz"));
  const core::Model& m = b.model;
  const core::State x = static_state(m, b.scenario);
  core::Workspace ws(m);
  core::State d(x.size());
  core::Rhs(m, b.scenario, ws)(x, d, 0.0);
  core::Tangent schur(m), sparse(m.layout, {});
  core::assemble_tangent(m, b.scenario, ws, x, 0.0, schur);
  core::assemble_tangent(m, b.scenario, ws, x, 0.0, sparse);
  REQUIRE((schur.dense() - sparse.dense()).cwiseAbs().maxCoeff() <= 1e-12 * sparse.dense().cwiseAbs().maxCoeff());
  Eigen::VectorXd rhs(schur.size());
  for (int j = 0; j < rhs.size(); ++j) rhs[j] = std::cos(1.3 * j);
  Eigen::VectorXd a, c;
  // Both by block elimination, with different blocks: the rails dense, B holds one block per sleeper and one for
  // the vehicle; all sparse, each rail is one more block of B (its pads' own terms hold its rigid modes), and there
  // is no Schur complement. The product J dq = b is the independent check of either.
  core::Tangent::SolveMethod used_schur{}, used_sparse{};
  REQUIRE(schur.solve(rhs, a, &used_schur));
  REQUIRE(sparse.solve(rhs, c, &used_sparse));
  CHECK(used_schur == core::Tangent::SolveMethod::kBlocks);
  CHECK(used_sparse == core::Tangent::SolveMethod::kBlocks);
  CHECK((sparse.multiply(c) - rhs).cwiseAbs().maxCoeff() <= 1e-8 * rhs.cwiseAbs().maxCoeff());
  CHECK((schur.multiply(a) - rhs).cwiseAbs().maxCoeff() <= 1e-8 * rhs.cwiseAbs().maxCoeff());
  CHECK((a - c).cwiseAbs().maxCoeff() <= 1e-8 * c.cwiseAbs().maxCoeff());
}

TEST_CASE("The structured static Newton gives the reference Newton's state", "[verification]") {
  // The reference: the same Newton with its Jacobian by forward differences over every unknown. Both converge to
  // 1e-10 of the weight; the states must agree to 1e-9 of the largest displacement, the forces to 1e-9 of the
  // weight, with the same active set (closed contacts and bed points).
  const std::string usp_void =
      std::string(kPlain) +
      "[[section]]\nname = \"b\"\nsleepers = 8\nspacing = \"0.6 m\"\n"
      "pad = { stiffness = \"120 kN/mm\", damping = \"15 kNs/m\" }\n"
      "ballast = { stiffness = \"900 kN/mm\", damping = \"60 kNs/m\" }\n"
      "usp = { stiffness = \"100 kN/mm\", damping = \"10 kNs/m\" }\n"
      "[[void]]\nsleepers = \"7..9\"\ngap = \"1 mm\"\ngap_reference = \"self-weight\"\n";
  for (const std::string& text : {track(kRigid, kPlain, kWheelset), track(kRigid, usp_void, kBogie)}) {
    const core::BuiltModel b = build(text);
    core::StaticOptions ref;
    ref.finite_difference_jacobian = true;
    const core::State xa = static_state(b.model, b.scenario), xr = static_state(b.model, b.scenario, ref);
    const double weight = core::total_weight(b.model, b.scenario);
    CHECK((xa - xr).cwiseAbs().maxCoeff() <= 1e-9 * xr.cwiseAbs().maxCoeff());
    core::Workspace wa(b.model), wr(b.model);
    core::State d(xa.size());
    core::Rhs(b.model, b.scenario, wa)(xa, d, 0.0);
    core::Rhs(b.model, b.scenario, wr)(xr, d, 0.0);
    CHECK((wa.contact_force - wr.contact_force).cwiseAbs().maxCoeff() <= 1e-9 * weight);
    CHECK((wa.pad_force - wr.pad_force).cwiseAbs().maxCoeff() <= 1e-9 * weight);
    CHECK((wa.bed_force - wr.bed_force).cwiseAbs().maxCoeff() <= 1e-9 * weight);
    for (Eigen::Index j = 0; j < wa.bed_force.size(); ++j) CHECK((wa.bed_force[j] != 0) == (wr.bed_force[j] != 0));
  }
}
