// H5MD writer (layout in h5md_layout.hpp): chunked, compressed, appended frame by frame, the
// file written under a temporary name and renamed into place by close().
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>

#include "backends.hpp"
#include "box_codec.hpp"
#include "byte_sink.hpp"
#include "h5md_layout.hpp"
#include "hdf5_util.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

namespace {

using h5::Handle;
using h5::Kind;
using h5::Series;

Kind kind_of(ColumnType t) {
  switch (t) {
    case ColumnType::Integer: return Kind::Integer;
    case ColumnType::Real: return Kind::Real;
    case ColumnType::Text: return Kind::Text;
  }
  return Kind::Real;
}

// One element written per frame: a vector of columns gathered into [N, k], or one column.
struct Element {
  std::string name;
  std::vector<std::string> columns;
  Kind kind;
  std::unique_ptr<Series> series;
};

class H5mdWriter : public Writer {
 public:
  explicit H5mdWriter(const std::string& path) : file_(path), path_(path) {
    if (path == "-") throw Error("H5MD needs a seekable file: it cannot be written to stdout");
    if (file_.direct())
      throw Error(path + ": H5MD needs a regular file (HDF5 seeks in it), and this is " + file_.kind());
    h5::silence_errors();
    errno = 0;
    const hid_t created = H5Fcreate(file_.temp_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (created < 0) {
      throw FileError(path_ + ": cannot create the file" +
                      (errno != 0 ? std::string(": ") + std::strerror(errno) : ""));
    }
    h5_ = Handle(created, H5Fclose);
    file_.carry_over_mode();
    Handle h5md = h5::create_group(h5_.get(), "h5md", path_);
    h5::write_attribute(h5md.get(), "version", std::vector<int>{1, 1});
    Handle author = h5::create_group(h5md.get(), "author", path_);
    const char* user = std::getenv("USER");
    h5::write_attribute(author.get(), "name", std::string(user && *user ? user : "unknown"));
    Handle creator = h5::create_group(h5md.get(), "creator", path_);
    h5::write_attribute(creator.get(), "name", std::string("kin"));
    h5::write_attribute(creator.get(), "version", std::string(KIN_VERSION));
    Handle particles = h5::create_group(h5_.get(), "particles", path_);
    group_ = h5::create_group(particles.get(), kParticleGroup, path_, true);
    observables_ = h5::create_group(h5_.get(), "observables", path_, true);
  }

  void write_next(const Frame& f) override {
    if (frames_ == 0) start(f);
    check_same_layout(f);
    write_box(f);
    write_particles(f);
    write_observables(f);
    steps_.push_back(f.step);
    times_.push_back(f.time);
    ++frames_;
  }

  void close() override {
    if (frames_ == 0) throw Error(path_ + ": no frames to write");
    errno = 0;
    h5::check_write(H5Fflush(h5_.get(), H5F_SCOPE_GLOBAL), path_, "cannot write the file");
    group_.reset();
    observables_.reset();
    box_.reset();
    edges_.reset();
    offset_.reset();
    le_.reset();
    le_series_.clear();
    elements_.clear();
    obs_.clear();
    errno = 0;
    h5::check_write(H5Fclose(h5_.get()), path_, "cannot close the file");
    h5_ = Handle();
    file_.commit();
  }

 private:
  void start(const Frame& f) {
    dim_ = f.dim;
    box_ = h5::create_group(group_.get(), "box", path_);
    h5::write_attribute(box_.get(), "dimension", std::vector<int>{dim_});
    std::vector<std::string> boundary;
    for (int a = 0; a < dim_; ++a) boundary.push_back(f.box.periodic[a] ? "periodic" : "none");
    h5::write_attribute(box_.get(), "boundary", boundary);
    periodic_ = f.box.periodic;
    const auto d = static_cast<hsize_t>(dim_);
    offset_ = std::make_unique<Series>(box_.get(), "offset", Kind::Real, std::vector<hsize_t>{d}, false, path_);

    // Elements: vectors first where all their columns exist, then the scalars.
    std::vector<std::string> used;
    for (const auto& v : kVectorElements) {
      std::vector<std::string> cols(v.columns.begin(), v.columns.begin() + dim_);
      const bool all = std::all_of(cols.begin(), cols.end(), [&](const std::string& c) { return f.has(c); });
      if (!all) continue;
      const ColumnType t = f.column(cols[0]).type();
      if (t == ColumnType::Text ||
          !std::all_of(cols.begin(), cols.end(), [&](const std::string& c) { return f.column(c).type() == t; })) {
        continue;
      }
      elements_.push_back({v.element, cols, kind_of(t), nullptr});
      used.insert(used.end(), cols.begin(), cols.end());
    }
    for (const Column& c : f.columns()) {
      if (std::find(used.begin(), used.end(), c.name) != used.end()) continue;
      const std::string name = c.type() == ColumnType::Text ? c.name : scalar_element(c.name);
      if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "box" ||
          name == "lees_edwards" ||
          std::any_of(elements_.begin(), elements_.end(), [&](const Element& e) { return e.name == name; })) {
        throw Error(path_ + ": column '" + c.name + "' cannot be stored as an H5MD element of that name");
      }
      elements_.push_back({name, {c.name}, kind_of(c.type()), nullptr});
    }
    // Order of columns as a frame would list them: id, type, positions... keep creation in
    // the frame's order so the reader finds them in the same order.
    std::stable_sort(elements_.begin(), elements_.end(), [&](const Element& a, const Element& b) {
      return *f.index_of(a.columns[0]) < *f.index_of(b.columns[0]);
    });
    for (Element& e : elements_) {
      std::vector<hsize_t> shape{static_cast<hsize_t>(f.size())};
      if (e.columns.size() > 1) shape.push_back(e.columns.size());
      e.series = std::make_unique<Series>(group_.get(), e.name, e.kind, shape, true, path_);
    }
    columns_.clear();
    for (const Column& c : f.columns()) columns_.push_back(c.name);
  }

