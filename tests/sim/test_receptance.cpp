// The linearised track's point receptance (core/receptance.hpp) against
//  - an independent frequency-domain FE model of the track written here (2-node Timoshenko rail elements, discrete
//    pads, rigid half-sleeper masses and ballast, K - omega^2 M + i omega C solved per frequency): the peaks of the
//    full-track resonance, of the rail-on-pad resonance and the pinned-pinned peak;
//  - the static FE rail (fe_rail.hpp) for the low-frequency limit;
//  - a finite-difference linearisation of the time-domain right-hand side (rhs.cpp) for beam sleepers, USP
//    interface nodes and a void, so that "the same modal model" is checked where the FE says nothing.
#include <Eigen/LU>
#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>
#include <vector>

#include "approx.hpp"
#include "fe_rail.hpp"
#include "sim_support.hpp"
#include "trackdyn/core/error.hpp"
#include "trackdyn/core/receptance.hpp"

namespace {

using Complex = std::complex<double>;
using trackdyn::test::RailSection;

/// The rails' sum/difference split of a symmetric track is exact algebra: only the two LU solves' round-off.
constexpr double kSplitRel = 1e-10;
/// Issue 3's target for the resonance peaks (FE vs modal model).
constexpr double kPeakRel = 0.02;
/// Peak heights (issue 10, the pad in series with r0): the full-track and rail-on-pad peaks within 0.5 %. The
/// pad's damper outside the series with r0 (the old law) put the rail-on-pad peaks 2.6-2.8 % low; with it in
/// series they are within 0.3 %. The pinned-pinned peak (1.06 kHz) within 2 %: there the equivalent pad
/// (railpad.hpp) is 0.7 % too soft, and the peak is 1.4 % low (2.9 % with the old law).
constexpr double kPeakHeightRel = 0.005;
constexpr double kPinnedPinnedHeightRel = 0.02;
/// Issue 3's target for the low-frequency limit against the static track stiffness.
constexpr double kStaticRel = 0.01;
/// The element matrices integrated from the shape functions with 4-point Gauss (exact for the degree-6
/// products) reproduce the closed-form IIE stiffness up to round-off.
constexpr double kElementRel = 1e-12;
/// The finite-difference linearisation of the RHS is exact for a piecewise-linear RHS away from its kinks
/// (central differences of a linear function, steps 1e-5 of each state, far from the 1 mm void and the ballast's
/// compression); only round-off remains: 5.5e-9 seen, 8e-7 with steps of 1e-7.
constexpr double kLinearisationRel = 1e-6;

/// The uniform test track: rigid sleepers on rail-seat supports, so that in-phase excitation of both rails is
/// exactly one rail on pads, half-sleeper masses and half the ballast (docs/model.md §3 "Sleepers").
struct Track {
  int sleepers = 51;
  double spacing = 0.6;        ///< [m]
  double overhang = 0.3;       ///< [m]
  double pad_k = 150e6;        ///< per rail seat [N/m]
  double pad_c = 20e3;         ///< per rail seat [N s/m]
  double ballast_k = 100e6;    ///< per sleeper [N/m]
  double ballast_c = 60e3;     ///< per sleeper [N s/m]
  double sleeper_mass = 270;   ///< [kg]
  double length() const { return 2 * overhang + (sleepers - 1) * spacing; }
  double sleeper_x(int i) const { return overhang + i * spacing; }  ///< i 0-based
};

std::string case_text(const Track& t) {
  std::ostringstream s;
  s.precision(17);
  s << "title = \"receptance\"\n[simulation]\nspeed = \"100 km/h\"\ngravity = true\n"
    << trackdyn::test::kRailTable << "damping_ratio = 0\nmax_frequency = \"3 kHz\"\n"
    << "[sleeper]\nmodel = \"rigid\"\nmass = \"" << t.sleeper_mass << " kg\"\nsupport = \"rail-seats\"\n"
    << "[track]\nend_clearance = \"1 m\"\noverhang = \"" << t.overhang << " m\"\n"
    << "[[section]]\nname = \"a\"\nsleepers = " << t.sleepers << "\nspacing = \"" << t.spacing << " m\"\n"
    << "pad = { stiffness = \"" << t.pad_k << " N/m\", damping = \"" << t.pad_c << " N s/m\" }\n"
    << "ballast = { stiffness = \"" << t.ballast_k << " N/m\", damping = \"" << t.ballast_c << " N s/m\" }\n"
    << "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"1.8 t\", radius = \"0.46 m\" }\n";
  return s.str();
}

// ---------------------------------------------------------------------------------------------------------------
// FE reference. Shape functions of the 2-node Timoshenko element with interdependent interpolation (Friedman &
// Kosmatka, "An improved two-node Timoshenko beam finite element", Computers & Structures 47 (1993) 473–481,
// eqs. 17–18), xi = x/L, Phi = 12 EI/(kappa G A L^2), DOFs (w1, theta1, w2, theta2):
//   N_w   = [2xi^3 - 3xi^2 - Phi xi + 1 + Phi,  L(xi^3 - (2 + Phi/2)xi^2 + (1 + Phi/2)xi),
//            -2xi^3 + 3xi^2 + Phi xi,          L(xi^3 - (1 - Phi/2)xi^2 - (Phi/2)xi)] / (1 + Phi)
//   N_psi = [6(xi^2 - xi)/L,  3xi^2 - (4 + Phi)xi + 1 + Phi,  -6(xi^2 - xi)/L,  3xi^2 - (2 - Phi)xi] / (1 + Phi)
// K = ∫ EI N_psi'^T N_psi' + kappa G A (N_w' - N_psi)^T (N_w' - N_psi) dx (checked against fe_rail.hpp's closed
// form below), consistent M = ∫ rho A N_w^T N_w + rho I N_psi^T N_psi dx.

struct ElementMatrices {
  Eigen::Matrix4d k, m;
};

ElementMatrices timoshenko_element(const RailSection& s, double l) {
  const double phi = 12.0 * s.ei() / (s.kga() * l * l);
  const double d = 1.0 + phi;
  // 4-point Gauss-Legendre on [0, 1]
  const double gx[4] = {0.5 - 0.5 * 0.8611363115940526, 0.5 - 0.5 * 0.3399810435848563,
                        0.5 + 0.5 * 0.3399810435848563, 0.5 + 0.5 * 0.8611363115940526};
  const double gw[4] = {0.5 * 0.3478548451374538, 0.5 * 0.6521451548625461, 0.5 * 0.6521451548625461,
                        0.5 * 0.3478548451374538};
  ElementMatrices e;
  e.k.setZero();
  e.m.setZero();
  for (int g = 0; g < 4; ++g) {
    const double x = gx[g], x2 = x * x, x3 = x2 * x;
    Eigen::Vector4d nw, dnw, npsi, dnpsi;  // d/dx
    nw << 2 * x3 - 3 * x2 - phi * x + 1 + phi, l * (x3 - (2 + phi / 2) * x2 + (1 + phi / 2) * x),
        -2 * x3 + 3 * x2 + phi * x, l * (x3 - (1 - phi / 2) * x2 - (phi / 2) * x);
    dnw << (6 * x2 - 6 * x - phi) / l, 3 * x2 - 2 * (2 + phi / 2) * x + (1 + phi / 2), (-6 * x2 + 6 * x + phi) / l,
        3 * x2 - 2 * (1 - phi / 2) * x - phi / 2;
    npsi << 6 * (x2 - x) / l, 3 * x2 - (4 + phi) * x + 1 + phi, -6 * (x2 - x) / l, 3 * x2 - (2 - phi) * x;
    dnpsi << 6 * (2 * x - 1) / (l * l), (6 * x - (4 + phi)) / l, -6 * (2 * x - 1) / (l * l), (6 * x - (2 - phi)) / l;
    nw /= d;
    dnw /= d;
    npsi /= d;
    dnpsi /= d;
    const Eigen::Vector4d gamma = dnw - npsi;
    e.k += gw[g] * l * (s.ei() * dnpsi * dnpsi.transpose() + s.kga() * gamma * gamma.transpose());
    e.m += gw[g] * l *
           (s.density * s.area * nw * nw.transpose() + s.density * s.second_moment * npsi * npsi.transpose());
  }
  return e;
}

/// One rail with pads, rigid half-sleepers (mass m/2) and half the ballast: the in-phase half track.
class FeTrack {
 public:
  FeTrack(const RailSection& s, const Track& t, int elements_per_bay) : t_(t) {
    // nodes: the rail ends, every sleeper, elements_per_bay equal elements per bay, 5 per overhang
    const int per_overhang = std::max(1, static_cast<int>(std::ceil(t.overhang / (t.spacing / elements_per_bay))));
    for (int k = 0; k < per_overhang; ++k) x_.push_back(t.overhang * k / per_overhang);
    for (int i = 0; i + 1 < t.sleepers; ++i)
      for (int k = 0; k < elements_per_bay; ++k) x_.push_back(t.sleeper_x(i) + t.spacing * k / elements_per_bay);
    for (int k = 0; k <= per_overhang; ++k) x_.push_back(t.sleeper_x(t.sleepers - 1) + t.overhang * k / per_overhang);
    const int nn = static_cast<int>(x_.size());
    n_ = 2 * nn + t.sleepers;
    std::vector<Eigen::Triplet<double>> tk, tm, tc;
    for (int e = 0; e + 1 < nn; ++e) {
      const ElementMatrices em = timoshenko_element(s, x_[e + 1] - x_[e]);
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          tk.emplace_back(2 * e + a, 2 * e + b, em.k(a, b));
          tm.emplace_back(2 * e + a, 2 * e + b, em.m(a, b));
        }
    }
    for (int i = 0; i < t.sleepers; ++i) {
      const int r = 2 * node(t.sleeper_x(i)), sl = 2 * nn + i;
      auto couple = [&](std::vector<Eigen::Triplet<double>>& tr, double v) {
        tr.emplace_back(r, r, v);
        tr.emplace_back(sl, sl, v);
        tr.emplace_back(r, sl, -v);
        tr.emplace_back(sl, r, -v);
      };
      couple(tk, t.pad_k);
      couple(tc, t.pad_c);
      tk.emplace_back(sl, sl, 0.5 * t.ballast_k);
      tc.emplace_back(sl, sl, 0.5 * t.ballast_c);
      tm.emplace_back(sl, sl, 0.5 * t.sleeper_mass);
    }
    k_.resize(n_, n_);
    m_.resize(n_, n_);
    c_.resize(n_, n_);
    k_.setFromTriplets(tk.begin(), tk.end());
    m_.setFromTriplets(tm.begin(), tm.end());
    c_.setFromTriplets(tc.begin(), tc.end());
  }
  int node(double x) const {
    int best = 0;
    for (int k = 1; k < static_cast<int>(x_.size()); ++k)
      if (std::abs(x_[k] - x) < std::abs(x_[best] - x)) best = k;
    REQUIRE(std::abs(x_[best] - x) < 1e-9);
    return best;
  }
  /// u(x) / F for a unit force at x [m/N].
  Complex receptance(double f, double x) {
    const double w = 2 * M_PI * f;
    const Eigen::SparseMatrix<Complex> a =
        k_.cast<Complex>() - (w * w) * m_.cast<Complex>() + Complex(0, w) * c_.cast<Complex>();
    if (!analysed_) lu_.analyzePattern(a);  // the same pattern (K, M, C summed) at every frequency
    analysed_ = true;
    lu_.factorize(a);
    REQUIRE(lu_.info() == Eigen::Success);
    Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n_);
    const int i = 2 * node(x);
    b[i] = 1.0;
    return lu_.solve(b)[i];
  }
  double rail_mass() const {  // the assembled rail's rigid translation carries rho A L
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n_);
    for (std::size_t k = 0; k < x_.size(); ++k) u[2 * static_cast<int>(k)] = 1.0;
    return u.dot(m_ * u);
  }

 private:
  Track t_;
  std::vector<double> x_;
  int n_ = 0;
  Eigen::SparseMatrix<double> k_, m_, c_;
  Eigen::SparseLU<Eigen::SparseMatrix<Complex>> lu_;
  bool analysed_ = false;
};

