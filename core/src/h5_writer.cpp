#include "trackdyn/core/h5_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <hdf5.h>
#include <hdf5_hl.h>  // H5DS: dimension scales

#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>
#include <utility>

#include "trackdyn/core/error.hpp"

namespace trackdyn::core {

namespace {

/// Target size of one chunk of a time series: 64 KiB is in the range the HDF5 guide recommends (10
/// KiB–1 MiB) and fits the default 1 MiB chunk cache many times over.
constexpr std::size_t kChunkBytes = 64 * 1024;
/// Deflate level for time series: with shuffle, level 1 stores a run 1.4 % larger than level 4 did (one-eighth car,
/// 11.10 vs 10.95 MB) and writes it in less time; the compression was half of that run's 0.48 s.
constexpr unsigned kDeflateLevel = 1;

/// HDF5 1.10 crashes in its exit-time clean-up (H5F__close_cb from H5_term_library) on a file whose H5Fclose failed,
/// e.g. a flush on a full disk or past `ulimit -f`: the program reported the file error and then died of SIGSEGV.
/// Every file here is closed explicitly (Handle, H5Writer), so that clean-up has nothing to do and is switched off;
/// H5dont_atexit() works only before the library initialises, hence a static initialiser (no HDF5 call precedes
/// main() in this program).
[[maybe_unused]] const bool kNoHdf5Atexit = (H5dont_atexit(), true);

/// HDF5 keeps its error stack and its auto-print setting per thread in a thread-safe build, so
/// every entry point switches the printing off for the calling thread.
void silence_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

herr_t collect_description(unsigned /*n*/, const H5E_error2_t* err, void* data) {
  auto* out = static_cast<std::vector<std::string>*>(data);
  if (err != nullptr && err->desc != nullptr && err->desc[0] != '\0') out->emplace_back(err->desc);
  return 0;
}

/// The HDF5 error stack of this thread as one line: the API-level description and the innermost
/// cause.
std::string hdf5_reason() {
  std::vector<std::string> descriptions;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_description, &descriptions);
  H5Eclear2(H5E_DEFAULT);
  if (descriptions.empty()) return "unknown HDF5 error";
  if (descriptions.size() == 1) return descriptions.front();
  return descriptions.front() + " (" + descriptions.back() + ")";
}

[[noreturn]] void fail(const char* operation, const std::string& object, const std::string& file) {
  std::string message = std::string("HDF5: cannot ") + operation;
  if (!object.empty()) message += " '" + object + "'";
  message += " in '" + file + "': " + hdf5_reason();
  throw OutputError(message);
}

/// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), closer_(other.closer_) {}
  Handle& operator=(Handle&&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  hid_t release() { return std::exchange(id_, -1); }

 private:
  hid_t id_;
  Closer closer_;
};

/// Runs `id = call`, throwing with context when HDF5 returns a negative identifier.
Handle checked(hid_t id, Handle::Closer closer, const char* operation, const std::string& object,
               const std::string& file) {
  if (id < 0) fail(operation, object, file);
  return Handle(id, closer);
}

void check(herr_t status, const char* operation, const std::string& object,
           const std::string& file) {
  if (status < 0) fail(operation, object, file);
}

Handle variable_string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

/// A link-creation property list that creates missing parent groups.
Handle parents_lcpl(const std::string& object, const std::string& file) {
  Handle lcpl =
      checked(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "create property list for", object, file);
  check(H5Pset_create_intermediate_group(lcpl.get(), 1), "set intermediate groups for", object,
        file);
  return lcpl;
}

/// Whether every component of `path` exists (H5Lexists alone fails on a missing intermediate
/// group).
bool exists(hid_t loc, const std::string& path) {
  if (path.empty() || path == "/") return true;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = path.find('/', pos + 1);
    const std::string prefix = path.substr(0, pos);
    if (prefix.empty() || prefix == "/") continue;
    if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return H5Oexists_by_name(loc, path.c_str(), H5P_DEFAULT) > 0;
}

std::size_t product(const std::vector<hsize_t>& shape) {
  return std::accumulate(shape.begin(), shape.end(), std::size_t{1},
                         [](std::size_t a, hsize_t b) { return a * static_cast<std::size_t>(b); });
}

Handle make_space(const std::vector<hsize_t>& shape, const std::string& object,
                  const std::string& file) {
  if (shape.empty())
    return checked(H5Screate(H5S_SCALAR), H5Sclose, "create dataspace for", object, file);
  return checked(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose,
                 "create dataspace for", object, file);
}

Handle open_read_only(const std::string& file) {
  silence_hdf5();
  return checked(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open file", "",
                 file);
}

void write_attribute(hid_t file, const std::string& file_name, const std::string& object_path,
                     const std::string& name, hid_t file_type, hid_t mem_type,
                     const std::vector<hsize_t>& shape, const void* data) {
  const std::string what = object_path + "@" + name;
  if (!exists(file, object_path)) {
    Handle lcpl = parents_lcpl(object_path, file_name);
    checked(H5Gcreate2(file, object_path.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
            "create group", object_path, file_name);
  }
  Handle object = checked(H5Oopen(file, object_path.c_str(), H5P_DEFAULT), H5Oclose, "open object",
                          object_path, file_name);
  const htri_t present = H5Aexists(object.get(), name.c_str());
  if (present < 0) fail("look up attribute", what, file_name);
  if (present > 0)
    check(H5Adelete(object.get(), name.c_str()), "replace attribute", what, file_name);
  Handle space = make_space(shape, what, file_name);
  Handle attribute = checked(
      H5Acreate2(object.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose, "create attribute", what, file_name);
  check(H5Awrite(attribute.get(), mem_type, data), "write attribute", what, file_name);
}

void write_units(hid_t file, const std::string& file_name, const std::string& path,
                 const std::string& units) {
  Handle type = variable_string_type();
  const char* text = units.c_str();
  write_attribute(file, file_name, path, "units", type.get(), type.get(), {}, &text);
}

/// Creates dataset `path` (parents included) of `file_type` and writes `data` of `mem_type` into
/// it.
void write_fixed(hid_t file, const std::string& file_name, const std::string& path, hid_t file_type,
                 hid_t mem_type, const std::vector<hsize_t>& shape, const void* data) {
  Handle space = make_space(shape, path, file_name);
  Handle lcpl = parents_lcpl(path, file_name);
  Handle dataset = checked(
      H5Dcreate2(file, path.c_str(), file_type, space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, "create dataset", path, file_name);
  if (product(shape) > 0) {  // an empty shape is a scalar: one value
    check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset",
          path, file_name);
  }
}

std::vector<hsize_t> extent(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

/// Reads a string-typed dataset or attribute of `n` elements with `read(mem_type, buffer)`.
template <typename Read>
std::vector<std::string> read_string_values(hid_t stored_type, std::size_t n,
                                            const std::string& what, const std::string& file,
                                            Read read) {
  if (H5Tget_class(stored_type) != H5T_STRING) {
    throw OutputError("HDF5: '" + what + "' in '" + file + "' is not a string");
  }
  std::vector<std::string> values;
  values.reserve(n);
  if (H5Tis_variable_str(stored_type) > 0) {
    Handle mem_type = variable_string_type();
    std::vector<char*> pointers(n, nullptr);
    check(read(mem_type.get(), pointers.data()), "read", what, file);
    for (char* p : pointers) values.emplace_back(p != nullptr ? p : "");
    // Variable-length strings are allocated by the library; give them back through it.
    Handle space = checked(H5Screate_simple(1, std::vector<hsize_t>{n}.data(), nullptr), H5Sclose,
                           "create dataspace for", what, file);
    H5Dvlen_reclaim(mem_type.get(), space.get(), H5P_DEFAULT, pointers.data());
  } else {
    const std::size_t size = H5Tget_size(stored_type);
    Handle mem_type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem_type.get(), size);
    std::vector<char> buffer(size * n);
    check(read(mem_type.get(), buffer.data()), "read", what, file);
    for (std::size_t i = 0; i < n; ++i) {
      const char* start = buffer.data() + i * size;
      values.emplace_back(start, strnlen(start, size));
    }
  }
  return values;
}

/// The group holding `path` ("/" for a root object).
std::string parent_group(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
}

/// Whether `path` is `prefix` or lies under it.
bool under(const std::string& path, const std::string& prefix) {
  return path == prefix || prefix == "/" ||
         (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 && path[prefix.size()] == '/');
}

std::string child(const std::string& group, const std::string& name) {
  return group == "/" ? "/" + name : group + "/" + name;
}

}  // namespace

// ----------------------------------------------------------------------------------------------------
// H5Writer

H5Writer::H5Writer(const std::string& path) : path_(path) {
  silence_hdf5();
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) fail("create file", "", path);
}

H5Writer::~H5Writer() {
  try {
    close();
  } catch (...) {
    release();  // the error was reported to nobody; at least free the handles
  }
}

H5Writer::H5Writer(H5Writer&& other) noexcept
    : path_(std::move(other.path_)),
      file_(std::exchange(other.file_, -1)),
      series_(std::move(other.series_)),
      coordinates_(std::move(other.coordinates_)),
      record_(std::move(other.record_)),
      scales_(std::move(other.scales_)),
      omit_(std::move(other.omit_)),
      every_(std::move(other.every_)),
      omitted_(std::move(other.omitted_)) {
  other.series_.clear();
}

H5Writer& H5Writer::operator=(H5Writer&& other) noexcept {
  if (this != &other) {
    try {
      close();
    } catch (...) {
      release();
    }
    path_ = std::move(other.path_);
    file_ = std::exchange(other.file_, -1);
    series_ = std::move(other.series_);
    coordinates_ = std::move(other.coordinates_);
    record_ = std::move(other.record_);
    scales_ = std::move(other.scales_);
    omit_ = std::move(other.omit_);
    every_ = std::move(other.every_);
    omitted_ = std::move(other.omitted_);
    other.series_.clear();
  }
  return *this;
}

void H5Writer::require_open(const char* operation) const {
  if (file_ < 0)
    throw OutputError(std::string("HDF5: cannot ") + operation + " in '" + path_ +
                      "': file closed");
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             const std::string& value) {
  require_open("write attribute");
  if (left_out(object_path, false)) return;
  silence_hdf5();
  Handle type = variable_string_type();
  const char* text = value.c_str();
  write_attribute(file_, path_, object_path, name, type.get(), type.get(), {}, &text);
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             const char* value) {
  set_attribute(object_path, name, std::string(value));
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             double value) {
  require_open("write attribute");
  if (left_out(object_path, false)) return;
  silence_hdf5();
  write_attribute(file_, path_, object_path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &value);
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             const std::vector<double>& value) {
  require_open("write attribute");
  if (left_out(object_path, false)) return;
  silence_hdf5();
  write_attribute(file_, path_, object_path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                  {value.size()}, value.data());
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             const std::vector<std::string>& value) {
  require_open("write attribute");
  if (left_out(object_path, false)) return;
  silence_hdf5();
  Handle type = variable_string_type();
  std::vector<const char*> texts;
  texts.reserve(value.size());
  for (const auto& v : value) texts.push_back(v.c_str());
  write_attribute(file_, path_, object_path, name, type.get(), type.get(), {value.size()},
                  texts.data());
}

void H5Writer::set_int64_attribute(const std::string& object_path, const std::string& name,
                                   std::int64_t value) {
  require_open("write attribute");
  silence_hdf5();
  write_attribute(file_, path_, object_path, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {}, &value);
}

void H5Writer::write(const std::string& path, const double* data, const std::vector<hsize_t>& shape,
                     const std::string& units, const Dims& dims) {
  require_open("write dataset");
  if (left_out(path, true)) return;
  silence_hdf5();
  write_fixed(file_, path_, path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, shape, data);
  write_units(file_, path_, path, units);
  attach_dims(path, dims, shape.size());
}

void H5Writer::write(const std::string& path, const std::vector<double>& data,
                     const std::vector<hsize_t>& shape, const std::string& units, const Dims& dims) {
  if (data.size() != product(shape)) {
    throw OutputError("HDF5: cannot write dataset '" + path + "' in '" + path_ +
                      "': " + std::to_string(data.size()) + " values for a shape of " +
                      std::to_string(product(shape)));
  }
  write(path, data.data(), shape, units, dims);
}

void H5Writer::write(const std::string& path, const std::vector<double>& values,
                     const std::string& units, const Dims& dims) {
  write(path, values.data(), {values.size()}, units, dims);
}

void H5Writer::write(const std::string& path, double value, const std::string& units) {
  write(path, &value, {}, units);
}

void H5Writer::write(const std::string& path, const std::int64_t* data,
                     const std::vector<hsize_t>& shape, const std::string& units, const Dims& dims) {
  require_open("write dataset");
  if (left_out(path, true)) return;
  silence_hdf5();
  write_fixed(file_, path_, path, H5T_STD_I64LE, H5T_NATIVE_INT64, shape, data);
  write_units(file_, path_, path, units);
  attach_dims(path, dims, shape.size());
}

void H5Writer::write_strings(const std::string& path, const std::vector<std::string>& values,
                             const std::string& units, const Dims& dims) {
  require_open("write dataset");
  if (left_out(path, true)) return;
  silence_hdf5();
  Handle type = variable_string_type();
  std::vector<const char*> texts;
  texts.reserve(values.size());
  for (const auto& v : values) texts.push_back(v.c_str());
  write_fixed(file_, path_, path, type.get(), type.get(), {values.size()}, texts.data());
  write_units(file_, path_, path, units);
  attach_dims(path, dims, 1);
}

void H5Writer::write_string(const std::string& path, const std::string& value,
                            const std::string& units) {
  require_open("write dataset");
  if (left_out(path, true)) return;
  silence_hdf5();
  Handle type = variable_string_type();
  const char* text = value.c_str();
  write_fixed(file_, path_, path, type.get(), type.get(), {}, &text);
  write_units(file_, path_, path, units);
}

int H5Writer::create_series(const std::string& path, const std::vector<hsize_t>& sample_shape,
                            const std::string& units, const Dims& dims) {
  if (left_out(path, true)) {  // [output] omit: a handle whose append does nothing
    require_open("create series");
    Series skipped;
    skipped.path = path;
    skipped.omitted = true;
    series_.push_back(std::move(skipped));
    return static_cast<int>(series_.size() - 1);
  }
  const int id = create_series_unlabelled(path, sample_shape, units);
  if (!record_.dim.empty()) {
    Dims all{record_.dim};
    all.insert(all.end(), dims.begin(), dims.end());
    if (dims.empty() && !sample_shape.empty()) all.clear();  // unnamed sample axes: none named
    attach_dims(path, all, sample_shape.size() + 1);
  }
  return id;
}

int H5Writer::create_series_unlabelled(const std::string& path, const std::vector<hsize_t>& sample_shape,
                                       const std::string& units) {
  require_open("create series");
  silence_hdf5();
  if (std::find(sample_shape.begin(), sample_shape.end(), hsize_t{0}) != sample_shape.end()) {
    throw OutputError("HDF5: cannot create series '" + path + "' in '" + path_ +
                      "': every sample dimension must be > 0");
  }
  if (sample_shape.size() + 1 > H5S_MAX_RANK) {
    throw OutputError("HDF5: cannot create series '" + path + "' in '" + path_ + "': rank above " +
                      std::to_string(H5S_MAX_RANK));
  }
  Series s;
  s.path = path;
  s.sample_shape = sample_shape;
  s.sample_size = product(sample_shape);
  s.block_rows = std::max<hsize_t>(1, kChunkBytes / (sizeof(double) * s.sample_size));

  std::vector<hsize_t> dims{0};
  std::vector<hsize_t> max_dims{H5S_UNLIMITED};
  std::vector<hsize_t> chunk{s.block_rows};
  for (hsize_t d : sample_shape) {
    dims.push_back(d);
    max_dims.push_back(d);
    chunk.push_back(d);
  }
  const int rank = static_cast<int>(dims.size());
  Handle space = checked(H5Screate_simple(rank, dims.data(), max_dims.data()), H5Sclose,
                         "create dataspace for", path, path_);
  Handle dcpl =
      checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create property list for", path, path_);
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), "set chunking of", path, path_);
  check(H5Pset_shuffle(dcpl.get()), "set shuffle filter of", path, path_);
  check(H5Pset_deflate(dcpl.get(), kDeflateLevel), "set deflate filter of", path, path_);
  Handle lcpl = parents_lcpl(path, path_);
  Handle dataset = checked(H5Dcreate2(file_, path.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(),
                                      dcpl.get(), H5P_DEFAULT),
                           H5Dclose, "create series", path, path_);
  write_units(file_, path_, path, units);
  s.buffer.assign(static_cast<std::size_t>(s.block_rows) * s.sample_size, 0.0);
  s.dataset = dataset.release();
  std::size_t longest = 0;  // the innermost [output] rate group holding the series
  for (const auto& [group, every] : every_) {
    if (under(path, group) && group.size() >= longest) {
      longest = group.size();
      s.every = every;
    }
  }
  series_.push_back(std::move(s));
  return static_cast<int>(series_.size() - 1);
}

