// trackdyn command line (SPEC §5). Exit status: app/exit_status.hpp.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_status.hpp"
#include "trackdyn/core/case_keys.hpp"
#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/error.hpp"
#include "trackdyn/core/h5_writer.hpp"
#include "trackdyn/core/model_builder.hpp"
#include "trackdyn/core/receptance.hpp"
#include "trackdyn/core/rhs.hpp"
#include "trackdyn/core/simulation.hpp"
#include "trackdyn/core/stability.hpp"
#include "trackdyn/core/version.hpp"

namespace {

using namespace trackdyn;
using namespace trackdyn::core;

std::atomic<int> g_stop{0};
extern "C" void on_signal(int sig) { g_stop.store(sig); }

const char* kUsage =
    "usage:\n"
    "  trackdyn run CASE [-o OUT.h5] [--set KEY=VALUE ...]   one simulation\n"
    "  trackdyn check CASE [--set KEY=VALUE ...]            validate and print the resolved model\n"
    "  trackdyn modes CASE [--json] [--set KEY=VALUE ...]   rail and sleeper natural frequencies\n"
    "  trackdyn sweep CASE [-o DIR] [--jobs N]              every case of [sweep], in parallel\n"
    "  trackdyn receptance CASE --x X [--rail R] [--f F0:F1:DF] [-o OUT.h5]   track point receptance\n"
    "  trackdyn keys CASE...                                the case keys these files use (Markdown table)\n"
    "  trackdyn --version\n";

struct Args {
  std::string command, case_path, output;
  std::vector<std::string> sets;
  bool json = false;
};

Args parse_args(int argc, char** argv) {
  Args a;
  if (argc < 2) throw InputError(std::string("no command given\n") + kUsage);
  a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&](const char* flag) {
      if (i + 1 >= argc) throw InputError(std::string(flag) + ": expected a value");
      return std::string(argv[++i]);
    };
    if (s == "-o" || s == "--output") a.output = value("-o");
    else if (s == "--set") a.sets.push_back(value("--set"));
    else if (s.rfind("--set=", 0) == 0) a.sets.push_back(s.substr(6));
    else if (s == "--json") a.json = true;
    else if (!s.empty() && s[0] == '-') throw InputError("unknown option " + s + "\n" + kUsage);
    else if (a.case_path.empty()) a.case_path = s;
    else throw InputError("unexpected argument " + s + "\n" + kUsage);
  }
  if (a.case_path.empty()) throw InputError("no CASE file given\n" + std::string(kUsage));
  return a;
}

std::string default_output(const std::string& case_path) {
  std::string base = case_path;
  const auto slash = base.find_last_of('/');
  if (slash != std::string::npos) base = base.substr(slash + 1);
  const auto dot = base.rfind(".toml");
  if (dot != std::string::npos) base = base.substr(0, dot);
  return base + ".h5";
}

int cmd_modes(const Args& a) {
  const Case c = read_case(a.case_path, a.sets);
  const BuiltModel b = build_model(c);
  const Model& m = b.model;
  const Eigen::VectorXd& wr = m.rail.beam->omega();
  if (a.json) {
    std::cout << std::setprecision(10) << "{\n  \"units\": \"Hz\",\n  \"rail\": {\"theory\": \""
              << (b.info.rail_theory == modes::BeamTheory::kTimoshenko ? "timoshenko" : "euler-bernoulli")
              << "\", \"length_m\": " << b.info.rail_length << ", \"frequencies\": [";
    for (Eigen::Index n = 0; n < wr.size(); ++n) std::cout << (n ? ", " : "") << wr[n] / (2 * M_PI);
    std::cout << "]},\n  \"sleepers\": [";
    for (std::size_t t = 0; t < m.sleeper_types.size(); ++t) {
      const SleeperType& st = m.sleeper_types[t];
      std::cout << (t ? ", " : "") << "{\"name\": \"" << st.name << "\", \"frequencies\": [";
      for (int n = 0; n < st.size(); ++n) std::cout << (n ? ", " : "") << std::sqrt(st.coeff.omega2[n]) / (2 * M_PI);
      std::cout << "]}";
    }
    std::cout << "]\n}\n";
    return 0;
  }
  std::cout << "Rail (" << c.rail.profile << ", "
            << (b.info.rail_theory == modes::BeamTheory::kTimoshenko ? "Timoshenko" : "Euler-Bernoulli")
            << ", free-free, L = " << b.info.rail_length << " m): " << wr.size() << " modes to "
            << c.rail.max_frequency << " Hz (2 rigid)\n";
  std::cout << "  cut-off frequency sqrt(kGA/rhoI)/2pi = " << m.rail.beam->cutoff_omega() / (2 * M_PI)
            << " Hz; pinned-pinned at the reference spacing = " << b.info.pinned_pinned_hz << " Hz\n";
  std::cout << "   mode   frequency [Hz]\n";
  for (Eigen::Index n = 0; n < wr.size(); ++n)
    std::cout << std::setw(7) << n + 1 << "   " << std::fixed << std::setprecision(3) << wr[n] / (2 * M_PI)
              << "\n";
  for (const SleeperType& st : m.sleeper_types) {
    std::cout << std::defaultfloat << "Sleeper type '" << st.name << "': " << st.size() << " modes\n";
    std::cout << "   mode   frequency [Hz]\n";
    for (int n = 0; n < st.size(); ++n)
      std::cout << std::setw(7) << n + 1 << "   " << std::fixed << std::setprecision(3)
                << std::sqrt(st.coeff.omega2[n]) / (2 * M_PI) << "\n";
  }
  return 0;
}

