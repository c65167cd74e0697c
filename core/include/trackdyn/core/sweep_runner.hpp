#pragma once
// Running the cases of a sweep as child processes (docs/cli.md `trackdyn sweep`): each case is
// `EXE run CASE -o DIR/NAME.h5.part --set K=V ...` with its stdout and stderr in DIR/NAME.log, so a sweep case is a
// single run by construction. A complete file whose case_hash matches the case is reused. Each child holds the
// case's lock (DIR/NAME.h5.lock) and gets SIGTERM when the sweep dies (PR_SET_PDEATHSIG). A child that exits
// 130/143 (or dies of SIGINT/SIGTERM) is interrupted (kPartial), not failed. Two cases with one case_hash are an
// InputError.
//
// POSIX only (fork, execv, waitpid). Call from a single-threaded process.
#include <atomic>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "trackdyn/core/sweep.hpp"

namespace trackdyn::core {

/// Per-case result; the numeric order lets ranks combine their outcomes with a maximum (a case belongs to one rank,
/// every other rank leaves it kNotRun).
enum class CaseStatus : int { kNotRun = 0, kComplete = 1, kPartial = 2, kFailed = 3 };

/// "not run", "complete", "partial", "failed".
const char* to_string(CaseStatus s);

struct CaseOutcome {
  CaseStatus status = CaseStatus::kNotRun;
  bool reused = false;     ///< complete from an earlier sweep
  double wall_time = -1;   ///< [s] elapsed time of the child process; < 0 unknown
  std::string message;     ///< why it failed (the last lines of its log)
  int signal = 0;          ///< kPartial: SIGINT or SIGTERM that interrupted it (it runs again on the next sweep)
  bool file_error = false; ///< kFailed by file I/O (the child exited 3, or its file could not be locked or renamed)
};

/// Root attribute the sweep adds to each case file it completes: the child's elapsed wall time [s], a double.
inline constexpr const char* kWallTimeAttribute = "sweep_wall_time";

struct SweepRunOptions {
  std::string case_path;                   ///< the case file as given (children get the same text)
  std::string dir;                         ///< output folder, created when missing
  int jobs = 1;                            ///< children at once, >= 1
  int rank = 0;                            ///< this process runs the cases with index % ranks == rank; 0 <= rank
  int ranks = 1;                           ///< > rank
  std::string executable = "/proc/self/exe";  ///< the trackdyn program the children run
  const std::atomic<int>* stop = nullptr;  ///< a signal number set by a handler: forward it, start nothing new
  std::ostream* out = nullptr;             ///< per-case lines and failure reports (nullptr: none)
  bool progress_line = false;              ///< one updating line on stderr instead of a line per case
  std::string label;                       ///< prefix of every printed line (e.g. "rank 1: "), may be empty
};

/// Number of processors this process may run on (sched_getaffinity), >= 1.
int available_cpus();

/// Path of a case's result file, DIR/NAME.h5 (and DIR/NAME.h5.part, DIR/NAME.log while it runs).
std::string case_file(const std::string& dir, const SweepCase& c);

/// Whether `file` is a complete run whose case_hash is `hash`, which a sweep reuses instead of running the case
/// again (`trackdyn sweep --list` reports it).
bool reusable_case_file(const std::string& file, const std::string& hash);

/// Runs this rank's share of `cases` (resume, children, renames, signals as described above). Returns one outcome
/// per case of `cases` (kNotRun for other ranks' cases and for those a stop left unstarted). Throws OutputError when
/// the folder cannot be created or written, InputError when two cases resolve to the same case.
std::vector<CaseOutcome> run_sweep_cases(const std::vector<SweepCase>& cases, const SweepRunOptions& options);

}  // namespace trackdyn::core