void H5Writer::define_coordinate(const std::string& dim, const std::vector<std::int64_t>& labels,
                                 const std::string& meaning) {
  Coordinate& c = coordinates_[dim];
  c.kind = Coordinate::Kind::labels;
  c.labels = labels;
  c.meaning = meaning;
}

void H5Writer::define_coordinate(const std::string& dim, const std::vector<std::string>& names,
                                 const std::string& meaning) {
  Coordinate& c = coordinates_[dim];
  c.kind = Coordinate::Kind::names;
  c.names = names;
  c.meaning = meaning;
}

void H5Writer::define_coordinate(const std::string& dim, const std::vector<double>& values, const std::string& units,
                                 const std::string& meaning) {
  Coordinate& c = coordinates_[dim];
  c.kind = Coordinate::Kind::values;
  c.values = values;
  c.units = units;
  c.meaning = meaning;
}

void H5Writer::define_auxiliary(const std::string& dim, const std::string& name, const std::vector<double>& values,
                                const std::string& units, const std::string& meaning) {
  const auto it = coordinates_.find(dim);
  if (it == coordinates_.end())
    throw OutputError("HDF5: auxiliary coordinate '" + name + "' of undefined dimension '" + dim + "'");
  it->second.auxiliaries.push_back({name, units, meaning, values, {}, false});
}