/// A peak of |H|: the largest sample inside [f_lo, f_hi] (which must be interior), refined by the parabola
/// through it and its two neighbours.
struct Peak {
  double frequency = 0, magnitude = 0;
};

Peak find_peak(const std::vector<double>& f, const std::vector<double>& h, double f_lo, double f_hi) {
  int best = -1;
  for (int k = 1; k + 1 < static_cast<int>(f.size()); ++k)
    if (f[k] >= f_lo && f[k] <= f_hi && (best < 0 || h[k] > h[best])) best = k;
  REQUIRE(best > 0);
  REQUIRE(h[best] >= h[best - 1]);  // a maximum inside the window, not its edge
  REQUIRE(h[best] >= h[best + 1]);
  REQUIRE(f[best] > f_lo);
  REQUIRE(f[best] < f_hi);
  const double y0 = h[best - 1], y1 = h[best], y2 = h[best + 1], df = f[best + 1] - f[best];
  const double den = y0 - 2 * y1 + y2;
  const double shift = den != 0 ? 0.5 * (y0 - y2) / den : 0.0;
  return {f[best] + shift * df, y1 - 0.25 * (y0 - y2) * shift};
}

}  // namespace

TEST_CASE("receptance FE reference: element matrices from the shape functions", "[verification]") {
  const RailSection s;
  const double l = 0.06;
  const ElementMatrices e = timoshenko_element(s, l);
  const double phi = 12.0 * s.ei() / (s.kga() * l * l);
  Eigen::Matrix4d k;  // closed form (fe_rail.hpp, Przemieniecki 1968 §5.4)
  k << 12, 6 * l, -12, 6 * l, 6 * l, (4 + phi) * l * l, -6 * l, (2 - phi) * l * l, -12, -6 * l, 12, -6 * l, 6 * l,
      (2 - phi) * l * l, -6 * l, (4 + phi) * l * l;
  k *= s.ei() / ((1 + phi) * l * l * l);
  CHECK((e.k - k).norm() <= kElementRel * k.norm());
  // rigid translation carries the element's mass rho A L
  const Eigen::Vector4d u(1, 0, 1, 0);
  CHECK_THAT(u.dot(e.m * u), trackdyn::test::WithinRel(s.density * s.area * l, kElementRel));
}