int cmd_check(const Args& a) {
  const Case c = read_case(a.case_path, a.sets);
  const BuiltModel b = build_model(c);
  const Model& m = b.model;
  const StabilityEstimate est = estimate_stability(m, b.scenario, c.simulation.time_step);
  std::cout << std::setprecision(6);
  std::cout << "Case: " << (c.title.empty() ? a.case_path : c.title) << "\n";
  std::cout << "Rail: " << c.rail.profile << ", L = " << b.info.rail_length << " m, " << m.rail.size()
            << " modes per rail to " << c.rail.max_frequency << " Hz; residual flexibility (static correction) "
            << m.rail.residual_flexibility << " m/N; pinned-pinned " << b.info.pinned_pinned_hz << " Hz\n";
  std::cout << "Sections (static track stiffness = wheel load per rail / rail deflection, load over the middle "
               "sleeper, both rails in phase, from the linearised track at 0.1 Hz):\n";
  int first_sleeper = 0;
  for (const Section& s : c.sections) {
    const double x_mid = b.info.sleeper_x[static_cast<std::size_t>(first_sleeper + s.sleepers / 2)];
    first_sleeper += s.sleepers;
    const double k_static = 1.0 / std::abs(PointReceptance(m, b.scenario, x_mid)(0.1));
    std::cout << "  " << s.name << ": " << s.sleepers << " sleepers at " << s.spacing << " m; pad "
              << s.pad.stiffness.value_or(0) / 1e6 << " kN/mm, " << s.pad.damping / 1e3
              << " kNs/m per rail seat; ballast " << s.ballast.stiffness / 1e6 << " kN/mm per sleeper ("
              << s.ballast.stiffness / 2e6 << " kN/mm per rail seat)";
    if (s.usp) std::cout << "; USP " << s.usp->stiffness / 1e6 << " kN/mm per sleeper";
    std::cout << "; static track stiffness " << k_static / 1e6 << " kN/mm (x = " << x_mid << " m)\n";
  }
  std::cout << "Sleepers: " << m.num_sleepers() << " (x = " << b.info.sleeper_x.front() << " .. "
            << b.info.sleeper_x.back() << " m), " << m.sleeper_types.size() << " type(s), "
            << m.layout.n_sleeper() << " sleeper modes, " << m.n_bed_points << " bed points, "
            << m.layout.n_nodes() << " interface-node states\n";
  for (int i = 0; i < m.num_sleepers(); ++i)
    if (b.info.gap_weightless[i] != 0 || b.info.gap_self_weight[i] != 0)
      std::cout << "  void at sleeper " << i + 1 << ": clearance " << b.info.gap_self_weight[i] * 1e3
                << " mm under self-weight, " << b.info.gap_weightless[i] * 1e3 << " mm weightless\n";
  std::cout << "Vehicle: " << m.vehicle->num_dofs() << " coordinates, " << m.num_wheelsets() << " wheelsets; contact";
  // one law per wheelset (a train's vehicles may differ): runs of equal laws are printed once
  for (int k = 0; k < m.num_wheelsets();) {
    const contact::WheelRailContact& law = m.contact[static_cast<std::size_t>(k)];
    const bool hertz = law.model == contact::ContactModel::kHertz;
    const double value = hertz ? law.hertz.constant : law.linear.stiffness;
    int last = k;
    while (last + 1 < m.num_wheelsets()) {
      const contact::WheelRailContact& nx = m.contact[static_cast<std::size_t>(last + 1)];
      if (nx.model != law.model || (hertz ? nx.hertz.constant : nx.linear.stiffness) != value) break;
      ++last;
    }
    std::cout << (k ? "; " : " ") << "wheelset" << (last > k ? "s " : " ") << k + 1
              << (last > k ? ".." + std::to_string(last + 1) : std::string()) << ": "
              << (hertz ? "Hertz C_H = " : "linear k = ") << value << (hertz ? " N/m^1.5" : " N/m");
    k = last + 1;
  }
  std::cout << "\n";
  std::cout << "State: " << m.layout.size() << " values\n";
  {
    // The estimates build_model checked before building (ModelInfo::size), against this machine.
    const SizeEstimate& e = b.info.size;
    const std::string out = default_output(a.case_path);
    auto mb = [](double bytes) {
      return std::isfinite(bytes) ? std::to_string(std::llround(bytes / 1e6)) + " MB" : std::string("unknown");
    };
    std::cout << "Size estimate: " << e.rail_modes << " modes per rail (" << m.rail.size() << " computed), "
              << e.state << " state values; memory about " << mb(e.memory_bytes()) << " (rail mode table "
              << mb(e.mode_table_bytes) << ", static Jacobian " << mb(e.jacobian_bytes) << ", model and workspace "
              << mb(e.model_bytes) << ", summary series " << mb(e.buffer_bytes) << ") of "
              << mb(available_memory()) << " available; run file about " << mb(e.output_bytes) << " for "
              << e.samples << " samples (uncompressed), " << mb(free_disk(out)) << " free for " << out << "\n";
  }
  std::cout << "Run: first wheelset from x = " << b.info.start << " m to " << b.info.end << " m";
  if (c.simulation.analysis == Analysis::dynamic)
    std::cout << " at " << c.simulation.speed * 3.6 << " km/h (" << (b.info.end - b.info.start) / c.simulation.speed
              << " s, " << std::lround((b.info.end - b.info.start) / c.simulation.speed / c.simulation.time_step)
              << " steps of " << c.simulation.time_step * 1e6 << " us)";
  std::cout << "\nSummary window: " << b.info.window_start << " .. " << b.info.window_end
            << " m (each wheelset's extremes count while it is inside)";
  {
    std::string outside;
    for (int k = 0; k < m.num_wheelsets(); ++k)
      if (!b.info.enters_window[static_cast<std::size_t>(k)]) outside += (outside.empty() ? "" : ", ") + std::to_string(k + 1);
    if (!outside.empty())
      std::cout << "\nwarning: wheelset(s) " << outside << " never enter the summary window: their extremes will be "
                   "missing (NaN); widen summary.window or lengthen the run (simulation.end)";
  }
  std::cout << "\nStability: largest eigenvalue magnitude rho ~ " << est.rho << " 1/s (" << est.source
            << "); h*rho = " << est.h_rho << " (rk4 limit " << kRk4StabilityLimit
            << "); h*omega_max = " << est.h_omega << "\n";
  if (est.h_omega > 0.4) std::cout << "warning: h*omega_max > 0.4: the highest modes are poorly resolved\n";
  if (c.simulation.analysis == Analysis::dynamic) {
    // Run-time estimate: right-hand-side calls timed here (an rk4 step is 4 calls plus vector operations, ~5 %).
    Workspace ws(m);
    const Rhs rhs(m, b.scenario, ws);
    const State x = State::Zero(m.layout.size());
    State dxdt(m.layout.size());
    constexpr int kCalls = 50;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kCalls; ++i) rhs(x, dxdt, 0.0);
    const double per_call = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kCalls;
    const double steps = (b.info.end - b.info.start) / c.simulation.speed / c.simulation.time_step;
    std::cout << "Run time: one right-hand side " << per_call * 1e6 << " us here; ";
    if (c.simulation.integrator == Integrator::rk4)
      std::cout << "rk4 ~ " << std::lround(steps) << " steps x 4.2 calls ~ " << std::setprecision(3)
                << steps * 4.2 * per_call << " s (without output)\n";
    else
      std::cout << "adaptive: 6 (dopri5) or 13 (rkf78) calls per accepted step; the step count depends on the "
                   "tolerances\n";
  }
  // The same rule as `run`: a step that run would refuse is an input error here too (after the report above).
  std::cout.flush();
  require_stable_step(c, m, b.scenario);
  return 0;
}