void H5Writer::define_auxiliary(const std::string& dim, const std::string& name,
                                const std::vector<std::string>& names, const std::string& meaning) {
  const auto it = coordinates_.find(dim);
  if (it == coordinates_.end())
    throw OutputError("HDF5: auxiliary coordinate '" + name + "' of undefined dimension '" + dim + "'");
  it->second.auxiliaries.push_back({name, "", meaning, {}, names, true});
}

void H5Writer::define_record(const std::string& dim, const std::string& units, const std::string& meaning) {
  if (!record_.dim.empty()) throw OutputError("HDF5: the record dimension of '" + path_ + "' is already defined");
  record_.dim = dim;
  record_.units = units;
  record_.meaning = meaning;
}

void H5Writer::append_record(double value) {
  ++record_.rows;
  for (const int s : record_.series) append(s, &value);
}

void H5Writer::omit(const std::vector<std::string>& paths) { omit_.insert(omit_.end(), paths.begin(), paths.end()); }

void H5Writer::keep_every(const std::string& group, int every) {
  if (every < 1) throw OutputError("HDF5: keep_every(" + group + ", " + std::to_string(every) + "): expected >= 1");
  every_.emplace_back(group, every);
}

bool H5Writer::left_out(const std::string& path, bool dataset) {
  for (const std::string& p : omit_) {
    if (!under(path, p)) continue;
    if (dataset && std::find(omitted_.begin(), omitted_.end(), path) == omitted_.end()) omitted_.push_back(path);
    return true;
  }
  return false;
}

