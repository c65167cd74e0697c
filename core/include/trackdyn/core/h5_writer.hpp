#pragma once
// A small HDF5 writer for the run output of docs/outputs.md: fixed datasets and attributes, and buffered time series
// (extendible along the first axis, chunked, shuffle + deflate). HDF5's own error printing is off; every HDF5
// failure is rethrown as trackdyn::OutputError naming the file, the object and the operation.
//
// Thread safety: one H5Writer per thread. Debian's HDF5 1.10 is built thread-safe (one global lock), so separate
// writers in parallel sweep jobs are safe, though their HDF5 calls serialise.
#include <H5Ipublic.h>  // hid_t, hsize_t

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace trackdyn::core {

class H5Writer {
 public:
  /// Creates `path`, truncating an existing file. Throws OutputError when the file cannot be created.
  explicit H5Writer(const std::string& path);
  ~H5Writer();  ///< closes (flushing buffered rows); never throws
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;
  H5Writer(H5Writer&& other) noexcept;
  H5Writer& operator=(H5Writer&& other) noexcept;

  const std::string& path() const { return path_; }
  bool is_open() const { return file_ >= 0; }

  // Attributes on a group or dataset; object_path "/" is the root. A missing object is created as a group
  // (with its parents); an existing attribute of that name is replaced, so `status` can go from "partial" to
  // "complete". Strings are variable-length UTF-8, so long texts (the case source) have no 64 KiB limit.
  void set_attribute(const std::string& object_path, const std::string& name, const std::string& value);
  void set_attribute(const std::string& object_path, const std::string& name, const char* value);
  void set_attribute(const std::string& object_path, const std::string& name, double value);
  void set_attribute(const std::string& object_path, const std::string& name,
                     const std::vector<double>& value);
  void set_attribute(const std::string& object_path, const std::string& name,
                     const std::vector<std::string>& value);
  /// Any integer (int, std::size_t, ...) is stored as a 64-bit signed integer.
  template <typename Int,
            std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>, int> = 0>
  void set_attribute(const std::string& object_path, const std::string& name, Int value) {
    set_int64_attribute(object_path, name, static_cast<std::int64_t>(value));
  }

  /// A fixed dataset of shape `shape` (row-major data, product(shape) values; an empty shape is a scalar) with
  /// a `units` attribute; parent groups are created. Small datasets are stored contiguously.
  void write(const std::string& path, const double* data, const std::vector<hsize_t>& shape,
             const std::string& units);
  void write(const std::string& path, const std::vector<double>& data, const std::vector<hsize_t>& shape,
             const std::string& units);
  /// A 1-D dataset of shape {values.size()}.
  void write(const std::string& path, const std::vector<double>& values, const std::string& units);
  /// A scalar dataset.
  void write(const std::string& path, double value, const std::string& units);
  /// Integer data (indices, counts), stored as 64-bit signed integers, with a `units` attribute ("1" or "-").
  void write(const std::string& path, const std::int64_t* data, const std::vector<hsize_t>& shape,
             const std::string& units);
  /// A 1-D dataset of variable-length UTF-8 strings (dof names, sweep keys). Its `units` attribute (docs/outputs.md:
  /// every dataset has one) is `units`, empty by default for names.
  void write_strings(const std::string& path, const std::vector<std::string>& values,
                     const std::string& units = "");
  /// A scalar variable-length UTF-8 string dataset (e.g. the case text), with a `units` attribute as above.
  void write_string(const std::string& path, const std::string& value, const std::string& units = "");

  /// A time series `path` of shape {n, sample_shape...}, n growing by append(). Chunks hold about 64 KiB of
  /// whole rows; compression is shuffle + deflate level 4. Returns the handle for append(). Every entry of
  /// sample_shape must be > 0.
  int create_series(const std::string& path, const std::vector<hsize_t>& sample_shape, const std::string& units);
  /// Appends one row (product(sample_shape) values, row-major). Rows are buffered and written one chunk's worth
  /// at a time, so a full block is one aligned chunk; no allocation after create_series.
  void append(int series, const double* sample);
  /// Rows appended so far to `series` (written or buffered).
  hsize_t series_rows(int series) const;
  /// Rows per buffered block (= rows per chunk) of `series`.
  hsize_t series_block_rows(int series) const;

  /// Writes the buffered rows of every series and asks HDF5 to flush the file. Without SWMR, HDF5 1.10 does not
  /// make a file whose writer is killed after this point readable (docs/outputs.md): only close() gives a valid
  /// file. Not async-signal-safe: on SIGINT set a flag and call it from the loop.
  void flush();
  /// flush() and close every handle. Further calls throw OutputError; a second close() does nothing.
  void close();

 private:
  struct Series {
    std::string path;
    hid_t dataset = -1;  ///< the open dataset
    std::vector<hsize_t> sample_shape;
    std::size_t sample_size = 0;  ///< values per row
    hsize_t block_rows = 0;       ///< rows per chunk and per buffered block
    hsize_t written_rows = 0;     ///< rows already in the file
    hsize_t buffered_rows = 0;    ///< rows waiting in buffer
    std::vector<double> buffer;   ///< block_rows × sample_size, allocated once
  };

  void set_int64_attribute(const std::string& object_path, const std::string& name, std::int64_t value);
  void require_open(const char* operation) const;
  void write_block(Series& s);
  void release() noexcept;

  std::string path_;
  hid_t file_ = -1;  ///< the open file, -1 when closed
  std::vector<Series> series_;
};

// Reader-side helpers (tests, sweep resume). Each opens `file` read-only and throws OutputError with the file,
// the object and the HDF5 reason on failure.

/// All values of a numeric dataset as doubles (row-major); its shape in *shape when given.
std::vector<double> read_dataset(const std::string& file, const std::string& dataset,
                                 std::vector<hsize_t>* shape = nullptr);
/// A 1-D or scalar string dataset (variable- or fixed-length).
std::vector<std::string> read_strings(const std::string& file, const std::string& dataset);
/// A string attribute (variable- or fixed-length) of a group or dataset.
std::string read_string_attribute(const std::string& file, const std::string& object_path,
                                  const std::string& name);
/// Adds (or replaces) the scalar double attribute `name` of a group or dataset of an existing, closed file.
void write_numeric_attribute(const std::string& file, const std::string& object_path, const std::string& name,
                             double value);
/// A numeric attribute (scalar or array) as doubles.
std::vector<double> read_numeric_attribute(const std::string& file, const std::string& object_path,
                                           const std::string& name);
/// Whether `object_path` (a group or dataset) exists in `file`; false also when the file is unreadable.
bool h5_object_exists(const std::string& file, const std::string& object_path);

/// The path a file is written at until it is closed (docs/outputs.md): OUT.part beside OUT, so that OUT never
/// holds an incomplete file; a path that already ends in ".part" (a sweep's child) is written as given.
std::string writing_path(const std::string& output);

/// Closes `h5` and moves it to `output`; rename(2) within one folder is atomic. Throws OutputError.
void close_and_publish(H5Writer& h5, const std::string& output);

}  // namespace trackdyn::core
