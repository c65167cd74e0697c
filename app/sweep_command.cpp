// `trackdyn sweep CASE [-o DIR] [--jobs N]` (SPEC §5): every case of [sweep], each as a child `trackdyn run`,
// then DIR/summary.h5 and DIR/summary.csv. Under `mpirun -n R` rank r runs the cases i with i % R == r, the ranks
// meet, and rank 0 writes the summary.
//
// MPI is initialised only when the process was started by an MPI launcher (OMPI_COMM_WORLD_SIZE, PMI_SIZE or
// PMIX_RANK in the environment), so the program outside mpirun never touches MPI.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#if defined(TRACKDYN_HAVE_MPI)
// The C interface only: Open MPI's and MPICH's mpi.h pull in the deprecated C++ bindings otherwise.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include "commands.hpp"
#include "exit_status.hpp"
#include "trackdyn/core/case_reader.hpp"
#include "trackdyn/core/error.hpp"
#include "trackdyn/core/sweep.hpp"
#include "trackdyn/core/sweep_runner.hpp"
#include "trackdyn/core/sweep_summary.hpp"

namespace trackdyn::app {
namespace {

using namespace trackdyn::core;

std::atomic<int> g_sweep_stop{0};
extern "C" void on_sweep_signal(int sig) { g_sweep_stop.store(sig); }

constexpr const char* kSweepUsage = "usage: trackdyn sweep CASE [-o DIR] [--jobs N]";

struct SweepArgs {
  std::string case_path, dir;
  int jobs = 0;  ///< 0 = the default
};

int parse_jobs(const std::string& text) {
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < 1 || n > 4096)
    throw InputError("--jobs: expected a whole number >= 1, got '" + text + "'");
  return static_cast<int>(n);
}

SweepArgs parse(int argc, char** argv) {
  SweepArgs a;
  for (int i = 0; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&](const char* flag) {
      if (i + 1 >= argc) throw InputError(std::string(flag) + ": expected a value\n" + kSweepUsage);
      return std::string(argv[++i]);
    };
    if (s == "-o" || s == "--output") a.dir = value("-o");
    else if (s == "--jobs" || s == "-j") a.jobs = parse_jobs(value("--jobs"));
    else if (s.rfind("--jobs=", 0) == 0) a.jobs = parse_jobs(s.substr(7));
    else if (!s.empty() && s[0] == '-') throw InputError("unknown option " + s + "\n" + kSweepUsage);
    else if (a.case_path.empty()) a.case_path = s;
    else throw InputError("unexpected argument " + s + "\n" + kSweepUsage);
  }
  if (a.case_path.empty()) throw InputError(std::string("no CASE file given\n") + kSweepUsage);
  if (a.dir.empty()) {
    std::string base = a.case_path;
    const auto slash = base.find_last_of('/');
    if (slash != std::string::npos) base = base.substr(slash + 1);
    if (base.size() > 5 && base.compare(base.size() - 5, 5, ".toml") == 0) base.resize(base.size() - 5);
    a.dir = base + "_sweep";
  }
  while (a.dir.size() > 1 && a.dir.back() == '/') a.dir.pop_back();
  return a;
}

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return *end == '\0' && n > 0 ? static_cast<int>(n) : fallback;
}

bool started_by_mpi_launcher() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