void H5Writer::add_coordinates(const std::string& group, const Dims& dims) {
  require_open("write coordinates");
  if (left_out(group, false)) return;
  silence_hdf5();
  for (const std::string& d : dims) ensure_scale(group, d);
}

std::string H5Writer::ensure_scale(const std::string& group, const std::string& dim) {
  const std::string path = child(group, dim);
  if (scales_.count(path) > 0) return path;
  const Coordinate* coordinate = nullptr;
  if (dim == record_.dim) {
    if (record_.rows > 0) {
      throw OutputError("HDF5: cannot write '" + path + "' in '" + path_ + "': the record coordinate of a group "
                        "is created before the first sample (add_coordinates)");
    }
    const int id = create_series_unlabelled(path, {}, record_.units);
    record_.series.push_back(id);
    if (!record_.meaning.empty()) set_attribute(path, "meaning", record_.meaning);
  } else {
    const auto it = coordinates_.find(dim);
    if (it == coordinates_.end())
      throw OutputError("HDF5: cannot write '" + path + "' in '" + path_ + "': no coordinate '" + dim + "' defined");
    coordinate = &it->second;
    if (coordinate->kind == Coordinate::Kind::labels) {
      write_fixed(file_, path_, path, H5T_STD_I64LE, H5T_NATIVE_INT64, {coordinate->labels.size()},
                  coordinate->labels.data());
      write_units(file_, path_, path, "1");
    } else if (coordinate->kind == Coordinate::Kind::values) {
      write_fixed(file_, path_, path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {coordinate->values.size()},
                  coordinate->values.data());
      write_units(file_, path_, path, coordinate->units);
    } else {
      Handle type = variable_string_type();
      std::vector<const char*> texts;
      for (const auto& v : coordinate->names) texts.push_back(v.c_str());
      write_fixed(file_, path_, path, type.get(), type.get(), {texts.size()}, texts.data());
      write_units(file_, path_, path, "");
    }
    if (!coordinate->meaning.empty()) set_attribute(path, "meaning", coordinate->meaning);
  }
  {
    Handle scale = checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose, "open", path, path_);
    check(H5DSset_scale(scale.get(), dim.c_str()), "make a dimension scale of", path, path_);
  }
  scales_.insert(path);
  if (coordinate != nullptr) {
    for (const Coordinate::Auxiliary& a : coordinate->auxiliaries) {
      const std::string aux = child(group, a.name);
      if (scales_.count(aux) > 0) continue;
      scales_.insert(aux);
      if (a.text)
        write_strings(aux, a.names, "", Dims{dim});
      else
        write(aux, a.values, a.units, Dims{dim});
      if (!a.meaning.empty()) set_attribute(aux, "meaning", a.meaning);
    }
  }
  return path;
}

