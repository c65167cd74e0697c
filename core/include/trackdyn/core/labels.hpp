#pragma once
// What users see of numbered things (docs/model.md §2 "Numbering"): rails by name, everything else by a label
// from 1 (sleeper, bay, wheelset with 1 = leading, section in case order, mode). Arrays hold them at positions
// from 0: the label of position i is i + 1, and position 0 of a rail pair is the left rail, seen in the direction
// of travel.

namespace trackdyn::core {

/// The rails' names by position: [0] = "left", [1] = "right".
inline constexpr const char* kRailNames[2] = {"left", "right"};

/// The name of the rail at `position` (0 or 1).
inline const char* rail_name(int position) { return kRailNames[position == 0 ? 0 : 1]; }

}  // namespace trackdyn::core
