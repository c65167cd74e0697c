// Tests of trackdyn::core::H5Writer and the reader helpers. The expected values are generated independently of
// the writer (closed-form functions of the indices); the storage layout is checked through the HDF5 C API
// directly, not through the code under test.
#include "trackdyn/core/h5_writer.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>  // H5DS
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "approx.hpp"
#include "trackdyn/core/error.hpp"

// Counts every C++ allocation of this program, to prove that append() does not allocate (the shared counter,
// which also keeps AddressSanitizer builds free of false alloc-dealloc reports).
#include "allocation_counter.hpp"
using trackdyn::test::g_allocations;

namespace {

namespace fs = std::filesystem;
using trackdyn::OutputError;
using trackdyn::core::H5Writer;
using trackdyn::core::read_dataset;
using trackdyn::core::read_numeric_attribute;
using trackdyn::core::read_string_attribute;
using trackdyn::core::read_strings;

/// Shuffle + deflate are lossless and the values are stored as IEEE binary64, so the round trip is exact.
constexpr double kLossless = 0.0;

/// A fresh file name in the temporary folder, removed when the test ends.
class TempFile {
 public:
  explicit TempFile(const std::string& stem) {
    path_ = (fs::temp_directory_path() /
             ("trackdyn_h5_" + stem + "_" + std::to_string(::getpid()) + ".h5"))
                .string();
    fs::remove(path_);
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Value of row k, element i of a test series: distinct for every (k, i) and not exactly representable in few
/// bits, so a wrong row, a wrong element or a lossy store shows.
double sample_value(std::size_t k, std::size_t i) {
  return static_cast<double>(k) * 1000.0 + static_cast<double>(i) + std::sin(0.1 * static_cast<double>(k + i));
}

std::size_t product(const std::vector<hsize_t>& shape) {
  std::size_t n = 1;
  for (hsize_t d : shape) n *= static_cast<std::size_t>(d);
  return n;
}

/// Appends rows 0..n-1 of sample_value to `series`.
void append_rows(H5Writer& w, int series, std::size_t sample_size, std::size_t first, std::size_t n) {
  std::vector<double> row(sample_size);
  for (std::size_t k = first; k < first + n; ++k) {
    for (std::size_t i = 0; i < sample_size; ++i) row[i] = sample_value(k, i);
    w.append(series, row.data());
  }
}

/// Checks that `values` (shape {n, sample...}) hold rows 0..n-1 of sample_value.
void check_rows(const std::vector<double>& values, std::size_t n, std::size_t sample_size) {
  REQUIRE(values.size() == n * sample_size);
  std::size_t mismatches = 0;
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < sample_size; ++i) {
      if (std::abs(values[k * sample_size + i] - sample_value(k, i)) > kLossless) ++mismatches;
    }
  }
  CHECK(mismatches == 0);
}

/// Reads all of stderr written while `body` runs (HDF5 prints its error stack there unless switched off).
template <typename Body>
std::string capture_stderr(Body body) {
  std::fflush(stderr);
  const std::string log = (fs::temp_directory_path() / ("trackdyn_h5_stderr_" + std::to_string(::getpid()))).string();
  const int saved = ::dup(2);
  std::FILE* sink = std::fopen(log.c_str(), "w");
  ::dup2(::fileno(sink), 2);
  body();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::fclose(sink);
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(log);
  return text;
}

}  // namespace

