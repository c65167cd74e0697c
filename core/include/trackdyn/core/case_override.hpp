#pragma once
// Overrides on a case's TOML tree (docs/case-format.md): used by read_case for --set and by the sweep engine.
#include <toml++/toml.h>

#include <string>
#include <string_view>

namespace trackdyn::core {

/// Source path given to nodes created by an override; problems on them are reported without a file
/// position.
inline constexpr std::string_view kOverrideSource = "<override>";

/// Sets `key` (dotted path) to `value` in `root`. `section.NAME.rest` addresses the [[section]]
/// whose name is NAME, `section.*.rest` every section. `value` is parsed as a TOML value ("\"300
/// km/h\"", "10", "{ ratio = 0.01 }"); text that is not a TOML value is taken as a string (so --set
/// simulation.speed=300 km/h works). The value "none" deletes the node; missing tables on the way
/// are created. Throws InputError naming the key when the path matches nothing (no section of that
/// name, deleting what is absent) or runs through a value that is not a table.
void apply_override(toml::table& root, std::string_view key, std::string_view value);

/// Splits "KEY=VALUE" at the first '=' and applies it; InputError when there is no '=' or the key
/// is empty.
void apply_override(toml::table& root, std::string_view assignment);

/// Parses override value text as apply_override does (a TOML value, else a string), sourced at
/// kOverrideSource.
toml::table parse_override_value(std::string_view value);

}  // namespace trackdyn::core
