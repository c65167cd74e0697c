#pragma once
// What one substructure or element stores at every sample of a run: its own datasets of the run file
// (docs/outputs.md). A part opens its series on the writer (Substructure::open_output, Element::open_output) and
// appends one row to each at every sample; the run's recorder (simulation.cpp) holds only what belongs to the run
// as a whole (time, probes) and calls every part's output in turn.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "trackdyn/core/h5_writer.hpp"

namespace trackdyn::core {

struct Model;
struct Scenario;
struct Workspace;
using State = Eigen::VectorXd;

class PartOutput {
 public:
  virtual ~PartOutput() = default;
  /// Appends one sample at time t [s]: the state x, its rate dxdt, and the workspace's forces at (x, t).
  virtual void record(const Model& m, const Scenario& s, double t, const State& x, const State& dxdt,
                      const Workspace& ws) = 0;
};

using PartOutputPtr = std::unique_ptr<PartOutput>;

/// The output of one workspace buffer stored as it is at every sample (the pads', contacts' and bed forces): a
/// series `path` of the given sample shape, units and dimension names, one row of ws.*field per sample.
class WorkspaceSeries final : public PartOutput {
 public:
  WorkspaceSeries(H5Writer& h5, const std::string& path, const std::vector<hsize_t>& shape, const std::string& units,
                  const Dims& dims, Eigen::VectorXd Workspace::*field)
      : h5_(h5), series_(h5.create_series(path, shape, units, dims)), field_(field) {}
  void record(const Model& m, const Scenario& s, double t, const State& x, const State& dxdt,
              const Workspace& ws) override;

 private:
  H5Writer& h5_;
  int series_;
  Eigen::VectorXd Workspace::*field_;
};

}  // namespace trackdyn::core
