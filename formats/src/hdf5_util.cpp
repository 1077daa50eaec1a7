#include "hdf5_util.hpp"

#include <cerrno>
#include <cstring>
#include <limits>
#include <numeric>

#include "kin/error.hpp"

namespace kin::formats::h5 {

namespace {

Handle string_type(bool variable, std::size_t size) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), variable ? H5T_VARIABLE : size);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

// Rows per chunk of small series (step, time, box, observables): small files stay small,
// long runs do not pay a chunk per frame.
constexpr hsize_t kRowsPerChunk = 128;

hsize_t product(const std::vector<hsize_t>& v) {
  return std::accumulate(v.begin(), v.end(), hsize_t{1}, std::multiplies<>());
}

}  // namespace

void silence_errors() {
  // HDF5's exit handler closes the files still open, and one whose flush failed (a full disk)
  // stays open: closing it again at exit dereferences freed state (SIGSEGV after the message).
  // The process's end releases what the handler would. (A no-op once HDF5 is initialised.)
  H5dont_atexit();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

void check_write(herr_t status, const std::string& where, const std::string& what) {
  const int e = errno;
  if (status >= 0) return;
  // HDF5 says only that the write failed; the system's reason is in errno.
  const bool system = e == ENOSPC || e == EDQUOT || e == EIO || e == EFBIG || e == EROFS;
  throw Error(where + ": " + what + (system ? std::string(": ") + std::strerror(e) : std::string()));
}

hid_t check(hid_t id, const std::string& where, const std::string& what) {
  if (id < 0) throw Error(where + ": " + what);
  return id;
}

void check_status(herr_t status, const std::string& where, const std::string& what) {
  if (status < 0) throw Error(where + ": " + what);
}

bool exists(hid_t loc, const std::string& path) {
  // Walk the path so that a missing intermediate group is "no", not an error.
  std::size_t pos = 0;
  for (;;) {
    const auto slash = path.find('/', pos);
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (H5Oexists_by_name(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    pos = slash + 1;
  }
}

bool object_type(hid_t loc, const std::string& path, H5O_type_t& type) {
#if H5_VERSION_GE(1, 12, 0)
  H5O_info2_t info;
  if (H5Oget_info_by_name3(loc, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return false;
#else
  H5O_info_t info;
  if (H5Oget_info_by_name2(loc, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return false;
#endif
  type = info.type;
  return true;
}

std::vector<std::string> link_names(hid_t group) {
  std::vector<std::string> names;
#if H5_VERSION_GE(1, 12, 0)
  using LinkInfo = H5L_info2_t;
  constexpr auto iterate = H5Literate2;
#else
  using LinkInfo = H5L_info_t;
  constexpr auto iterate = H5Literate;
#endif
  auto collect = [](hid_t, const char* name, const LinkInfo*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  hsize_t idx = 0;
  if (iterate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect, &names) < 0) {
    names.clear();
    idx = 0;
    iterate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, collect, &names);
  }
  return names;
}

bool is_group(hid_t loc, const std::string& path) {
  H5O_type_t type;
  return exists(loc, path) && object_type(loc, path, type) && type == H5O_TYPE_GROUP;
}

Handle open_group(hid_t loc, const std::string& path, const std::string& where) {
  return Handle(check(H5Gopen2(loc, path.c_str(), H5P_DEFAULT), where, "cannot open group " + path), H5Gclose);
}

Handle creation_plist(hid_t cls, bool ordered) {
  // No object timestamps: the same frames give the same bytes.
  Handle p(H5Pcreate(cls), H5Pclose);
  H5Pset_obj_track_times(p.get(), 0);
  if (ordered) H5Pset_link_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  return p;
}

Handle create_group(hid_t loc, const std::string& name, const std::string& where, bool ordered) {
  Handle gcpl = creation_plist(H5P_GROUP_CREATE, ordered);
  return Handle(
      check(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), where, "cannot create group " + name),
      H5Gclose);
}

Handle open_dataset(hid_t loc, const std::string& path, const std::string& where) {
  return Handle(check(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), where, "cannot open dataset " + path), H5Dclose);
}

std::vector<hsize_t> dims_of(hid_t dataset) {
  Handle space(H5Dget_space(dataset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

void write_attribute(hid_t loc, const std::string& name, const std::vector<int>& values) {
  const hsize_t n = values.size();
  Handle space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle attr(H5Acreate2(loc, name.c_str(), H5T_NATIVE_INT, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check_status(H5Awrite(attr.get(), H5T_NATIVE_INT, values.data()), name, "cannot write attribute");
}

void write_attribute(hid_t loc, const std::string& name, const std::string& value) {
  Handle type = string_type(false, value.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check_status(H5Awrite(attr.get(), type.get(), value.c_str()), name, "cannot write attribute");
}

void write_attribute(hid_t loc, const std::string& name, const std::vector<std::string>& values) {
  Handle type = string_type(true, 0);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  Handle attr(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check_status(H5Awrite(attr.get(), type.get(), ptrs.data()), name, "cannot write attribute");
}

std::vector<std::int64_t> read_int_attribute(hid_t loc, const std::string& name, const std::string& where) {
  Handle attr(check(H5Aopen(loc, name.c_str(), H5P_DEFAULT), where, "no attribute " + name), H5Aclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 1 || n > 1024) throw Error(where + ": attribute " + name + " has " + std::to_string(n) + " values");
  std::vector<std::int64_t> v(static_cast<std::size_t>(n));
  check_status(H5Aread(attr.get(), H5T_NATIVE_INT64, v.data()), where, "cannot read attribute " + name);
  return v;
}

std::vector<std::string> read_string_attribute(hid_t loc, const std::string& name, const std::string& where) {
  Handle attr(check(H5Aopen(loc, name.c_str(), H5P_DEFAULT), where, "no attribute " + name), H5Aclose);
  Handle ftype(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(ftype.get()) != H5T_STRING) throw Error(where + ": attribute " + name + " is not text");
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 1 || n > 1024) throw Error(where + ": attribute " + name + " has " + std::to_string(n) + " values");
  std::vector<std::string> out;
  if (H5Tis_variable_str(ftype.get()) > 0) {
    Handle type = string_type(true, 0);
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    check_status(H5Aread(attr.get(), type.get(), ptrs.data()), where, "cannot read attribute " + name);
    for (char* p : ptrs) out.emplace_back(p ? p : "");
    H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, ptrs.data());
  } else {
    const std::size_t size = H5Tget_size(ftype.get());
    if (size == 0 || size > 4096) throw Error(where + ": attribute " + name + " has a bad string size");
    std::vector<char> buf(size * static_cast<std::size_t>(n) + 1, '\0');
    check_status(H5Aread(attr.get(), ftype.get(), buf.data()), where, "cannot read attribute " + name);
    for (hssize_t i = 0; i < n; ++i) {
      const char* p = buf.data() + static_cast<std::size_t>(i) * size;
      out.emplace_back(p, strnlen(p, size));
    }
  }
  return out;
}

hid_t memory_type(Kind kind) {
  static Handle text = string_type(true, 0);
  switch (kind) {
    case Kind::Real: return H5T_NATIVE_DOUBLE;
    case Kind::Integer: return H5T_NATIVE_INT64;
    case Kind::Text: return text.get();
  }
  return H5T_NATIVE_DOUBLE;
}

Series::Series(hid_t parent, const std::string& name, Kind kind, std::vector<hsize_t> shape, bool particles,
               const std::string& where)
    : kind_(kind), shape_(std::move(shape)), particles_(particles), where_(where) {
  group_ = create_group(parent, name, where);
  auto scalar_series = [&](const char* n, hid_t type) {
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = kRowsPerChunk;
    Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
    Handle dcpl = creation_plist(H5P_DATASET_CREATE, false);
    H5Pset_chunk(dcpl.get(), 1, &chunk);
    return Handle(check(H5Dcreate2(group_.get(), n, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), where,
                        "cannot create " + name + "/" + n),
                  H5Dclose);
  };
  step_ = scalar_series("step", H5T_NATIVE_INT64);
  time_ = scalar_series("time", H5T_NATIVE_DOUBLE);

  const int rank = 1 + static_cast<int>(shape_.size());
  std::vector<hsize_t> dims(rank, 0), maxdims(rank), chunk(rank);
  maxdims[0] = H5S_UNLIMITED;
  chunk[0] = particles_ ? 1 : kRowsPerChunk;  // a frame per chunk for particle data
  for (std::size_t k = 0; k < shape_.size(); ++k) {
    dims[k + 1] = shape_[k];
    maxdims[k + 1] = (particles_ && k == 0) ? H5S_UNLIMITED : shape_[k];
    chunk[k + 1] = std::max<hsize_t>(1, shape_[k]);
  }
  if (particles_) chunk[1] = std::min<hsize_t>(std::max<hsize_t>(chunk[1], 1), 1 << 16);
  Handle space(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose);
  Handle dcpl = creation_plist(H5P_DATASET_CREATE, false);
  H5Pset_chunk(dcpl.get(), rank, chunk.data());
  hid_t ftype = H5T_NATIVE_DOUBLE;
  if (kind_ == Kind::Real) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &nan);
  } else if (kind_ == Kind::Integer) {
    const std::int64_t minus_one = -1;  // H5MD: absent particles carry the fill value
    ftype = H5T_STD_I64LE;
    H5Pset_fill_value(dcpl.get(), H5T_NATIVE_INT64, &minus_one);
  } else {
    ftype = memory_type(Kind::Text);
  }
  if (kind_ != Kind::Text) {
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 1);
  }
  value_ = Handle(check(H5Dcreate2(group_.get(), "value", ftype, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                        where, "cannot create " + name + "/value"),
                  H5Dclose);
}

void Series::fill_rows(const std::vector<std::int64_t>& steps, const std::vector<double>& times) {
  // Rows before this series existed: step and time as the frames had them, value the fill.
  const hsize_t n = steps.size();
  for (Handle* ds : {&step_, &time_}) check_status(H5Dset_extent(ds->get(), &n), where_, "cannot extend series");
  H5Dwrite(step_.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data());
  H5Dwrite(time_.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times.data());
  std::vector<hsize_t> dims = dims_of(value_.get());
  dims[0] = n;
  check_status(H5Dset_extent(value_.get(), dims.data()), where_, "cannot extend series");
  rows_ = n;
}

void Series::append(std::int64_t step, double time, const void* data, std::vector<hsize_t> shape) {
  const hsize_t row = rows_;
  const hsize_t n = row + 1;
  auto append_scalar = [&](Handle& ds, hid_t type, const void* v) {
    check_status(H5Dset_extent(ds.get(), &n), where_, "cannot extend series");
    Handle fspace(H5Dget_space(ds.get()), H5Sclose);
    const hsize_t one = 1;
    H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &row, nullptr, &one, nullptr);
    Handle mspace(H5Screate_simple(1, &one, nullptr), H5Sclose);
    check_status(H5Dwrite(ds.get(), type, mspace.get(), fspace.get(), H5P_DEFAULT, v), where_, "write failed");
  };
  append_scalar(step_, H5T_NATIVE_INT64, &step);
  append_scalar(time_, H5T_NATIVE_DOUBLE, &time);

  std::vector<hsize_t> dims = dims_of(value_.get());
  dims[0] = n;
  if (particles_ && shape[0] > dims[1]) dims[1] = shape[0];  // more particles than before
  check_status(H5Dset_extent(value_.get(), dims.data()), where_, "cannot extend series");
  std::vector<hsize_t> start(dims.size(), 0), count(dims.size());
  start[0] = row;
  count[0] = 1;
  for (std::size_t k = 0; k < shape.size(); ++k) count[k + 1] = shape[k];
  Handle fspace(H5Dget_space(value_.get()), H5Sclose);
  H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle mspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
  if (product(count) > 0) {
    check_status(H5Dwrite(value_.get(), memory_type(kind_), mspace.get(), fspace.get(), H5P_DEFAULT, data), where_,
                 "write failed");
  }
  rows_ = n;
}

void check_readable(hid_t dataset, Kind kind, const std::string& where) {
  // Numbers from integer or float data, text from variable-length strings: anything else
  // (compound, fixed-length text, odd sizes from a corrupt header) is refused here rather
  // than handed to HDF5's converters.
  Handle type(H5Dget_type(dataset), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  const std::size_t size = H5Tget_size(type.get());
  bool ok = false;
  if (kind == Kind::Text) {
    ok = cls == H5T_STRING && H5Tis_variable_str(type.get()) > 0;
  } else {
    ok = (cls == H5T_INTEGER || cls == H5T_FLOAT) && (size == 1 || size == 2 || size == 4 || size == 8);
  }
  if (!ok)
    throw Error(where + ": a dataset holds a type kin cannot read as " + (kind == Kind::Text ? "text" : "numbers"));
}

void read_row(hid_t dataset, long long row, Kind kind, hsize_t n_first, void* out, const std::string& where) {
  check_readable(dataset, kind, where);
  std::vector<hsize_t> dims = dims_of(dataset);
  Handle fspace(H5Dget_space(dataset), H5Sclose);
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  std::size_t first = 0;  // index of the particle axis
  if (row >= 0) {
    if (dims.empty() || static_cast<hsize_t>(row) >= dims[0])
      throw Error(where + ": frame " + std::to_string(row) + " is past the end of the dataset");
    start[0] = static_cast<hsize_t>(row);
    count[0] = 1;
    first = 1;
  }
  if (first < count.size()) {
    if (n_first > count[first]) throw Error(where + ": dataset holds fewer particles than the frame");
    count[first] = n_first;
  }
  const hsize_t total = product(count);
  if (total == 0) return;
  check_status(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), where,
               "cannot select from dataset (corrupt file?)");
  Handle mspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
  check_status(H5Dread(dataset, memory_type(kind), mspace.get(), fspace.get(), H5P_DEFAULT, out), where,
               "cannot read dataset (wrong type or corrupt file)");
}

}  // namespace kin::formats::h5