void H5Writer::attach_dims(const std::string& path, const Dims& dims, std::size_t rank) {
  if (dims.empty()) return;
  if (dims.size() != rank) {
    throw OutputError("HDF5: cannot name the axes of '" + path + "' in '" + path_ + "': " +
                      std::to_string(dims.size()) + " names for " + std::to_string(rank) + " axes");
  }
  const std::string group = parent_group(path);
  std::string auxiliaries;  // the CF `coordinates` attribute: the non-index coordinates of its dimensions
  for (std::size_t axis = 0; axis < rank; ++axis) {
    const std::string scale_path = ensure_scale(group, dims[axis]);
    Handle dataset = checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose, "open", path, path_);
    Handle scale = checked(H5Dopen2(file_, scale_path.c_str(), H5P_DEFAULT), H5Dclose, "open", scale_path, path_);
    const auto index = static_cast<unsigned>(axis);
    check(H5DSattach_scale(dataset.get(), scale.get(), index), "attach a dimension scale to", path, path_);
    check(H5DSset_label(dataset.get(), index, dims[axis].c_str()), "label an axis of", path, path_);
    const auto it = coordinates_.find(dims[axis]);
    if (it == coordinates_.end()) continue;
    for (const Coordinate::Auxiliary& a : it->second.auxiliaries)
      if (child(group, a.name) != path) auxiliaries += (auxiliaries.empty() ? "" : " ") + a.name;
  }
  if (!auxiliaries.empty()) set_attribute(path, "coordinates", auxiliaries);
}

