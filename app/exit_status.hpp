#pragma once
// The exit status of every trackdyn command (README "Exit status"), and the one mapping from an exception to it,
// used by main() and by the sweep's MPI ranks.
//   0 success, 1 bad input, 2 numerical failure, 3 file I/O, 4 internal error (out of memory, any unexpected
//   exception), 128 + N stopped by signal N: 130 SIGINT, 143 SIGTERM (the shell's convention; the output file is
//   still written, closed and marked status = partial).
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "trackdyn/core/error.hpp"

namespace trackdyn::app {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitInput = 1;
inline constexpr int kExitNumerical = 2;
inline constexpr int kExitFile = 3;
inline constexpr int kExitInternal = 4;

/// 128 + sig, what a shell reports for a process ended by `sig` (130 for SIGINT, 143 for SIGTERM).
inline int exit_status_for_signal(int sig) { return 128 + sig; }

/// Call inside a catch block: prints the exception being handled to stderr ("trackdyn: <kind><where>: ...") and
/// returns its exit status. `where` is e.g. " (rank 2)", or empty.
inline int report_current_exception(const std::string& where = "") {
  try {
    throw;
  } catch (const InputError& e) {
    std::cerr << "trackdyn: input error" << where << ":\n" << e.what() << "\n";
    return kExitInput;
  } catch (const NumericalError& e) {
    std::cerr << "trackdyn: numerical failure" << where << ": " << e.what() << "\n";
    return kExitNumerical;
  } catch (const OutputError& e) {
    std::cerr << "trackdyn: file error" << where << ": " << e.what() << "\n";
    return kExitFile;
  } catch (const std::bad_alloc&) {
    std::cerr << "trackdyn: internal error" << where << ": out of memory (std::bad_alloc)\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "trackdyn: internal error" << where << ": " << e.what() << "\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << "trackdyn: internal error" << where << ": unknown exception\n";
    return kExitInternal;
  }
}

}  // namespace trackdyn::app
