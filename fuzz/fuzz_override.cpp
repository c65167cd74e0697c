// libFuzzer harness for the --set parser (core/src/case_override.cpp). Input: the first line is an
// override "KEY=VALUE", the rest a TOML document it is applied to (an empty table when the rest is
// not TOML). The tree is then written out as TOML, as read_case does with the resolved case.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "trackdyn/core/case_override.hpp"
#include "trackdyn/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t eol = input.find('\n');
  const std::string_view assignment = input.substr(0, eol);
  const std::string_view document = eol == std::string_view::npos ? "" : input.substr(eol + 1);
  toml::table root;
  try {
    root = toml::parse(document, std::string_view("fuzz.toml"));
  } catch (const toml::parse_error&) {
  }
  const std::size_t eq = assignment.find('=');
  if (eq != std::string_view::npos) (void)trackdyn::core::parse_override_value(assignment.substr(eq + 1));
  try {
    trackdyn::core::apply_override(root, assignment);
  } catch (const trackdyn::InputError&) {
  }
  std::ostringstream os;
  os << toml::toml_formatter(root);
  return 0;
}