  void check_same_layout(const Frame& f) const {
    if (f.dim != dim_)
      throw Error(path_ + ": frame " + std::to_string(frames_) + " is " + std::to_string(f.dim) + "D, the file " +
                  std::to_string(dim_) + "D");
    std::vector<std::string> cols;
    for (const Column& c : f.columns()) cols.push_back(c.name);
    if (cols != columns_) {
      throw Error(path_ + ": frame " + std::to_string(frames_) +
                  " has other columns than the first frame; "
                  "H5MD elements are fixed by the first frame");
    }
    if (f.box.periodic != periodic_)
      throw Error(path_ + ": boundary flags changed at frame " + std::to_string(frames_));
    for (const Element& e : elements_) {
      if (f.column(e.columns[0]).type() != ColumnType::Text && kind_of(f.column(e.columns[0]).type()) != e.kind) {
        throw Error(path_ + ": column '" + e.columns[0] + "' changed type at frame " + std::to_string(frames_));
      }
    }
  }

  std::vector<double> edge_row(const Box& b, bool matrix) const {
    const Vec3& L = b.lengths;
    if (!matrix) return {L.begin(), L.begin() + dim_};
    const auto e = b.edges();
    std::vector<double> m;
    for (int r = 0; r < dim_; ++r) {
      for (int c = 0; c < dim_; ++c) m.push_back(r == c ? L[r] : e[r][c]);
    }
    return m;
  }

  void write_box(const Frame& f) {
    const Box& b = f.box;
    const auto d = static_cast<hsize_t>(dim_);
    if (!edges_ || (b.triclinic() && !edges_matrix_)) {
      // Created at the first frame, or turned into a matrix at the first tilted frame (the
      // rows written so far become diagonal matrices).
      const bool matrix = b.triclinic();
      if (edges_) {
        edges_.reset();
        H5Ldelete(box_.get(), "edges", H5P_DEFAULT);
      }
      edges_ = std::make_unique<Series>(box_.get(), "edges", Kind::Real,
                                        matrix ? std::vector<hsize_t>{d, d} : std::vector<hsize_t>{d}, false, path_);
      edges_matrix_ = matrix;
      for (std::size_t k = 0; k < past_boxes_.size(); ++k) {
        edges_->append(steps_[k], times_[k], edge_row(past_boxes_[k], matrix).data(), edges_shape());
      }
    }
    edges_->append(f.step, f.time, edge_row(b, edges_matrix_).data(), edges_shape());
    offset_->append(f.step, f.time, b.lo.data(), {d});
    past_boxes_.push_back(b);

    if (b.lees_edwards() && !le_) {
      le_ = h5::create_group(group_.get(), "lees_edwards", path_);
      for (const auto& [name, kind] : std::vector<std::pair<const char*, Kind>>{{"offset", Kind::Real},
                                                                                {"direction", Kind::Integer},
                                                                                {"normal", Kind::Integer},
                                                                                {"shear_velocity", Kind::Real},
                                                                                {"shear_rate", Kind::Real}}) {
        le_series_.emplace_back(std::make_unique<Series>(le_.get(), name, kind, std::vector<hsize_t>{}, false, path_));
      }
    }
    // Only the sheared frames have a row (their own step): a static box has no Lees-Edwards
    // offset, and a reader matches rows by step.
    if (b.lees_edwards()) append_le(f.step, f.time, b);
  }

  void append_le(std::int64_t step, double time, const Box& b) {
    const double offset = b.xy, shear_velocity = b.shear_velocity(), rate = b.shear_rate;
    const std::int64_t direction = 0, normal = 1;
    le_series_[0]->append(step, time, &offset, {});
    le_series_[1]->append(step, time, &direction, {});
    le_series_[2]->append(step, time, &normal, {});
    le_series_[3]->append(step, time, &shear_velocity, {});
    le_series_[4]->append(step, time, &rate, {});
  }

