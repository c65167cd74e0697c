// libFuzzer harness for the case reader (core/src/case_reader.cpp): TOML, includes, --set
// overrides, units and every range check, through read_case_string.
//
// Input: a bundle of files. The text up to the first line "#@file NAME" is the case, read as
// /fuzz/case.toml; each "#@file NAME" line starts an included file at NAME (absolute, or relative
// to /fuzz). Each line "#@set KEY=VALUE" (anywhere; a TOML comment) is an override. Included files
// come only from the bundle (IncludeReader): "/dev/zero", a folder or any path outside the bundle
// cannot be read, so no input reaches the disk through an include.
//
// Contract checked (case_reader.hpp): a case that reads gives a resolved TOML that reads back to
// the same resolved TOML.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "trackdyn/core/case_reader.hpp"

namespace {

constexpr std::string_view kFile = "#@file ";
constexpr std::string_view kSet = "#@set ";

struct Bundle {
  std::string main;
  std::map<std::string, std::string> files;
  std::vector<std::string> overrides;
};

Bundle split(std::string_view input) {
  Bundle b;
  std::string* current = &b.main;
  while (!input.empty()) {
    const std::size_t eol = input.find('\n');
    const std::string_view line = input.substr(0, eol);
    input = eol == std::string_view::npos ? std::string_view() : input.substr(eol + 1);
    if (line.substr(0, kFile.size()) == kFile) {
      const std::filesystem::path name(std::string(line.substr(kFile.size())));
      const std::string path = (std::filesystem::path("/fuzz") / name).lexically_normal().string();
      current = &b.files[path];
      current->clear();
      continue;
    }
    if (line.substr(0, kSet.size()) == kSet) b.overrides.emplace_back(line.substr(kSet.size()));
    current->append(line);
    if (eol != std::string_view::npos) current->push_back('\n');
  }
  return b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Bundle b = split(std::string_view(reinterpret_cast<const char*>(data), size));
  const trackdyn::core::IncludeReader from_bundle =
      [&b](const std::string& path) -> std::optional<std::string> {
    const auto it = b.files.find(path);
    if (it == b.files.end()) return std::nullopt;
    return it->second;
  };
  std::string resolved;
  try {
    resolved = trackdyn::core::read_case_string(b.main, "/fuzz/case.toml", b.overrides, from_bundle)
                   .resolved_source;
  } catch (const trackdyn::InputError&) {
    return 0;
  }
  try {
    const std::string again =
        trackdyn::core::read_case_string(resolved, "/fuzz/resolved.toml", {}, from_bundle)
            .resolved_source;
    if (again != resolved) {
      std::fprintf(stderr, "contract broken: the resolved case reads back differently\n%s\n---\n%s\n",
                   resolved.c_str(), again.c_str());
      std::abort();
    }
  } catch (const trackdyn::InputError& e) {
    std::fprintf(stderr, "contract broken: the resolved case does not read back: %s\n%s\n", e.what(),
                 resolved.c_str());
    std::abort();
  }
  return 0;
}