void H5Writer::append(int series, const double* sample) {
  if (series < 0 || static_cast<std::size_t>(series) >= series_.size()) {
    throw OutputError("HDF5: no series " + std::to_string(series) + " in '" + path_ + "'");
  }
  require_open("append to series");
  Series& s = series_[static_cast<std::size_t>(series)];
  if (s.omitted) return;
  if (s.every > 1) {  // [output] rate: rows 0, every, 2 every, ...
    if (s.skipped != 0) {
      if (++s.skipped == s.every) s.skipped = 0;
      return;
    }
    s.skipped = 1;
  }
  std::memcpy(s.buffer.data() + static_cast<std::size_t>(s.buffered_rows) * s.sample_size, sample,
              s.sample_size * sizeof(double));
  if (++s.buffered_rows == s.block_rows) write_block(s);
}

hsize_t H5Writer::series_rows(int series) const {
  const Series& s = series_.at(static_cast<std::size_t>(series));
  return s.written_rows + s.buffered_rows;
}

hsize_t H5Writer::series_block_rows(int series) const {
  return series_.at(static_cast<std::size_t>(series)).block_rows;
}

void H5Writer::write_block(Series& s) {
  if (s.buffered_rows == 0) return;
  silence_hdf5();
  // Fixed-size arrays: a block write allocates nothing on the C++ side (HDF5 itself uses its free
  // lists).
  std::array<hsize_t, H5S_MAX_RANK> new_dims{};
  std::array<hsize_t, H5S_MAX_RANK> start{};
  std::array<hsize_t, H5S_MAX_RANK> count{};
  const std::size_t rank = s.sample_shape.size() + 1;
  new_dims[0] = s.written_rows + s.buffered_rows;
  start[0] = s.written_rows;
  count[0] = s.buffered_rows;
  for (std::size_t i = 1; i < rank; ++i) {
    new_dims[i] = s.sample_shape[i - 1];
    count[i] = s.sample_shape[i - 1];
  }
  check(H5Dset_extent(s.dataset, new_dims.data()), "extend series", s.path, path_);
  Handle file_space = checked(H5Dget_space(s.dataset), H5Sclose, "get dataspace of", s.path, path_);
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                            nullptr),
        "select rows of", s.path, path_);
  Handle mem_space = checked(H5Screate_simple(static_cast<int>(rank), count.data(), nullptr),
                             H5Sclose, "create dataspace for", s.path, path_);
  check(H5Dwrite(s.dataset, H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT,
                 s.buffer.data()),
        "write rows of", s.path, path_);
  s.written_rows += s.buffered_rows;
  s.buffered_rows = 0;
}

