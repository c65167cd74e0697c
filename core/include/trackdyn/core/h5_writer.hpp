#pragma once
// A small HDF5 writer for the run output of docs/outputs.md: fixed datasets and attributes, and buffered time series
// (extendible along the first axis, chunked, shuffle + deflate). HDF5's own error printing is off; every HDF5
// failure is rethrown as trackdyn::OutputError naming the file, the object and the operation.
//
// Thread safety: one H5Writer per thread. Debian's HDF5 1.10 is built thread-safe (one global lock), so separate
// writers in parallel sweep jobs are safe, though their HDF5 calls serialise.
#include <H5Ipublic.h>  // hid_t, hsize_t

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace trackdyn::core {

/// The dimension names of a dataset's axes (docs/outputs.md "Dimensions and coordinates"), one per axis.
using Dims = std::vector<std::string>;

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
  ///
  /// `dims` (one name per axis, or none) names the axes: each is a coordinate defined on this writer
  /// (define_coordinate ...), written into the dataset's group as an HDF5 dimension scale the first time a dataset
  /// of that group uses it, and attached to the axis (H5DS from hdf5_hl), so that netCDF readers (h5netcdf, xarray)
  /// see named dimensions and coordinates. A dimension's auxiliary coordinates (e.g. `x` of `sleeper`) go into
  /// the group too and are listed in the dataset's `coordinates` attribute (CF conventions).
  void write(const std::string& path, const double* data, const std::vector<hsize_t>& shape,
             const std::string& units, const Dims& dims = {});
  void write(const std::string& path, const std::vector<double>& data, const std::vector<hsize_t>& shape,
             const std::string& units, const Dims& dims = {});
  /// A 1-D dataset of shape {values.size()}.
  void write(const std::string& path, const std::vector<double>& values, const std::string& units,
             const Dims& dims = {});
  /// A scalar dataset.
  void write(const std::string& path, double value, const std::string& units);
  /// Integer data (indices, counts), stored as 64-bit signed integers, with a `units` attribute ("1" or "-").
  void write(const std::string& path, const std::int64_t* data, const std::vector<hsize_t>& shape,
             const std::string& units, const Dims& dims = {});
  /// A 1-D dataset of variable-length UTF-8 strings (dof names, sweep keys). Its `units` attribute (docs/outputs.md:
  /// every dataset has one) is `units`, empty by default for names.
  void write_strings(const std::string& path, const std::vector<std::string>& values,
                     const std::string& units = "", const Dims& dims = {});
  /// A scalar variable-length UTF-8 string dataset (e.g. the case text), with a `units` attribute as above.
  void write_string(const std::string& path, const std::string& value, const std::string& units = "");

  /// A time series `path` of shape {n, sample_shape...}, n growing by append(). Chunks hold about 64 KiB of
  /// whole rows; compression is shuffle + deflate level 4. Returns the handle for append(). Every entry of
  /// sample_shape must be > 0.
  /// `dims` names the sample axes as in write(), the first axis being the record dimension (define_record);
  /// without a record dimension (a writer used without coordinates, e.g. by a test) no axis is named.
  int create_series(const std::string& path, const std::vector<hsize_t>& sample_shape, const std::string& units,
                    const Dims& dims = {});

  // Coordinates: what a dimension name means. Each is written, the first time a dataset of a group uses the
  // dimension, as that group's own dataset GROUP/NAME (a dimension scale), so every group opens alone.
  /// Integer labels (sleeper 1..ns, wheelset 1..nw, ...), units "1".
  void define_coordinate(const std::string& dim, const std::vector<std::int64_t>& labels,
                         const std::string& meaning);
  /// String labels (rail "left", "right"; dof names).
  void define_coordinate(const std::string& dim, const std::vector<std::string>& names, const std::string& meaning);
  /// Real values with units (the frequencies of a receptance, in Hz).
  void define_coordinate(const std::string& dim, const std::vector<double>& values, const std::string& units,
                         const std::string& meaning);
  /// A non-index coordinate `name` over `dim` (e.g. `x` [m] of `sleeper`), written beside every dataset that uses
  /// `dim` and named in its `coordinates` attribute.
  void define_auxiliary(const std::string& dim, const std::string& name, const std::vector<double>& values,
                        const std::string& units, const std::string& meaning);
  /// A non-index string coordinate (e.g. `name` of `case` in a sweep's summary.h5).
  void define_auxiliary(const std::string& dim, const std::string& name, const std::vector<std::string>& names,
                        const std::string& meaning);
  /// The dimension of the series' first axis (`time` [s] of a dynamic run, `position` [m] of a static one): each
  /// group's copy grows with append_record(), and every copy is made before the first append_record (a series
  /// makes its group's; add_coordinates another's), so that appending never allocates.
  void define_record(const std::string& dim, const std::string& units, const std::string& meaning);
  /// The record dimension's name; empty before define_record.
  const std::string& record_dimension() const { return record_.dim; }
  /// Appends the next sample's value of the record coordinate (to every group's copy).
  void append_record(double value);
  /// Writes the coordinates `dims` into `group` without a dataset that uses them (e.g. /time at the root).
  void add_coordinates(const std::string& group, const Dims& dims);
  // Output selection (the case's [output], docs/outputs.md "Output selection"); both before the datasets are made.
  /// Leaves out every dataset at or under these paths: write() and create_series() of such a path write nothing
  /// (the series' append does nothing), set_attribute() on it nothing. close() lists the datasets left out in the
  /// root attribute `omitted`.
  void omit(const std::vector<std::string>& paths);
  /// Keeps every `every`-th row (rows 0, every, 2 every, ...) of the series in `group` and below, the group's copy
  /// of the record coordinate included.
  void keep_every(const std::string& group, int every);
  /// The datasets left out so far, in the order they were asked for.
  const std::vector<std::string>& omitted() const { return omitted_; }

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
    bool omitted = false;         ///< left out ([output] omit): append does nothing
    int every = 1;                ///< keeps rows 0, every, 2 every, ... ([output] rate)
    int skipped = 0;              ///< rows passed over since the last kept one
  };

  struct Coordinate {
    enum class Kind { labels, names, values } kind = Kind::labels;
    std::vector<std::int64_t> labels;
    std::vector<std::string> names;
    std::vector<double> values;
    std::string units;  ///< of values
    std::string meaning;
    struct Auxiliary {
      std::string name, units, meaning;
      std::vector<double> values;
      std::vector<std::string> names;  ///< a string coordinate (then values is empty)
      bool text = false;
    };
    std::vector<Auxiliary> auxiliaries;
  };
  struct Record {
    std::string dim, units, meaning;
    std::size_t rows = 0;        ///< values appended so far (every group's copy exists before the first)
    std::vector<int> series;     ///< each group's copy
  };

  void set_int64_attribute(const std::string& object_path, const std::string& name, std::int64_t value);
  int create_series_unlabelled(const std::string& path, const std::vector<hsize_t>& sample_shape,
                               const std::string& units);
  /// Writes GROUP/dim as a dimension scale unless it is there; returns its path.
  std::string ensure_scale(const std::string& group, const std::string& dim);
  /// Attaches the scales of `dims` to the axes of dataset `path` (and its auxiliary coordinates).
  void attach_dims(const std::string& path, const Dims& dims, std::size_t rank);
  void require_open(const char* operation) const;
  void write_block(Series& s);
  void release() noexcept;

  std::string path_;
  hid_t file_ = -1;  ///< the open file, -1 when closed
  std::vector<Series> series_;
  std::map<std::string, Coordinate> coordinates_;
  Record record_;
  std::set<std::string> scales_;  ///< GROUP/dim paths written
  std::vector<std::string> omit_;  ///< [output] omit: paths left out with everything under them
  std::vector<std::pair<std::string, int>> every_;  ///< [output] rate: group, keep every n-th row
  std::vector<std::string> omitted_;               ///< datasets left out so far
  /// Whether `path` is left out; records a dataset left out in omitted_ when `dataset`.
  bool left_out(const std::string& path, bool dataset);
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