TEST_CASE("receptance: peaks and static limit against a frequency-domain FE track", "[verification]") {
  const Track t;
  const RailSection sec;  // the kRailTable values
  const auto built = trackdyn::test::build(case_text(t));
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  FeTrack fe(sec, t, 10);  // element length spacing / 10
  REQUIRE_THAT(fe.rail_mass(), trackdyn::test::WithinRel(sec.density * sec.area * t.length(), kElementRel));

  const int mid = t.sleepers / 2;  // 0-based: sleeper 26 of 51
  const double x_span = t.sleeper_x(mid) + 0.5 * t.spacing;
  const double x_seat = t.sleeper_x(mid);

  // Low-frequency limit: the static deflection per unit force of the same track (static FE, exact for nodal
  // loads), the rail on springs series(k_p, k_b/2) per seat.
  for (double x : {x_span, x_seat}) {
    std::vector<double> nodes = {0.0, t.length(), x};
    for (int i = 0; i < t.sleepers; ++i) nodes.push_back(t.sleeper_x(i));
    trackdyn::test::FeRail st(sec, nodes);
    for (int i = 0; i < t.sleepers; ++i)
      st.add_spring(t.sleeper_x(i), trackdyn::test::series(t.pad_k, 0.5 * t.ballast_k));
    st.add_force(x, 1.0);
    st.solve();
    const double static_flex = st.displacement(x);
    const trackdyn::core::PointReceptance h(m, scenario, x);
    const Complex h1 = h(1.0);  // 1 Hz: (1 Hz / f_track)^2 ~ 1e-4 from statics
    std::printf("static limit at x = %.2f m: FE static %.6e m/N, modal |H(1 Hz)| %.6e m/N (%+.3f %%)\n", x,
                static_flex, std::abs(h1), 100 * (std::abs(h1) / static_flex - 1));
    CHECK(trackdyn::test::close(std::abs(h1), static_flex, kStaticRel));
  }

  // Peaks on a 1 Hz grid, parabolic refinement. Windows (which peak is which): the full-track resonance (rail
  // and sleepers on the ballast, ~ sqrt(k_eq / (m_s/2 + rho A s)) / 2 pi ~ 75 Hz raised by the rail's spread),
  // the rail on the pads (~ sqrt(k_p / (rho A s)) / 2 pi ~ 330 Hz raised likewise), and pinned-pinned
  // (0.6 m: ~ 1 kHz).
  std::vector<double> f;
  for (double v = 20; v <= 1400; v += 1.0) f.push_back(v);
  struct Window {
    const char* name;
    double lo, hi;
    bool span_only;
  };
  const Window windows[] = {{"full track on ballast", 40, 300, false},
                            {"rail on pads", 300, 800, false},
                            {"pinned-pinned", 800, 1400, true}};
  const auto t0 = std::chrono::steady_clock::now();
  double modal_seconds = 0;
  for (double x : {x_span, x_seat}) {
    const trackdyn::core::PointReceptance h(m, scenario, x);
    std::vector<double> hm, hf;
    const auto tm0 = std::chrono::steady_clock::now();
    for (double v : f) hm.push_back(std::abs(h(v)));
    modal_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tm0).count();
    for (double v : f) hf.push_back(std::abs(fe.receptance(v, x)));
    for (const Window& w : windows) {
      if (w.span_only && x != x_span) continue;
      const Peak pf = find_peak(f, hf, w.lo, w.hi);
      const Peak pm = find_peak(f, hm, w.lo, w.hi);
      std::printf("%-22s x = %.2f m: FE %8.2f Hz %.4e m/N | modal %8.2f Hz %.4e m/N | df %+.3f %%, d|H| %+.2f %%\n",
                  w.name, x, pf.frequency, pf.magnitude, pm.frequency, pm.magnitude,
                  100 * (pm.frequency / pf.frequency - 1), 100 * (pm.magnitude / pf.magnitude - 1));
      CHECK(trackdyn::test::close(pm.frequency, pf.frequency, kPeakRel));
      CHECK(trackdyn::test::close(pm.magnitude, pf.magnitude, w.span_only ? kPinnedPinnedHeightRel : kPeakHeightRel));
    }
  }
  std::printf("receptance test: %zu frequencies x 2 points, modal %.2f s, total %.2f s\n", f.size(), modal_seconds,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

TEST_CASE("receptance equals the finite-difference linearisation of the time-domain RHS", "[verification]") {
  // Beam sleepers on a uniform bed, a USP section (damped interface nodes), a void that is open under the
  // self-weight and a tensionless ballast; static correction off, so that the force enters only through the
  // rail modes at x, as a wheel force would through the RHS.
  const std::string text = std::string("title = \"lin\"\n[simulation]\nspeed = \"100 km/h\"\ngravity = true\n") +
                           trackdyn::test::kRailTable +
                           "damping_ratio = 0.01\nmax_frequency = \"1.5 kHz\"\nstatic_correction = false\n"
                           "[sleeper]\nmodel = \"beam\"\nmax_frequency = \"1.5 kHz\"\nbed_points = 4\n"
                           "[track]\nend_clearance = \"1 m\"\n"
                           "[[section]]\nname = \"a\"\nsleepers = 8\nspacing = \"0.6 m\"\n"
                           "pad = { stiffness = \"120 kN/mm\", damping = \"15 kNs/m\" }\n"
                           "ballast = { stiffness = \"180 kN/mm\", damping = \"60 kNs/m\", tensionless = true }\n"
                           "[[section]]\nname = \"b\"\nsleepers = 8\nspacing = \"0.6 m\"\n"
                           "pad = { stiffness = \"120 kN/mm\", damping = \"15 kNs/m\" }\n"
                           "ballast = { stiffness = \"900 kN/mm\", damping = \"60 kNs/m\" }\n"
                           "usp = { stiffness = \"100 kN/mm\", damping = \"10 kNs/m\" }\n"
                           "[[void]]\nsleepers = \"4..5\"\ngap = \"1 mm\"\n"
                           "[vehicle]\ntype = \"wheelset\"\nwheelset = { mass = \"1.8 t\", radius = \"0.46 m\" }\n";
  const auto built = trackdyn::test::build(text);
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::Scenario& scenario = built.scenario;
  using trackdyn::core::State;
  using trackdyn::core::StateLayout;
  trackdyn::core::Model track = m;
  track.vehicle.reset();
  track.layout = StateLayout(m.layout.n_rail(), m.layout.n_sleeper(), m.layout.n_nodes(), 0);
  const StateLayout& L = track.layout;
  REQUIRE(L.n_nodes() > 0);
  trackdyn::core::Workspace ws(track);
  State xs = State::Zero(L.size());
  trackdyn::core::solve_static(track, scenario, ws, xs, 0.0);
  const trackdyn::core::Rhs rhs(track, scenario, ws);
  const int n = L.size();
  Eigen::MatrixXd jac(n, n);
  State xp = xs, fp(n), fm(n);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-5 * std::max(1e-3, std::abs(xs[k]));
    xp[k] = xs[k] + h;
    rhs(xp, fp, 0.0);
    xp[k] = xs[k] - h;
    rhs(xp, fm, 0.0);
    xp[k] = xs[k];
    jac.col(k) = (fp - fm) / (2 * h);
  }
  const double x0 = m.sleepers[5].x + 0.3;  // mid-span next to the void
  const int nr = m.rail.size();
  Eigen::VectorXd wx(nr);
  m.rail.beam->evaluate(x0, wx.data(), nullptr, nullptr, nullptr);
  double worst = 0;
  for (int rail : {trackdyn::core::kBothRails, 0}) {
    const trackdyn::core::PointReceptance h(m, scenario, x0, rail);
    const trackdyn::core::PointReceptance h_full(m, scenario, x0, rail, false);  // the coupled 2 ns system
    CHECK(h.open_bed_points() == 2 * 4);  // the two void sleepers, four bed points each
    CHECK(h.static_state_solved());
    const double a[2] = {1.0, rail == 0 ? 0.0 : 1.0};
    Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n);
    for (int r = 0; r < 2; ++r) b.segment(L.rail_v(r), nr) = (a[r] * wx).cast<Complex>();
    for (double f : {25.0, 80.0, 150.0, 400.0, 900.0, 1300.0}) {
      const double w = 2 * M_PI * f;
      Eigen::MatrixXcd sys = -jac.cast<Complex>();
      sys.diagonal().array() += Complex(0, w);
      const Eigen::VectorXcd z = sys.partialPivLu().solve(b);
      Complex u = 0;
      for (int r = 0; r < 2; ++r) u += a[r] * wx.cast<Complex>().dot(z.segment(L.rail_q(r), nr));
      u /= (a[0] * a[0] + a[1] * a[1]);
      const Complex hv = h(f);
      INFO("f = " << f << " Hz, rail " << rail << ": RHS linearisation " << u << ", receptance " << hv);
      CHECK(std::abs(hv - u) <= kLinearisationRel * std::abs(u));
      CHECK(std::abs(h_full(f) - hv) <= kSplitRel * std::abs(hv));
      worst = std::max(worst, std::abs(hv - u) / std::abs(u));
    }
  }
  std::printf("receptance vs RHS linearisation: largest relative difference %.2e\n", worst);
}