  std::vector<hsize_t> edges_shape() const {
    const auto d = static_cast<hsize_t>(dim_);
    return edges_matrix_ ? std::vector<hsize_t>{d, d} : std::vector<hsize_t>{d};
  }

  void write_particles(const Frame& f) {
    const std::size_t n = f.size();
    if (n != n0_ && frames_ > 0 && !f.has("id")) {
      throw Error(path_ + ": the number of particles changes (frame " + std::to_string(frames_) +
                  ") and there is no id column to mark the absent ones");
    }
    if (frames_ == 0) n0_ = n;
    if (f.has("id") && f.column("id").type() == ColumnType::Integer) {
      const auto ids = f.integer("id");
      const auto absent = std::find(ids.begin(), ids.end(), kAbsentId);
      if (absent != ids.end()) {
        throw Error(path_ + ": frame " + std::to_string(frames_) + ": particle " +
                    std::to_string(absent - ids.begin()) + " has id -1, which H5MD files keep for absent particles");
      }
    }
    for (Element& e : elements_) {
      std::vector<hsize_t> shape{static_cast<hsize_t>(n)};
      if (e.columns.size() > 1) shape.push_back(e.columns.size());
      const std::size_t k = e.columns.size();
      if (e.kind == Kind::Real) {
        gather(f, e, k, real_buf_, [&](const std::string& c) { return f.real(c); });
        e.series->append(f.step, f.time, real_buf_.data(), shape);
      } else if (e.kind == Kind::Integer) {
        gather(f, e, k, int_buf_, [&](const std::string& c) { return f.integer(c); });
        e.series->append(f.step, f.time, int_buf_.data(), shape);
      } else {
        const auto t = f.text(e.columns[0]);
        text_buf_.resize(n);
        for (std::size_t i = 0; i < n; ++i) text_buf_[i] = t[i].c_str();
        e.series->append(f.step, f.time, text_buf_.data(), shape);
      }
    }
  }

  template <class T, class Get>
  static void gather(const Frame& f, const Element& e, std::size_t k, std::vector<T>& buf, Get get) {
    const std::size_t n = f.size();
    buf.resize(n * k);
    for (std::size_t c = 0; c < k; ++c) {
      const auto col = get(e.columns[c]);
      for (std::size_t i = 0; i < n; ++i) buf[i * k + c] = col[i];
    }
  }

  void write_observables(const Frame& f) {
    for (const auto& [key, value] : f.meta.entries()) {
      if (key.empty() || key.find('/') != std::string::npos || key == ".") {
        throw Error(path_ + ": metadata key '" + key + "' cannot be an H5MD observable");
      }
      auto it = obs_.find(key);
      const auto number = parse_double(value);
      const bool numeric = number.has_value();
      if (it == obs_.end()) {
        auto s = std::make_unique<Series>(observables_.get(), key, numeric ? Kind::Real : Kind::Text,
                                          std::vector<hsize_t>{}, false, path_);
        if (frames_ > 0) s->fill_rows(steps_, times_);
        it = obs_.emplace(key, std::move(s)).first;
        obs_order_.push_back(key);
      }
      Series& s = *it->second;
      if (s.kind() == Kind::Real) {
        if (!numeric) throw Error(path_ + ": metadata '" + key + "' was a number and is now '" + value + "'");
        s.append(f.step, f.time, &*number, {});
      } else {
        const char* p = value.c_str();
        s.append(f.step, f.time, &p, {});
      }
    }
    // Keys this frame lacks get the fill value.
    for (const auto& key : obs_order_) {
      if (f.meta.has(key)) continue;
      Series& s = *obs_[key];
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const char* empty = "";
      s.append(f.step, f.time, s.kind() == Kind::Real ? static_cast<const void*>(&nan) : &empty, {});
    }
  }

  AtomicFile file_;
  std::string path_;
  Handle h5_, group_, observables_, box_, le_;
  std::unique_ptr<Series> edges_, offset_;
  bool edges_matrix_ = false;
  std::vector<std::unique_ptr<Series>> le_series_;
  std::vector<Element> elements_;
  std::map<std::string, std::unique_ptr<Series>> obs_;
  std::vector<std::string> obs_order_;
  std::vector<std::string> columns_;
  std::vector<std::int64_t> steps_;
  std::vector<double> times_;
  std::vector<Box> past_boxes_;
  std::array<bool, 3> periodic_{};
  int dim_ = 3;
  std::size_t n0_ = 0;
  std::int64_t frames_ = 0;
  std::vector<double> real_buf_;
  std::vector<std::int64_t> int_buf_;
  std::vector<const char*> text_buf_;
};

}  // namespace

std::unique_ptr<Writer> make_h5md_writer(const std::string& path) { return std::make_unique<H5mdWriter>(path); }

}  // namespace kin::formats