void H5Writer::flush() {
  require_open("flush");
  silence_hdf5();
  for (Series& s : series_) write_block(s);
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush file", {}, path_);
}

void H5Writer::close() {
  if (file_ < 0) return;
  try {
    if (!omitted_.empty()) set_attribute("/", "omitted", omitted_);
    flush();
  } catch (...) {
    release();
    throw;
  }
  silence_hdf5();
  for (Series& s : series_) {
    if (s.dataset >= 0) H5Dclose(std::exchange(s.dataset, -1));
  }
  const herr_t status = H5Fclose(std::exchange(file_, -1));
  series_.clear();
  check(status, "close file", "", path_);
}

void H5Writer::release() noexcept {
  silence_hdf5();
  for (Series& s : series_) {
    if (s.dataset >= 0) H5Dclose(std::exchange(s.dataset, -1));
  }
  series_.clear();
  if (file_ >= 0) H5Fclose(std::exchange(file_, -1));
}

// ------------------------------------------------------------------------------------------------------
// readers

std::vector<double> read_dataset(const std::string& file, const std::string& dataset,
                                 std::vector<hsize_t>* shape) {
  Handle f = open_read_only(file);
  Handle d = checked(H5Dopen2(f.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose, "open dataset",
                     dataset, file);
  Handle type = checked(H5Dget_type(d.get()), H5Tclose, "get type of", dataset, file);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) {
    throw OutputError("HDF5: dataset '" + dataset + "' in '" + file + "' is not numeric");
  }
  Handle space = checked(H5Dget_space(d.get()), H5Sclose, "get dataspace of", dataset, file);
  const std::vector<hsize_t> dims = extent(space.get());
  std::vector<double> values(product(dims));
  if (!values.empty()) {
    check(H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "read dataset", dataset, file);
  }
  if (shape != nullptr) *shape = dims;
  return values;
}