/// The MPI world while it exists: rank, size, and the collective steps of the sweep.
class World {
 public:
  World() {
    if (!started_by_mpi_launcher()) return;
#if defined(TRACKDYN_HAVE_MPI)
    int argc = 0;
    char** argv = nullptr;
    MPI_Init(&argc, &argv);
    active_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
    if (env_int("OMPI_COMM_WORLD_SIZE", 1) > 1 || env_int("PMI_SIZE", 1) > 1)
      throw InputError("trackdyn sweep: started by an MPI launcher with several ranks, but this build has no MPI "
                       "(configure with -DTRACKDYN_MPI=ON); every rank would run every case");
#endif
  }
  ~World() {
#if defined(TRACKDYN_HAVE_MPI)
    if (active_) MPI_Finalize();
#endif
  }
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Every rank's outcomes combined (each case belongs to one rank; the others hold kNotRun and -1).
  /// `stop_signal`: the signal that stopped any rank (0 none).
  void combine(std::vector<CaseOutcome>& outcomes, int& stop_signal) const {
#if defined(TRACKDYN_HAVE_MPI)
    if (!active_ || size_ == 1) return;
    // Per case: status, interrupting signal, file error (the other ranks hold 0 for it, so MPI_MAX picks the owner's).
    std::vector<int> ints;
    std::vector<double> wall;
    for (const CaseOutcome& o : outcomes) {
      ints.insert(ints.end(), {static_cast<int>(o.status), o.signal, o.file_error ? 1 : 0});
      wall.push_back(o.wall_time);
    }
    MPI_Allreduce(MPI_IN_PLACE, ints.data(), static_cast<int>(ints.size()), MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, wall.data(), static_cast<int>(wall.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &stop_signal, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      outcomes[i].status = static_cast<CaseStatus>(ints[3 * i]);
      outcomes[i].signal = ints[3 * i + 1];
      outcomes[i].file_error = ints[3 * i + 2] != 0;
      outcomes[i].wall_time = wall[i];
    }
#else
    (void)outcomes;
    (void)stop_signal;
#endif
  }

  /// Ends every rank after an error on one of them (the others may wait in a collective step).
  [[noreturn]] void abort(int code) const {
#if defined(TRACKDYN_HAVE_MPI)
    if (active_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
    std::exit(code);
  }

 private:
  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
};

int run(const SweepArgs& a, const World& world) {
  // Validates the case and every sweep value and variant once (read_case checks them all).
  const Case base = read_case(a.case_path);
  const std::vector<SweepCase> cases = expand_sweep(base.sweep);

  struct sigaction sa {};
  sa.sa_handler = on_sweep_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a signal cuts the poll's sleep short
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  SweepRunOptions o;
  o.case_path = a.case_path;
  o.dir = a.dir;
  o.rank = world.rank();
  o.ranks = world.size();
  const int local_ranks = std::max(1, env_int("OMPI_COMM_WORLD_LOCAL_SIZE", world.size()));
  o.jobs = a.jobs > 0 ? a.jobs : std::max(1, available_cpus() / local_ranks);
  o.stop = &g_sweep_stop;
  o.out = &std::cout;
  o.progress_line = world.size() == 1 && isatty(STDERR_FILENO) != 0;
  if (world.size() > 1) o.label = "rank " + std::to_string(world.rank()) + ": ";
  if (world.rank() == 0)
    std::cout << "Sweep of " << a.case_path << ": " << cases.size() << " cases into " << a.dir << "/ ("
              << world.size() << (world.size() == 1 ? " process, " : " ranks, ") << o.jobs
              << " jobs each)" << std::endl;

  std::vector<CaseOutcome> outcomes = run_sweep_cases(cases, o);
  int stop_signal = g_sweep_stop.load();
  world.combine(outcomes, stop_signal);

  // Rank 0 reads every complete case file; one it cannot read becomes "failed" there.
  std::optional<SummaryTable> table;
  if (world.rank() == 0) table = build_sweep_summary(a.dir, base.sweep, cases, outcomes);
  int failed = 0, partial = 0, not_run = 0, complete = 0, file_errors = 0, case_signal = 0;
  for (const CaseOutcome& out : outcomes) {
    if (out.file_error) ++file_errors;
    if (out.status == CaseStatus::kPartial && case_signal == 0) case_signal = out.signal;
    switch (out.status) {
      case CaseStatus::kComplete: ++complete; break;
      case CaseStatus::kFailed: ++failed; break;
      case CaseStatus::kPartial: ++partial; break;
      case CaseStatus::kNotRun: ++not_run; break;
    }
  }
  if (world.rank() == 0) {
    write_sweep_summary(a.dir, a.case_path, *table);
    std::cout << "Sweep: " << cases.size() << " cases: " << complete << " complete, " << failed << " failed, "
              << partial << " partial, " << not_run << " not run" << (stop_signal ? " (stopped by a signal)" : "")
              << "; wrote " << a.dir << "/summary.h5 and " << a.dir << "/summary.csv" << std::endl;
  }
  // README "Exit status": a signal to the sweep first (it is resumable), then file errors (the disk, not a case),
  // then any case that failed or was not run, then cases interrupted by a signal sent to them alone.
  if (stop_signal != 0) return exit_status_for_signal(stop_signal);
  if (file_errors > 0) return kExitFile;
  if (failed + not_run > 0) return kExitNumerical;
  if (partial > 0) return exit_status_for_signal(case_signal != 0 ? case_signal : SIGINT);
  return kExitSuccess;
}

}  // namespace

int cmd_sweep(int argc, char** argv) {
  const SweepArgs a = parse(argc, argv);
  const World world;
  if (world.size() == 1) return run(a, world);
  // Several ranks: an error on one must end all of them (the others wait in a collective step).
  try {
    return run(a, world);
  } catch (...) {
    world.abort(report_current_exception(" (rank " + std::to_string(world.rank()) + ")"));
  }
}

}  // namespace trackdyn::app