// The key reference of docs/case-format.md: every key the reader asks for while reading the given files.
int cmd_keys(int argc, char** argv) {
  if (argc < 1) throw InputError(std::string("keys: expected one or more case files\n") + kUsage);
  const std::vector<std::string> files(argv, argv + argc);
  std::cout << "| key | takes | default | accepted | required |\n|---|---|---|---|---|\n";
  for (const KeyInfo& k : case_keys(files))
    std::cout << "| `" << k.key << "` | " << k.type << " | " << (k.default_value.empty() || k.required ? "" : "`" + k.default_value + "`")
              << " | " << k.range << " | " << (k.required ? "yes" : "") << " |\n";
  return 0;
}

int cmd_run(const Args& a) {
  const Case c = read_case(a.case_path, a.sets);
  RunOptions opt;
  // run_case writes OUT.part and renames it to OUT once closed (docs/outputs.md).
  opt.output = a.output.empty() ? default_output(a.case_path) : a.output;
  opt.progress = true;
  opt.stop = &g_stop;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const RunSummary s = run_case(c, opt);
  const int nw = static_cast<int>(s.static_force.size() / 2);
  // Only a complete run takes the final path; an interrupted one stays OUT.part (docs/outputs.md).
  std::cout << "Wrote " << (s.status == "complete" ? opt.output : core::writing_path(opt.output)) << " (" << s.status << ", " << s.steps << " steps, " << std::fixed
            << std::setprecision(2) << s.wall_seconds << " s)\n";
  std::cout << "wheelset rail  static [kN]  max [kN]  min [kN]  overload  unload  no contact [ms]\n";
  std::string outside;  // wheelsets that never entered the window: their extremes are missing (NaN)
  for (int j = 0; j < 2 * nw; ++j) {
    std::cout << std::setw(8) << j / 2 + 1 << std::setw(5) << j % 2 << std::setw(13) << s.static_force[j] / 1e3
              << std::setw(10) << s.max_force[j] / 1e3 << std::setw(10) << s.min_force[j] / 1e3 << std::setw(10)
              << ratio(s.max_force[j], s.static_force[j]) << std::setw(8) << ratio(s.min_force[j], s.static_force[j])
              << std::setw(16) << s.loss_of_contact[j] * 1e3 << "\n";
    if (j % 2 == 1 && s.in_window[j] == 0) outside += (outside.empty() ? "" : ", ") + std::to_string(j / 2 + 1);
  }
  if (!outside.empty())
    std::cerr << "warning: wheelset(s) " << outside << " never entered the summary window [" << s.window_start
              << ", " << s.window_end << "] m: their extremes are missing (nan; /summary/in_window = 0)\n";
  std::cout << "largest rail displacement under a wheel: " << s.max_rail_displacement * 1e3 << " mm\n"
            << "largest pad force: " << s.max_pad_force / 1e3 << " kN (sleeper " << s.max_pad_force_sleeper
            << ")\nlargest ballast force: " << s.max_ballast_force / 1e3 << " kN (sleeper "
            << s.max_ballast_force_sleeper << ")\n";
  if (s.status == "complete") return app::kExitSuccess;
  // The only other status a returning run_case gives: stopped by the signal (a divergence throws).
  return g_stop.load() != 0 ? app::exit_status_for_signal(g_stop.load()) : app::kExitNumerical;
}

}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f) write() then fails with EFBIG and the run reports a file error (exit 3);
  // SIGXFSZ's default would end the process without a word. Sweep children inherit the setting through execv.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    if (argc > 1 && (std::strcmp(argv[1], "--version") == 0)) {
      std::cout << "trackdyn " << trackdyn::version_line() << "\n";
      return 0;
    }
    if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
      std::cout << kUsage;
      return 0;
    }
    // Commands with their own options parse their arguments themselves (commands.hpp).
    if (argc > 1 && std::strcmp(argv[1], "keys") == 0) return cmd_keys(argc - 2, argv + 2);
    if (argc > 1 && std::strcmp(argv[1], "sweep") == 0) return trackdyn::app::cmd_sweep(argc - 2, argv + 2);
    if (argc > 1 && std::strcmp(argv[1], "receptance") == 0)
      return trackdyn::app::cmd_receptance(argc - 2, argv + 2);
    const Args a = parse_args(argc, argv);
    if (a.command == "modes") return cmd_modes(a);
    if (a.command == "check") return cmd_check(a);
    if (a.command == "run") return cmd_run(a);
    throw InputError("unknown command '" + a.command + "'\n" + kUsage);
  } catch (...) {
    return trackdyn::app::report_current_exception();
  }
}