TEST_CASE("receptance: bad excitation point or rail", "[input]") {
  const Track t;
  const auto built = trackdyn::test::build(case_text(t));
  CHECK_THROWS_AS(trackdyn::core::PointReceptance(built.model, built.scenario, -0.1), trackdyn::InputError);
  CHECK_THROWS_AS(trackdyn::core::PointReceptance(built.model, built.scenario, t.length() + 0.1), trackdyn::InputError);
  CHECK_THROWS_AS(trackdyn::core::PointReceptance(built.model, built.scenario, 1.0, 2), trackdyn::InputError);
  const trackdyn::core::PointReceptance h(built.model, built.scenario, 10.0);
  CHECK_THROWS_AS(h(0.0), trackdyn::InputError);
}

TEST_CASE("railpads' dynamic stiffness at 0 Hz is the Hessian of their stored energy, pad-to-pad terms included",
          "[verification]") {
  // Linear pads with the static correction (so Model::pad_pairs is not empty): the pads' stored energy
  // (1/2) Σ S χ at modal displacements q is (1/2) qᵀ K q with K the railpads' add_dynamic_stiffness at ω = 0.
  namespace core = trackdyn::core;
  namespace contact = trackdyn::contact;
  const auto built = trackdyn::test::build(std::string(R"(title = "pad stiffness"
[simulation]
speed = "100 km/h"
start = "4 m"
end = "5 m"
)") + trackdyn::test::kRailTable + R"(max_frequency = "2 kHz"
[sleeper]
model = "rigid"
mass = "270 kg"
support = "rail-seats"
[track]
end_clearance = "1 m"
[[section]]
name = "a"
sleepers = 12
spacing = "0.6 m"
pad = { stiffness = "120 kN/mm", damping = "15 kNs/m" }
ballast = { stiffness = "180 kN/mm", damping = "60 kNs/m" }
[vehicle]
type = "wheelset"
wheelset = { mass = "1.8 t", radius = "0.46 m", load = "100 kN" }
)");
  const core::Model& m = built.model;
  REQUIRE(!m.pad_pairs.empty());
  const core::Element& pads = *m.elements.front();
  REQUIRE(pads.name() == "railpad");
  core::Linearisation lin;
  for (int i = 0; i < m.num_sleepers(); ++i)
    for (int r = 0; r < 2; ++r) lin.pads.push_back(contact::series_pad(m.sleepers[i].pad, 0.0, m.rail.residual_flexibility));
  core::DynamicStiffness k(m.layout);
  pads.add_dynamic_stiffness(m, 0.0, lin, k);
  // a modal state: every modal displacement 1e-6 (1 + 0.3 sin n), velocities 0; the rail moves down (z down)
  // away from the wheel, which stays at 0: no contact force, so no wheel load on the pads' spring parts
  core::State x = core::State::Zero(m.layout.size());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(k.size());
  for (int i = 0; i < m.layout.size(); ++i)
    if (k.row(i) >= 0) x[i] = q[k.row(i)] = 1e-6 * (1.0 + 0.3 * std::sin(1.0 + i));
  core::Workspace ws(m);
  core::State dxdt(x.size());
  core::Rhs(m, built.scenario, ws)(x, dxdt, 0.0);
  REQUIRE(ws.contact_force.cwiseAbs().maxCoeff() == 0.0);
  const double energy = pads.stored_energy(m, built.scenario, ws, x);
  const double quadratic = 0.5 * q.dot(k.matrix().real() * q);
  CHECK(k.matrix().imag().norm() == 0.0);
  // without the pair terms the two differ by ~ k_s r(0.6 m) ~ 1e-4 relative
  CHECK(std::abs(energy - quadratic) <= 1e-10 * std::abs(energy));

  // The damper, c_s = c/(1 + k r0)² (railpad.hpp): at velocities v = q the dissipated power Σ c_s χ̇² is
  // qᵀ Im K(ω) q / ω (c instead of c_s differs by 2 k r0 ~ 3 %).
  const double omega = 2.0 * 3.141592653589793 * 100.0;
  core::DynamicStiffness kw(m.layout);
  pads.add_dynamic_stiffness(m, omega, lin, kw);
  const core::StateLayout& L = m.layout;
  for (int r = 0; r < 2; ++r) x.segment(L.rail_v(r), L.n_rail()) = x.segment(L.rail_q(r), L.n_rail());
  x.segment(L.sleeper_v(), L.n_sleeper()) = x.segment(L.sleeper_q(), L.n_sleeper());
  core::Rhs(m, built.scenario, ws)(x, dxdt, 0.0);
  const double power = pads.dissipated_power(m, built.scenario, ws, x);
  CHECK_THAT(power, trackdyn::test::WithinRel(q.dot(kw.matrix().imag() * q) / omega, 1e-12));
}
