#pragma once
// Case -> Model: resolves the rail profile, computes the modes, places sleepers, bed points, voids, the vehicle
// and the contact, and reports every problem the case reader could not see without the model.
#include <string>
#include <vector>

#include "trackdyn/core/case.hpp"
#include "trackdyn/core/model.hpp"
#include "trackdyn/core/scenario.hpp"

namespace trackdyn::core {

/// Sizes of a case's model and run, estimated from the case alone (no mode is computed, nothing large allocated),
/// so that an input that cannot fit is refused before it is built. Counts are doubles: a typo may exceed any int.
struct SizeEstimate {
  double rail_modes = 0;       ///< per rail, rigid modes included (modes::estimate_modes)
  double sleeper_modes = 0;    ///< of all sleepers together
  double bed_points = 0;       ///< of all sleepers together
  double nodes = 0;            ///< support-node states (bed points over under-sleeper pads)
  double state = 0;            ///< values in the state vector
  double static_unknowns = 0;  ///< n of the static solver's dense n x n Jacobian
  double steps = 0;            ///< rk4 steps (dynamic; the initial step for adaptive ones) or load positions
  double samples = 0;          ///< output samples
  double mode_table_bytes = 0; ///< the rail's tabulated modes (first grid; a refinement doubles it)
  double jacobian_bytes = 0;   ///< static solver: Jacobian and its LU factors
  double model_bytes = 0;      ///< mode shapes at seats, wheels and bed points, state, workspace, integrator
  double buffer_bytes = 0;     ///< series kept in memory for the summary (contact forces of every sample)
  double output_bytes = 0;     ///< the run's HDF5 file, uncompressed
  double memory_bytes() const { return mode_table_bytes + jacobian_bytes + model_bytes + buffer_bytes; }
};
/// Hard limits (SPEC "Limits"; each also bounded by the memory check below).
constexpr double kMaxSteps = 1e9;    ///< rk4 steps of one run: about a day at 100 us per step
constexpr double kMaxSamples = 1e8;  ///< output samples of one run: 10 kHz over 2.8 h of simulated time
/// Estimates the sizes of a case (see SizeEstimate).
SizeEstimate estimate_size(const Case& c);
/// Memory this process may take now [bytes]: MemAvailable of /proc/meminfo, else the physical memory
/// (sysconf), and at most what an address-space limit (ulimit -v) leaves; infinity when nothing is known.
double available_memory();
/// Free space for a file written at `path` [bytes]: statvfs of its folder, and at most the file-size limit
/// (ulimit -f); infinity when neither is known.
double free_disk(const std::string& path);
/// OutputError (exit 3) when the run file of `est` cannot fit the free space at `path`.
void check_output_fits(const SizeEstimate& est, const std::string& path);

/// What the builder resolved, for `check`, the HDF5 attributes and the summary.
struct ModelInfo {
  modes::BeamSection rail_section;
  modes::BeamTheory rail_theory = modes::BeamTheory::kTimoshenko;
  double rail_length = 0;          ///< [m]
  double rail_head_radius = 0;     ///< [m]
  double pinned_pinned_hz = 0;     ///< at damping.reference_spacing [Hz]
  double start = 0, end = 0;       ///< first wheelset's x at t = 0 and at the end [m]
  /// Summary window [m] (SPEC §3: "auto" = [start + 3 m, end]); a wheelset's extremes count while it is inside.
  double window_start = 0, window_end = 0;
  /// Per wheelset: whether it is inside the window at some point of the run (else its extremes are missing).
  std::vector<bool> enters_window;
  std::vector<double> sleeper_x;   ///< [m]
  std::vector<double> gap_weightless;  ///< per sleeper: the void's clearance in the weightless state [m]
  std::vector<double> gap_self_weight; ///< per sleeper: in the self-weight state [m]
  Eigen::MatrixXd probe_w;         ///< rail modes at each probe (n x np)
  std::vector<int> probe_rail;
  SizeEstimate size;               ///< checked against the machine before the model was built
};

struct BuiltModel {
  Model model;
  ModelInfo info;
  Scenario scenario;  ///< the case's run: speed (0 in a static analysis), start, gravity
};

/// The same model without its vehicle: the track under its own weight (state layout without vehicle blocks).
Model track_alone(const Model& m);

/// Builds the model and the scenario of a case. Throws InputError with every problem (file-less keys) it finds.
BuiltModel build_model(const Case& c);

}  // namespace trackdyn::core
