#pragma once
// What one substructure or element stores at every sample of a run: its own datasets of the run file
// (docs/outputs.md). A part opens its series on the writer (Substructure::open_output, Element::open_output) and
// appends one row to each at every sample; the run's recorder (simulation.cpp) holds only what belongs to the run
// as a whole (time, probes) and calls every part's output in turn.
#include <Eigen/Core>
#include <memory>

namespace trackdyn::core {

struct Model;
struct Scenario;
struct Workspace;
class H5Writer;
using State = Eigen::VectorXd;

class PartOutput {
 public:
  virtual ~PartOutput() = default;
  /// Appends one sample at time t [s]: the state x, its rate dxdt, and the workspace's forces at (x, t).
  virtual void record(const Model& m, const Scenario& s, double t, const State& x, const State& dxdt,
                      const Workspace& ws) = 0;
};

using PartOutputPtr = std::unique_ptr<PartOutput>;

}  // namespace trackdyn::core
