#pragma once
// Thin RAII and helpers over the HDF5 C API for the H5MD backend: handles that close
// themselves, attributes, and H5MD time series (step, time, value) appended row by row.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace kin::formats::h5 {

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// Turns off HDF5's own error printing (errors become kin::Error with our context).
void silence_errors();
// check_status for writes: a failure's system reason (ENOSPC, EIO, ...) is named.
void check_write(herr_t status, const std::string& where, const std::string& what);

// Throws kin::Error "<where>: <what>" when id < 0 (or returns the id).
hid_t check(hid_t id, const std::string& where, const std::string& what);
void check_status(herr_t status, const std::string& where, const std::string& what);

// HDF5 1.10 (Debian 12) and 1.12+ spell object info and link iteration differently.
bool object_type(hid_t loc, const std::string& path, H5O_type_t& type);
std::vector<std::string> link_names(hid_t group);  // creation order where tracked, else by name

bool exists(hid_t loc, const std::string& path);
bool is_group(hid_t loc, const std::string& path);
Handle open_group(hid_t loc, const std::string& path, const std::string& where);
// ordered: links keep their creation order (the reader lists columns in that order).
Handle create_group(hid_t loc, const std::string& name, const std::string& where, bool ordered = false);
Handle creation_plist(hid_t cls, bool ordered);
Handle open_dataset(hid_t loc, const std::string& path, const std::string& where);
std::vector<hsize_t> dims_of(hid_t dataset);

void write_attribute(hid_t loc, const std::string& name, const std::vector<int>& values);
void write_attribute(hid_t loc, const std::string& name, const std::string& value);
void write_attribute(hid_t loc, const std::string& name, const std::vector<std::string>& values);
std::vector<std::int64_t> read_int_attribute(hid_t loc, const std::string& name, const std::string& where);
std::vector<std::string> read_string_attribute(hid_t loc, const std::string& name, const std::string& where);

// The type a value dataset holds in memory.
enum class Kind { Real, Integer, Text };
hid_t memory_type(Kind kind);  // the caller must not close it (text: a cached vlen type)

// An H5MD time-dependent element: group with step, time and value [frame, shape...], chunked,
// shuffled and deflated, created with `rows` rows of fill already written (for a series that
// starts after the first frame). shape[0] may grow when `particles` is set.
class Series {
 public:
  Series(hid_t parent, const std::string& name, Kind kind, std::vector<hsize_t> shape, bool particles,
         const std::string& where);
  // Appends one row: data holds prod(shape) values of the series' kind (const char* for text).
  void append(std::int64_t step, double time, const void* data, std::vector<hsize_t> shape);
  std::size_t rows() const { return rows_; }
  Kind kind() const { return kind_; }
  void fill_rows(const std::vector<std::int64_t>& steps, const std::vector<double>& times);

 private:
  Handle group_, step_, time_, value_;
  Kind kind_;
  std::vector<hsize_t> shape_;
  bool particles_;
  std::size_t rows_ = 0;
  std::string where_;
};

// Throws unless the dataset's type can be read as kind (numbers: integer or float; text:
// variable-length strings).
void check_readable(hid_t dataset, Kind kind, const std::string& where);

// Reads row `row` of a value dataset [frame, shape...] (or the whole dataset when it is
// time-independent, row < 0) into out, converting to the requested kind.
void read_row(hid_t dataset, long long row, Kind kind, hsize_t n_first, void* out, const std::string& where);

}  // namespace kin::formats::h5
