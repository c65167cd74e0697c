#pragma once
// What users see of numbered things (docs/model.md §2 "Numbering"): rails by name, everything else by a label
// from 1 (sleeper, bay, wheelset with 1 = leading, section in case order, mode). Arrays hold them at positions
// from 0: the label of position i is i + 1, and position 0 of a rail pair is the left rail, seen in the direction
// of travel.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace trackdyn::core {

/// The rails' names by position: [0] = "left", [1] = "right".
inline constexpr const char* kRailNames[2] = {"left", "right"};

/// The name of the rail at `position` (0 or 1).
inline const char* rail_name(int position) { return kRailNames[position == 0 ? 0 : 1]; }

/// The rails' names in position order (the HDF5 coordinate `rail`).
inline std::vector<std::string> rail_names() { return {kRailNames[0], kRailNames[1]}; }

/// The labels 1..n of n numbered things, position i holding label i + 1 (the HDF5 label coordinates).
inline std::vector<std::int64_t> labels_from_one(std::size_t n) {
  std::vector<std::int64_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::int64_t>(i) + 1;
  return v;
}

}  // namespace trackdyn::core