TEST_CASE("fixed datasets, strings and attributes round-trip", "[unit]") {
  TempFile file("fixed");
  const std::vector<double> matrix{1.5, -2.25, 3.0, 4e-300, 5e300, -0.0};  // 3×2, extreme magnitudes included
  const std::vector<double> cube{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};  // 2×2×2
  const std::vector<std::int64_t> indices{1, 40, 1234567890123LL};
  const std::string long_text(200000, 'x');  // above the 64 KiB object-header limit of fixed-size attributes
  {
    H5Writer w(file.path());
    w.write("/contact/static_force", matrix, {3, 2}, "N");
    w.write("/sleeper/cube", cube.data(), {2, 2, 2}, "m");
    w.write("/summary/max_speed", 83.3, "m/s");
    w.write("/sleeper/x", std::vector<double>{0.3, 0.9, 1.5}, "m");
    w.write("/summary/sleeper_of_max", indices.data(), {3}, "1");
    w.write("/empty", std::vector<double>{}, {0, 2}, "N");
    w.write_strings("/vehicle/dof_names", {"carbody.bounce", "bogie0.pitch", "ws0.roll \xc2\xb5"});
    w.write_string("/case/source", long_text, "TOML");
    w.set_attribute("/", "schema_version", 1);
    w.set_attribute("/", "trackdyn_version", "0.1.0");
    w.set_attribute("/", "status", std::string("partial"));
    w.set_attribute("/", "status", "complete");  // replaces
    w.set_attribute("/", "output_rate", 1e4);
    w.set_attribute("/", "window", std::vector<double>{3.0, 42.5});
    w.set_attribute("/", "rails", std::vector<std::string>{"left", "right"});
    w.set_attribute("/case", "resolved", long_text);
    w.set_attribute("/new/group", "note", "created on demand");
    w.set_attribute("/contact/static_force", "index_base", std::size_t{0});
    w.close();
    w.close();  // a second close does nothing
  }
  std::vector<hsize_t> shape;
  CHECK(read_dataset(file.path(), "/contact/static_force", &shape) == matrix);
  CHECK(shape == std::vector<hsize_t>{3, 2});
  CHECK(read_dataset(file.path(), "/sleeper/cube", &shape) == cube);
  CHECK(shape == std::vector<hsize_t>{2, 2, 2});
  CHECK(read_dataset(file.path(), "/summary/max_speed", &shape) == std::vector<double>{83.3});
  CHECK(shape.empty());  // scalar
  CHECK(read_dataset(file.path(), "/summary/sleeper_of_max") == std::vector<double>{1.0, 40.0, 1234567890123.0});
  CHECK(read_dataset(file.path(), "/empty", &shape).empty());
  CHECK(shape == std::vector<hsize_t>{0, 2});
  CHECK(read_strings(file.path(), "/vehicle/dof_names") ==
        std::vector<std::string>{"carbody.bounce", "bogie0.pitch", "ws0.roll \xc2\xb5"});
  CHECK(read_strings(file.path(), "/case/source") == std::vector<std::string>{long_text});

  CHECK(read_string_attribute(file.path(), "/contact/static_force", "units") == "N");
  CHECK(read_string_attribute(file.path(), "/sleeper/cube", "units") == "m");
  CHECK(read_string_attribute(file.path(), "/summary/max_speed", "units") == "m/s");
  CHECK(read_string_attribute(file.path(), "/summary/sleeper_of_max", "units") == "1");
  CHECK(read_string_attribute(file.path(), "/vehicle/dof_names", "units").empty());
  CHECK(read_string_attribute(file.path(), "/case/source", "units") == "TOML");
  CHECK(read_string_attribute(file.path(), "/", "status") == "complete");
  CHECK(read_string_attribute(file.path(), "/", "trackdyn_version") == "0.1.0");
  CHECK(read_string_attribute(file.path(), "/case", "resolved") == long_text);
  CHECK(read_string_attribute(file.path(), "/new/group", "note") == "created on demand");
  CHECK(read_numeric_attribute(file.path(), "/", "schema_version") == std::vector<double>{1.0});
  CHECK(read_numeric_attribute(file.path(), "/", "output_rate") == std::vector<double>{1e4});
  CHECK(read_numeric_attribute(file.path(), "/", "window") == std::vector<double>{3.0, 42.5});
  CHECK(read_numeric_attribute(file.path(), "/contact/static_force", "index_base") == std::vector<double>{0.0});
  CHECK(trackdyn::core::h5_object_exists(file.path(), "/new/group"));
  CHECK_FALSE(trackdyn::core::h5_object_exists(file.path(), "/no/such/thing"));

  // Integer attributes are stored as 64-bit integers, checked through the C API.
  const hid_t f = H5Fopen(file.path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t a = H5Aopen_by_name(f, "/", "schema_version", H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  CHECK(H5Tget_class(t) == H5T_INTEGER);
  CHECK(H5Tget_size(t) == 8);
  H5Tclose(t);
  H5Aclose(a);
  H5Fclose(f);
}

TEST_CASE("time series of several shapes with partial last blocks", "[unit]") {
  TempFile file("series");
  struct Case {
    std::string path;
    std::vector<hsize_t> sample_shape;
    std::string units;
    std::size_t rows = 0;
    int id = -1;
  };
  // Row counts chosen so that none is a multiple of its block (block rows = 64 KiB / row bytes): 8192, 2048, 40,
  // 1 for the four shapes, and one series with fewer rows than a block.
  std::vector<Case> cases{{"/time", {}, "s", 2 * 8192 + 37},
                          {"/contact/force", {2, 2}, "N", 3 * 2048 + 1},
                          {"/sleeper/displacement", {100, 2}, "m", 5 * 40 + 39},
                          {"/big/row", {9000}, "Pa", 3},
                          {"/probes/p1/displacement", {}, "m", 17}};
  {
    H5Writer w(file.path());
    for (auto& c : cases) c.id = w.create_series(c.path, c.sample_shape, c.units);
    CHECK(w.series_block_rows(cases[0].id) == 8192);
    CHECK(w.series_block_rows(cases[1].id) == 2048);
    CHECK(w.series_block_rows(cases[2].id) == 40);
    CHECK(w.series_block_rows(cases[3].id) == 1);
    // Interleaved appends, as the integrator's output does.
    std::size_t max_rows = 0;
    for (const auto& c : cases) max_rows = std::max(max_rows, c.rows);
    for (std::size_t k = 0; k < max_rows; ++k) {
      for (const auto& c : cases) {
        if (k < c.rows) append_rows(w, c.id, product(c.sample_shape), k, 1);
      }
    }
    for (const auto& c : cases) CHECK(w.series_rows(c.id) == c.rows);
  }  // the destructor flushes and closes
  for (const auto& c : cases) {
    INFO(c.path);
    std::vector<hsize_t> shape;
    const auto values = read_dataset(file.path(), c.path, &shape);
    std::vector<hsize_t> expected_shape{c.rows};
    expected_shape.insert(expected_shape.end(), c.sample_shape.begin(), c.sample_shape.end());
    CHECK(shape == expected_shape);
    check_rows(values, c.rows, product(c.sample_shape));
    CHECK(read_string_attribute(file.path(), c.path, "units") == c.units);
  }
}

TEST_CASE("series are chunked (about 64 KiB), extendible, shuffled and deflated", "[unit]") {
  TempFile file("layout");
  constexpr std::size_t kRows = 20000;
  {
    H5Writer w(file.path());
    const int force = w.create_series("/contact/force", {2, 2}, "N");
    // A smooth signal, like a contact force: shuffle + deflate should compress it well.
    std::vector<double> row(4);
    for (std::size_t k = 0; k < kRows; ++k) {
      for (std::size_t i = 0; i < 4; ++i) row[i] = 1e5 + 1e4 * std::sin(1e-3 * static_cast<double>(k) + i);
      w.append(force, row.data());
    }
    w.write("/sleeper/x", std::vector<double>{0.3, 0.9}, "m");
  }
  const hid_t f = H5Fopen(file.path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hid_t d = H5Dopen2(f, "/contact/force", H5P_DEFAULT);
  const hid_t dcpl = H5Dget_create_plist(d);
  CHECK(H5Pget_layout(dcpl) == H5D_CHUNKED);
  hsize_t chunk[3] = {0, 0, 0};
  REQUIRE(H5Pget_chunk(dcpl, 3, chunk) == 3);
  CHECK(chunk[1] == 2);
  CHECK(chunk[2] == 2);
  const double chunk_bytes = static_cast<double>(chunk[0] * chunk[1] * chunk[2] * sizeof(double));
  CHECK(chunk_bytes <= 64.0 * 1024.0);
  CHECK(chunk_bytes > 32.0 * 1024.0);  // "about 64 KiB": within a factor of two

  bool shuffle = false;
  bool deflate = false;
  unsigned level = 0;
  const int nfilters = H5Pget_nfilters(dcpl);
  for (int i = 0; i < nfilters; ++i) {
    unsigned flags = 0;
    std::size_t nvalues = 1;
    unsigned values[1] = {0};
    char name[64];
    const H5Z_filter_t id = H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &nvalues, values, sizeof name,
                                           name, nullptr);
    if (id == H5Z_FILTER_SHUFFLE) {
      shuffle = true;
      CHECK_FALSE(deflate);  // shuffle must come before deflate in the pipeline
    }
    if (id == H5Z_FILTER_DEFLATE) {
      deflate = true;
      level = values[0];
    }
  }
  CHECK(shuffle);
  CHECK(deflate);
  CHECK(level == 1);  // h5_writer.cpp kDeflateLevel: level 1 since the one-eighth car spent half its run in zlib

  const hid_t space = H5Dget_space(d);
  hsize_t dims[3];
  hsize_t max_dims[3];
  H5Sget_simple_extent_dims(space, dims, max_dims);
  CHECK(dims[0] == kRows);
  CHECK(max_dims[0] == H5S_UNLIMITED);
  CHECK(max_dims[1] == 2);
  const double raw_bytes = static_cast<double>(kRows * 4 * sizeof(double));
  const double stored_bytes = static_cast<double>(H5Dget_storage_size(d));
  INFO("compression ratio " << raw_bytes / stored_bytes);
  CHECK(stored_bytes < 0.8 * raw_bytes);  // compression is really applied (a smooth signal shrinks)

  H5Sclose(space);
  H5Pclose(dcpl);
  H5Dclose(d);
  // Fixed datasets stay contiguous.
  const hid_t x = H5Dopen2(f, "/sleeper/x", H5P_DEFAULT);
  const hid_t xcpl = H5Dget_create_plist(x);
  CHECK(H5Pget_layout(xcpl) == H5D_CONTIGUOUS);
  H5Pclose(xcpl);
  H5Dclose(x);
  H5Fclose(f);
}

TEST_CASE("append does not allocate", "[unit]") {
  TempFile file("alloc");
  H5Writer w(file.path());
  const int force = w.create_series("/contact/force", {2, 2}, "N");
  const int time = w.create_series("/time", {}, "s");
  double row[4] = {1.0, 2.0, 3.0, 4.0};
  double t = 0.0;
  w.append(force, row);
  w.append(time, &t);
  // Five blocks of /contact/force: includes the block writes to the file.
  const long before = g_allocations.load();
  for (int k = 0; k < 5 * 2048; ++k) {
    row[0] = k;
    t = k * 1e-4;
    w.append(force, row);
    w.append(time, &t);
  }
  const long allocations = g_allocations.load() - before;
  CHECK(allocations == 0);
  w.close();
  CHECK(read_dataset(file.path(), "/time").size() == 5 * 2048 + 1);
}

// A flush leaves a consistent file while nothing writes after it. A process killed during a write may still leave an
// unreadable file (HDF5 1.10 without SWMR has no crash consistency): runs write OUT.part (docs/outputs.md).
TEST_CASE("a flushed file, copied before the next write, reads back with its rows and attributes", "[unit]") {
  TempFile file("partial");
  TempFile copy("partial_copy");
  constexpr std::size_t kFirst = 2048 + 300;  // more than a block of /contact/force, a partial block of /time
  H5Writer w(file.path());
  w.set_attribute("/", "status", "partial");
  const int time = w.create_series("/time", {}, "s");
  const int force = w.create_series("/contact/force", {2, 2}, "N");
  append_rows(w, time, 1, 0, kFirst);
  append_rows(w, force, 4, 0, kFirst);
  w.flush();

  // The bytes on disk now, as a killed process would leave them, opened as a separate file.
  fs::copy_file(file.path(), copy.path(), fs::copy_options::overwrite_existing);
  check_rows(read_dataset(copy.path(), "/time"), kFirst, 1);
  std::vector<hsize_t> shape;
  check_rows(read_dataset(copy.path(), "/contact/force", &shape), kFirst, 4);
  CHECK(shape == std::vector<hsize_t>{kFirst, 2, 2});
  CHECK(read_string_attribute(copy.path(), "/", "status") == "partial");
  CHECK(read_string_attribute(copy.path(), "/contact/force", "units") == "N");

  // A second handle on the file still open for writing.
  check_rows(read_dataset(file.path(), "/contact/force"), kFirst, 4);

  // Writing goes on after the flush, continuing the partial block.
  append_rows(w, time, 1, kFirst, 5000);
  append_rows(w, force, 4, kFirst, 5000);
  w.set_attribute("/", "status", "complete");
  w.close();
  check_rows(read_dataset(file.path(), "/time"), kFirst + 5000, 1);
  check_rows(read_dataset(file.path(), "/contact/force"), kFirst + 5000, 4);
  CHECK(read_string_attribute(file.path(), "/", "status") == "complete");
}

TEST_CASE("HDF5 failures become OutputError with context, and HDF5 prints nothing", "[unit]") {
  TempFile file("errors");
  const std::string unwritable = "/nonexistent_trackdyn_dir/sub/out.h5";
  std::string printed = capture_stderr([&] {
    try {
      H5Writer w(unwritable);
      FAIL("no exception for an unwritable path");
    } catch (const OutputError& e) {
      const std::string message = e.what();
      CHECK(message.find(unwritable) != std::string::npos);
      CHECK(message.find("create file") != std::string::npos);
    }

    H5Writer w(file.path());
    w.write("/a/b", std::vector<double>{1.0}, "m");
    try {
      w.write("/a/b", std::vector<double>{2.0}, "m");  // already exists
      FAIL("no exception for a duplicate dataset");
    } catch (const OutputError& e) {
      const std::string message = e.what();
      CHECK(message.find("/a/b") != std::string::npos);
      CHECK(message.find(file.path()) != std::string::npos);
      CHECK(message.find("create dataset") != std::string::npos);
    }
    CHECK_THROWS_AS(w.write("/a/c", std::vector<double>{1.0, 2.0}, {3}, "m"), OutputError);  // size mismatch
    CHECK_THROWS_AS(w.create_series("/s", {0, 2}, "m"), OutputError);
    CHECK_THROWS_AS(w.append(7, nullptr), OutputError);
    w.close();
    CHECK_THROWS_AS(w.write("/c", 1.0, "m"), OutputError);  // closed

    try {
      read_dataset(file.path(), "/no/such");
      FAIL("no exception for a missing dataset");
    } catch (const OutputError& e) {
      const std::string message = e.what();
      CHECK(message.find("/no/such") != std::string::npos);
      CHECK(message.find(file.path()) != std::string::npos);
    }
    CHECK_THROWS_AS(read_dataset("/nonexistent_trackdyn_dir/x.h5", "/time"), OutputError);
    CHECK_THROWS_AS(read_string_attribute(file.path(), "/a/b", "nope"), OutputError);
    CHECK_THROWS_AS(read_numeric_attribute(file.path(), "/a/b", "units"), OutputError);  // a string
  });
  INFO(printed);
  CHECK(printed.empty());
}

TEST_CASE("a numeric attribute added to a closed file, and replaced", "[unit]") {
  TempFile file("attribute");
  {
    H5Writer w(file.path());
    w.set_attribute("/", "status", "complete");
    w.close();
  }
  trackdyn::core::write_numeric_attribute(file.path(), "/", "sweep_wall_time", 12.5);
  CHECK(read_numeric_attribute(file.path(), "/", "sweep_wall_time") == std::vector<double>{12.5});
  trackdyn::core::write_numeric_attribute(file.path(), "/", "sweep_wall_time", -3.25);  // replaces, not appends
  CHECK(read_numeric_attribute(file.path(), "/", "sweep_wall_time") == std::vector<double>{-3.25});
  CHECK(read_string_attribute(file.path(), "/", "status") == "complete");  // the rest of the file is kept
  CHECK_THROWS_AS(trackdyn::core::write_numeric_attribute(file.path() + ".missing", "/", "x", 1.0), OutputError);
}

// Dimension scales (issue 20): each group gets its own coordinate variables, attached to the axes of its datasets,
// checked through the HDF5 high-level C API (H5DS), not through the writer.
TEST_CASE("coordinates are dimension scales of each group, attached to every axis", "[unit]") {
  TempFile file("dims");
  {
    H5Writer w(file.path());
    w.define_record("time", "s", "sample times");
    w.define_coordinate("sleeper", std::vector<std::int64_t>{1, 2, 3}, "sleeper label");
    w.define_auxiliary("sleeper", "x", {0.3, 0.9, 1.5}, "m", "sleeper position");
    w.define_coordinate("rail", std::vector<std::string>{"left", "right"}, "rail");
    const int f = w.create_series("/a/f", {3, 2}, "N", {"sleeper", "rail"});
    const int g = w.create_series("/b/g", {}, "m");
    w.write("/c/fixed", std::vector<double>{1, 2, 3}, "m", {"sleeper"});
    for (int k = 0; k < 4; ++k) {
      w.append_record(0.5 * k);
      std::vector<double> row(6, k);
      w.append(f, row.data());
      const double v = 10.0 + k;
      w.append(g, &v);
    }
    // a group's record coordinate is made before the first sample, or not at all
    CHECK_THROWS_AS(w.create_series("/late/h", {}, "m"), OutputError);
    w.close();
  }
  CHECK(read_dataset(file.path(), "/a/time") == std::vector<double>{0, 0.5, 1.0, 1.5});
  CHECK(read_dataset(file.path(), "/b/time") == std::vector<double>{0, 0.5, 1.0, 1.5});
  CHECK(read_dataset(file.path(), "/a/sleeper") == std::vector<double>{1, 2, 3});
  CHECK(read_dataset(file.path(), "/c/sleeper") == std::vector<double>{1, 2, 3});
  CHECK(read_dataset(file.path(), "/a/x") == std::vector<double>{0.3, 0.9, 1.5});
  CHECK(read_strings(file.path(), "/a/rail") == std::vector<std::string>{"left", "right"});
  CHECK(read_string_attribute(file.path(), "/a/f", "coordinates") == "x");
  CHECK(read_string_attribute(file.path(), "/a/x", "units") == "m");
  CHECK_FALSE(trackdyn::core::h5_object_exists(file.path(), "/c/time"));  // no series in /c
  CHECK_FALSE(trackdyn::core::h5_object_exists(file.path(), "/b/sleeper"));

  const hid_t h = H5Fopen(file.path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  auto attached = [&](const char* dataset, const char* scale, unsigned axis) {
    const hid_t d = H5Dopen2(h, dataset, H5P_DEFAULT);
    const hid_t s = H5Dopen2(h, scale, H5P_DEFAULT);
    const bool yes = H5DSis_scale(s) > 0 && H5DSis_attached(d, s, axis) > 0;
    H5Dclose(s);
    H5Dclose(d);
    return yes;
  };
  CHECK(attached("/a/f", "/a/time", 0));
  CHECK(attached("/a/f", "/a/sleeper", 1));
  CHECK(attached("/a/f", "/a/rail", 2));
  CHECK_FALSE(attached("/a/f", "/a/sleeper", 2));
  CHECK(attached("/b/g", "/b/time", 0));
  CHECK(attached("/a/x", "/a/sleeper", 0));
  CHECK(attached("/c/fixed", "/c/sleeper", 0));
  H5Fclose(h);
}

TEST_CASE("omit leaves datasets out and lists them, keep_every keeps every n-th row with its time", "[unit]") {
  TempFile file("select");
  {
    H5Writer w(file.path());
    w.omit({"/gone", "/a/b"});
    w.keep_every("/slow", 3);
    w.define_record("time", "s", "");
    const int kept = w.create_series("/a/c", {}, "m");
    const int dropped = w.create_series("/a/b", {}, "m");
    const int slow = w.create_series("/slow/d", {}, "N");
    w.write("/gone/x", std::vector<double>{1, 2}, "m");
    w.write_string("/gone/deeper/text", "abc");
    w.set_attribute("/a/b", "meaning", "ignored with its dataset");
    w.add_coordinates("/gone", {"time"});
    for (int k = 0; k < 7; ++k) {
      w.append_record(k);
      const double v = k;
      w.append(kept, &v);
      w.append(dropped, &v);
      w.append(slow, &v);
    }
    CHECK(w.series_rows(kept) == 7);
    CHECK(w.series_rows(slow) == 3);
    w.close();
  }
  CHECK(read_dataset(file.path(), "/a/c") == std::vector<double>{0, 1, 2, 3, 4, 5, 6});
  CHECK(read_dataset(file.path(), "/a/time") == std::vector<double>{0, 1, 2, 3, 4, 5, 6});
  CHECK(read_dataset(file.path(), "/slow/time") == std::vector<double>{0, 3, 6});
  CHECK(read_dataset(file.path(), "/slow/d") == std::vector<double>{0, 3, 6});
  CHECK_FALSE(trackdyn::core::h5_object_exists(file.path(), "/a/b"));
  CHECK_FALSE(trackdyn::core::h5_object_exists(file.path(), "/gone"));
  const hid_t h = H5Fopen(file.path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  CHECK(H5Aexists(h, "omitted") > 0);
  H5Fclose(h);
}
