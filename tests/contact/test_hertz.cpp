#include <cmath>
#include <limits>

#include "approx.hpp"
#include "trackdyn/contact/hertz.hpp"
#include "trackdyn/core/error.hpp"

using namespace trackdyn::contact;
using trackdyn::test::WithinAbs;
using trackdyn::test::WithinRel;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSteel = 210e9;  // E [Pa]
constexpr double kNu = 0.3;

// K(m) and E(m) by the trapezoidal rule on [0, π/2]: the integrands are even and π-periodic in φ,
// so the rule converges geometrically (Trefethen & Weideman 2014); 400 panels reach rounding for
// m <= 0.9. A second method, independent of the AGM under test.
void quadrature_ke(double m, double& k, double& e) {
  const int n = 400;
  const double h = (kPi / 2) / n;
  k = e = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 0.5 : 1.0;
    const double s = std::sin(i * h);
    const double q = 1.0 - m * s * s;
    k += w / std::sqrt(q);
    e += w * std::sqrt(q);
  }
  k *= h;
  e *= h;
}
}  // namespace

TEST_CASE("Hertz constant meets the project's acceptance number", "[unit][verification]") {
  // docs/model.md §3: 9.41e10 N/m^1.5 for R_w = 0.46 m on R_r = 0.30 m, E = 210 GPa, ν = 0.3, given to three
  // significant digits: half a unit of the last digit.
  constexpr double kAcceptanceTol = 0.005e10;
  const double c = hertz_constant(kSteel, kNu, 0.46, kInf, 0.30);
  CHECK_THAT(c, WithinAbs(9.41e10, kAcceptanceTol));
}

TEST_CASE("Hertz constant: sphere-on-plane limit for equal curvatures", "[unit][verification]") {
  // A = B = 1/(2R): circular contact, F = (4/3) E* sqrt(R) δ^{3/2} (Johnson 1985, §4.2).
  constexpr double kSphereTol = 1e-10;  // the brief's requirement; the AGM and bisection give ~1e-15
  const double e_star = kSteel / (2 * (1 - kNu * kNu));
  for (double r : {0.3, 0.46, 0.5}) {
    const double expected = 4.0 / 3.0 * e_star * std::sqrt(r);
    CHECK_THAT(hertz_constant(kSteel, kNu, r, kInf, r), WithinRel(expected, kSphereTol));
    // Nearly equal curvatures approach the limit continuously (no 0/0 in the ellipse solve):
    // dC/C is of order of the curvature difference, 1e-9.
    CHECK_THAT(hertz_constant(kSteel, kNu, r, kInf, r * (1 + 1e-9)), WithinRel(expected, 1e-8));
  }
}

TEST_CASE("Hertz constant: wheel and rail of different steels", "[unit]") {
  // 1/E* = (1 - nu_w^2)/E_w + (1 - nu_r^2)/E_r (Johnson 1985, §4.2), here on the sphere-on-plane limit.
  const ElasticMaterial wheel{190e9, 0.27}, rail{210e9, 0.2963};
  const double e_star = 1.0 / ((1 - 0.27 * 0.27) / 190e9 + (1 - 0.2963 * 0.2963) / 210e9);
  CHECK_THAT(hertz_constant(wheel, rail, 0.46, kInf, 0.46), WithinRel(4.0 / 3.0 * e_star * std::sqrt(0.46), 1e-10));
  // one material: the same constant as the one-material form, to rounding
  const ElasticMaterial steel{kSteel, kNu};
  CHECK_THAT(hertz_constant(steel, steel, 0.46, kInf, 0.30), WithinRel(hertz_constant(kSteel, kNu, 0.46, kInf, 0.30), 1e-15));
  CHECK_THROWS_WITH(hertz_constant(ElasticMaterial{190e9, 0.6}, rail, 0.46, kInf, 0.3),
                    Catch::Contains("wheel poisson: expected in (-1, 0.5]"));
}

TEST_CASE("Hertz constant is symmetric in the two relative curvatures", "[unit]") {
  // Swapping A and B turns the ellipse by 90 degrees; the load-approach law is unchanged.
  constexpr double kSymmetryTol = 1e-14;  // the same arithmetic on swapped inputs
  const double ab = hertz_constant(kSteel, kNu, 0.46, kInf, 0.30);
  const double ba = hertz_constant(kSteel, kNu, 0.30, kInf, 0.46);
  CHECK_THAT(ab, WithinRel(ba, kSymmetryTol));
  // The wheel profile radius adds to the rail's transverse curvature: 1/0.6 + 1/0.6 = 1/0.3.
  CHECK_THAT(hertz_constant(kSteel, kNu, 0.46, 0.6, 0.6), WithinRel(ab, 1e-14));
}

