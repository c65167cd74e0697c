// The size estimate (estimate_size, checked against the machine before a model is built) against the sizes of
// the model actually built for the bundled case.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

#include "sim_support.hpp"

TEST_CASE("estimate_size: the bundled case's model sizes", "[unit]") {
  const char* src = std::getenv("TRACKDYN_SOURCE_DIR");
  REQUIRE(src != nullptr);
  const trackdyn::core::Case c = trackdyn::core::read_case(std::string(src) + "/cases/transition.toml");
  const trackdyn::core::BuiltModel built = trackdyn::core::build_model(c);
  const trackdyn::core::Model& m = built.model;
  const trackdyn::core::SizeEstimate& e = built.info.size;
  INFO("rail modes " << m.rail.size() << " (estimate " << e.rail_modes << "), sleeper modes "
                     << m.layout.n_sleeper() << " (" << e.sleeper_modes << "), state " << m.layout.size() << " ("
                     << e.state << "), mode table nodes " << m.rail.table->nodes());
  // modes::estimate_modes is within 2 modes of the exact count (test_beam_properties), per rail and per sleeper
  CHECK(std::abs(e.rail_modes - m.rail.size()) <= 2.0);
  CHECK(std::abs(e.sleeper_modes - m.layout.n_sleeper()) <= 2.0 * m.num_sleepers());
  CHECK(e.bed_points == m.n_bed_points);
  CHECK(e.nodes >= m.layout.n_nodes());
  // the state differs by the modes' estimate and the vehicle's coordinates (3 per body at most)
  CHECK(std::abs(e.state - m.layout.size()) <= 4.0 * 2 + 2.0 * 2 * m.num_sleepers() + 2.0 * 7 * 3);
  // the mode table's first grid: L k_max / 0.25 intervals, k_max of the highest retained mode (estimated at
  // max_frequency, so never below); the table may have been refined once or twice (x 2 each)
  const double est_nodes = e.mode_table_bytes / (e.rail_modes * 4.0 * sizeof(double));
  CHECK(est_nodes >= 0.9 * m.rail.table->nodes() / 4.0);
  CHECK(est_nodes <= 1.2 * m.rail.table->nodes());
  // samples: an upper bound (the auto start and end are taken at end_clearance from the rail ends)
  const double duration = (built.info.end - built.info.start) / c.simulation.speed;
  CHECK(e.samples >= duration * c.simulation.output_rate);
  CHECK(e.samples <= 2.0 * duration * c.simulation.output_rate);
  CHECK(e.memory_bytes() > e.jacobian_bytes);
}
