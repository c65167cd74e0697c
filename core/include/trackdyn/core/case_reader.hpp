#pragma once
// Reading a case file (docs/case-format.md): includes, --set overrides, units, defaults and every range
// check, with all problems reported together as one trackdyn::InputError ("file:line:column: key:
// message").
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trackdyn/core/case.hpp"
#include "trackdyn/core/error.hpp"

namespace trackdyn::core {

/// Reads `path`, merges its includes (paths relative to the including file; the including file
/// wins), applies the overrides ("KEY=VALUE", docs/case-format.md) and converts. Throws InputError with every
/// problem found.
Case read_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// Supplies the text of an included file, given its normalised path; nullopt when it cannot be
/// read ("cannot read the included file"). An empty function reads the disk.
using IncludeReader = std::function<std::optional<std::string>(const std::string& path)>;

/// As read_case, from text; `name` labels messages and relative paths resolve against its folder
/// (or the current folder when it has none). Includes come from `read_include` (the fuzzers keep
/// them in memory so that no input can make the reader open a file).
Case read_case_string(std::string_view toml, std::string name = "<string>",
                      const std::vector<std::string>& overrides = {},
                      const IncludeReader& read_include = {});

/// The resolved case as TOML (Case::resolved_source): reading it back gives the same Case.
std::string resolved_toml(const Case& c);

}  // namespace trackdyn::core