std::vector<std::string> read_strings(const std::string& file, const std::string& dataset) {
  Handle f = open_read_only(file);
  Handle d = checked(H5Dopen2(f.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose, "open dataset",
                     dataset, file);
  Handle type = checked(H5Dget_type(d.get()), H5Tclose, "get type of", dataset, file);
  Handle space = checked(H5Dget_space(d.get()), H5Sclose, "get dataspace of", dataset, file);
  const std::size_t n = product(extent(space.get()));
  return read_string_values(type.get(), n, dataset, file, [&](hid_t mem_type, void* buffer) {
    return H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  });
}

std::string read_string_attribute(const std::string& file, const std::string& object_path,
                                  const std::string& name) {
  const std::string what = object_path + "@" + name;
  Handle f = open_read_only(file);
  Handle a =
      checked(H5Aopen_by_name(f.get(), object_path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose, "open attribute", what, file);
  Handle type = checked(H5Aget_type(a.get()), H5Tclose, "get type of", what, file);
  Handle space = checked(H5Aget_space(a.get()), H5Sclose, "get dataspace of", what, file);
  const std::size_t n = product(extent(space.get()));
  if (n != 1)
    throw OutputError("HDF5: attribute '" + what + "' in '" + file + "' is not a single string");
  return read_string_values(
             type.get(), n, what, file,
             [&](hid_t mem_type, void* buffer) { return H5Aread(a.get(), mem_type, buffer); })
      .front();
}

std::vector<double> read_numeric_attribute(const std::string& file, const std::string& object_path,
                                           const std::string& name) {
  const std::string what = object_path + "@" + name;
  Handle f = open_read_only(file);
  Handle a =
      checked(H5Aopen_by_name(f.get(), object_path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose, "open attribute", what, file);
  Handle type = checked(H5Aget_type(a.get()), H5Tclose, "get type of", what, file);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) {
    throw OutputError("HDF5: attribute '" + what + "' in '" + file + "' is not numeric");
  }
  Handle space = checked(H5Aget_space(a.get()), H5Sclose, "get dataspace of", what, file);
  std::vector<double> values(product(extent(space.get())));
  if (!values.empty())
    check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, values.data()), "read attribute", what, file);
  return values;
}

void write_numeric_attribute(const std::string& file, const std::string& object_path, const std::string& name,
                             double value) {
  silence_hdf5();
  Handle f = checked(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open file", "", file);
  write_attribute(f.get(), file, object_path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &value);
}

bool h5_object_exists(const std::string& file, const std::string& object_path) {
  silence_hdf5();
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  const bool found = exists(f, object_path);
  H5Fclose(f);
  H5Eclear2(H5E_DEFAULT);
  return found;
}

std::string writing_path(const std::string& output) {
  const std::string suffix = ".part";
  const bool is_part = output.size() >= suffix.size() &&
                       output.compare(output.size() - suffix.size(), suffix.size(), suffix) == 0;
  return is_part ? output : output + suffix;
}

void close_and_publish(H5Writer& h5, const std::string& output) {
  h5.close();
  if (h5.path() != output && std::rename(h5.path().c_str(), output.c_str()) != 0)
    throw OutputError("cannot rename " + h5.path() + " to " + output + ": " + std::strerror(errno));
}

}  // namespace trackdyn::core