TEST_CASE("Hertz ellipse satisfies Johnson's ellipsoidal-pressure relations", "[verification]") {
  // Johnson 1985 §3.6 with K, E from the independent quadrature above:
  //   A = (p0/E*) b/(e² a²) (K − E),  B = (p0/E*) b/(e² a²) ((a/b)² E − K),  δ = (p0/E*) b K,
  //   P = (2/3) π a b p0, with a the major semi-axis (along the smaller curvature A).
  // Quadrature and bisection are both at rounding level; the e² division costs ~1/e² digits.
  constexpr double kRelationTol = 1e-11;
  const double load = 100e3;  // P [N]
  const double e_star = kSteel / (2 * (1 - kNu * kNu));
  struct Geometry {
    double rw, rp, rr;
  };
  for (const Geometry g : {Geometry{0.46, kInf, 0.30}, Geometry{0.30, kInf, 0.46},
                           Geometry{0.46, 0.5, 0.2}, Geometry{0.5, kInf, 0.08}}) {
    const HertzEllipse h = hertz_ellipse(kSteel, kNu, g.rw, g.rp, g.rr, load);
    const double curv_a = 0.5 / g.rw;
    const double curv_b = 0.5 * (1 / g.rp + 1 / g.rr);
    const bool x_major = curv_a <= curv_b;
    const double a = x_major ? h.semi_axis_x : h.semi_axis_y;
    const double b = x_major ? h.semi_axis_y : h.semi_axis_x;
    const double small = std::min(curv_a, curv_b);
    const double large = std::max(curv_a, curv_b);
    const double m = 1 - (b / a) * (b / a);
    CHECK_THAT(h.eccentricity * h.eccentricity, WithinRel(m, 1e-12));
    double k = 0, e = 0;
    quadrature_ke(m, k, e);
    const double scale = h.max_pressure / e_star * b / (m * a * a);
    CHECK_THAT(scale * (k - e), WithinRel(small, kRelationTol));
    CHECK_THAT(scale * ((a / b) * (a / b) * e - k), WithinRel(large, kRelationTol));
    CHECK_THAT(h.max_pressure / e_star * b * k, WithinRel(h.compression, kRelationTol));
    CHECK_THAT(2.0 / 3.0 * kPi * a * b * h.max_pressure, WithinRel(load, 1e-14));
    CHECK_THAT(h.constant * std::pow(h.compression, 1.5), WithinRel(load, 1e-14));
  }
}

TEST_CASE("Hertz constant rejects impossible geometry", "[unit][input]") {
  CHECK_THROWS_AS(hertz_constant(-1, kNu, 0.46, kInf, 0.3), trackdyn::InputError);
  CHECK_THROWS_AS(hertz_constant(kSteel, 0.7, 0.46, kInf, 0.3), trackdyn::InputError);
  CHECK_THROWS_AS(hertz_constant(kSteel, kNu, 0.0, kInf, 0.3), trackdyn::InputError);
  CHECK_THROWS_AS(hertz_constant(kSteel, kNu, 0.46, kInf, -0.3), trackdyn::InputError);
  // A concave wheel profile tighter than the rail head: B <= 0.
  CHECK_THROWS_WITH(hertz_constant(kSteel, kNu, 0.46, -0.2, 0.3),
                    Catch::Contains("concave wheel profile"));
  // Several problems are reported together.
  try {
    hertz_constant(-1, 0.7, 0.46, kInf, 0.3);
    FAIL("expected an InputError");
  } catch (const trackdyn::InputError& err) {
    CHECK(err.problems().size() == 2);
  }
}

TEST_CASE("Hertz and linear force laws", "[unit]") {
  const HertzContact hertz{9.4e10};
  // Loss of contact: no force and no stiffness for δ <= 0.
  CHECK(hertz.force(-1e-5) == 0.0);
  CHECK(hertz.force(0.0) == 0.0);
  CHECK(hertz.stiffness(-1e-5) == 0.0);
  // F = C δ^{3/2} at δ = 1e-4 m: 9.4e10 × 1e-6 = 9.4e4 N.
  CHECK_THAT(hertz.force(1e-4), WithinRel(9.4e4, 1e-15));
  // dF/dδ against a central difference; error ~ h² F''' / 6 ~ 1e-10 relative at h = δ/1e4 plus
  // rounding eps F/h ~ 1e-12 relative.
  constexpr double kFdTol = 1e-8;
  for (double d : {1e-6, 5e-5, 2e-4}) {
    const double h = d * 1e-4;
    const double fd = (hertz.force(d + h) - hertz.force(d - h)) / (2 * h);
    CHECK_THAT(hertz.stiffness(d), WithinRel(fd, kFdTol));
    CHECK_THAT(hertz.compression(hertz.force(d)), WithinRel(d, 1e-14));
  }
  CHECK(hertz.validate().empty());
  CHECK(HertzContact{0.0}.validate().size() == 1);

  const LinearContact linear{1.5e9};
  CHECK_THAT(linear.force(-2e-5), WithinRel(-3e4, 1e-15));  // bilateral
  CHECK(linear.tangent(-2e-5) == 1.5e9);

  WheelRailContact w;
  w.hertz = hertz;
  w.linear = linear;
  CHECK(w.force(1e-4) == hertz.force(1e-4));
  CHECK(w.force(-1e-4) == 0.0);
  w.model = ContactModel::kLinear;
  CHECK(w.force(-1e-4) == linear.force(-1e-4));
  CHECK(w.stiffness(1e-4) == 1.5e9);
  CHECK_THAT(w.compression(3e4), WithinRel(2e-5, 1e-15));
  CHECK(w.validate().empty());
}
