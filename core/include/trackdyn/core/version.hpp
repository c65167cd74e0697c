#pragma once
// The program's version and the git commit it was built from (written into every HDF5 file).
namespace trackdyn {
const char* version();   ///< e.g. "0.1.0"
const char* git_hash();  ///< `git describe --always --dirty` at build time (core/git_version.cmake), "unknown" outside git
const char* version_line();  ///< "0.1.0 (hash)": the HDF5 files' trackdyn_version, and what the hashes cover
}  // namespace trackdyn
