// H5MD reader (layout in h5md_layout.hpp). Reads kin's files and other writers' (ESPResSo,
// MDAnalysis, pyh5md): the first particle group, time-dependent or fixed elements, a box
// given as a vector or a matrix, Lees-Edwards offsets, scalar observables as metadata.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>

#include "backends.hpp"
#include "box_codec.hpp"
#include "h5md_layout.hpp"
#include "hdf5_util.hpp"
#include "kin/error.hpp"
#include "kin/memory.hpp"
#include "kin/number_format.hpp"
#include "vector_names.hpp"

namespace kin::formats {

namespace {

using h5::Handle;
using h5::Kind;

// An element's value dataset, time-dependent (one row per frame) or fixed.
struct Source {
  std::string name;
  Handle value;
  bool timed = false;
  Kind kind = Kind::Real;
  std::vector<std::string> columns;  // frame columns it fills (one, or a vector's components)
  std::vector<std::int64_t> steps;   // timed only
  std::size_t cursor = 0;            // next row to match against a frame's step
};

std::vector<std::string> children(hid_t group) { return h5::link_names(group); }

Kind kind_of_dataset(hid_t ds) {
  Handle type(H5Dget_type(ds), H5Tclose);
  switch (H5Tget_class(type.get())) {
    case H5T_INTEGER: return Kind::Integer;
    case H5T_STRING: return Kind::Text;
    default: return Kind::Real;
  }
}

class H5mdReader : public Reader {
 public:
  H5mdReader(Handle file, std::string name) : Reader(name), file_(std::move(file)), where_(std::move(name)) {
    if (!h5::exists(file_.get(), "h5md")) throw Error(where_ + ": HDF5 file without an h5md group: not H5MD");
    if (!h5::is_group(file_.get(), "particles")) throw Error(where_ + ": H5MD file without particles");
    Handle particles = h5::open_group(file_.get(), "particles", where_);
    const auto groups = children(particles.get());
    if (groups.empty()) throw Error(where_ + ": H5MD file with an empty particles group");
    const std::string gname =
        std::find(groups.begin(), groups.end(), kParticleGroup) != groups.end() ? kParticleGroup : groups.front();
    group_ = h5::open_group(particles.get(), gname, where_);
    read_box_description();
    for (const auto& child : children(group_.get())) {
      if (child == "box" || child == "lees_edwards") continue;
      add_source(group_.get(), child, sources_, true);
    }
    const auto pos =
        std::find_if(sources_.begin(), sources_.end(), [](const Source& s) { return s.name == "position"; });
    clock_ = pos != sources_.end() && pos->timed ? &*pos : nullptr;
    if (clock_ == nullptr) {
      for (Source& s : sources_) {
        if (s.timed) {
          clock_ = &s;
          break;
        }
      }
    }
    if (clock_ == nullptr) throw Error(where_ + ": no time-dependent particle data");
    frames_ = extent(clock_->value.get(), 0, clock_->name);
    steps_ = read_steps(group_.get(), clock_->name);
    times_ = read_times(group_.get(), clock_->name);
    if (h5::is_group(group_.get(), "lees_edwards")) {
      Handle le = h5::open_group(group_.get(), "lees_edwards", where_);
      for (const char* n : {"offset", "shear_rate", "shear_velocity", "direction", "normal"}) {
        if (h5::exists(le.get(), n)) add_source(le.get(), n, le_, false);
      }
    }
    if (h5::is_group(file_.get(), "observables")) {
      Handle obs = h5::open_group(file_.get(), "observables", where_);
      for (const auto& child : children(obs.get())) add_source(obs.get(), child, observables_, false);
    }
  }

  Format format() const override { return Format::H5md; }

  bool read_next(Frame& frame) override {
    if (frame_ >= frames_) return false;
    if (dimension() != 0 && dimension() != dim_) {
      throw Error(where_ + ": the file's box is " + std::to_string(dim_) + "D, but --dim " +
                  std::to_string(dimension()) + " was given");
    }
    frame.clear();
    frame.dim = dim_;
    frame.step = steps_[frame_];
    frame.time = times_[frame_];
    read_box(frame);
    read_particles(frame);
    check_positions(frame);
    if (!has_edges_) {
      // A unit box would put every grain in one cell and wrap them as if periodic.
      box_around_points(frame);
      if (notes_.empty()) notes_.push_back(std::string("no box/edges in the file: ") + kBoxAroundPoints);
    }
    read_observables(frame);
    if (dim_ == 2) normalise_2d(frame.box);
    ++frame_;
    return true;
  }

  // (Reads nothing and cannot fail: the reader's process is sent its skips on lazily,
  // h5md_child_reader.cpp.)
  bool skip_next() override {
    if (frame_ >= frames_) return false;
    ++frame_;
    return true;
  }

 private:
  std::vector<std::int64_t> read_steps(hid_t parent, const std::string& element) {
    Handle g = h5::open_group(parent, element, where_);
    if (!h5::exists(g.get(), "step")) throw Error(where_ + ": " + element + " has no step dataset");
    Handle ds = h5::open_dataset(g.get(), "step", where_);
    const auto dims = h5::dims_of(ds.get());
    const hsize_t rows = extent(h5::open_dataset(g.get(), "value", where_).get(), 0, element);
    std::vector<std::int64_t> steps(rows);
    if (dims.empty()) {  // H5MD's fixed interval form: step = offset + k * interval
      std::int64_t interval = 0;
      h5::read_row(ds.get(), -1, Kind::Integer, 0, &interval, where_);
      std::int64_t offset = 0;
      if (H5Aexists(ds.get(), "offset") > 0) offset = h5::read_int_attribute(ds.get(), "offset", where_)[0];
      for (hsize_t k = 0; k < rows; ++k) steps[k] = offset + static_cast<std::int64_t>(k) * interval;
      return steps;
    }
    if (dims[0] < rows) throw Error(where_ + ": " + element + "/step is shorter than its value");
    read_all(ds.get(), Kind::Integer, rows, steps.data());
    return steps;
  }

  std::vector<double> read_times(hid_t parent, const std::string& element) {
    Handle g = h5::open_group(parent, element, where_);
    std::vector<double> times(frames_, std::numeric_limits<double>::quiet_NaN());
    if (!h5::exists(g.get(), "time")) return times;
    Handle ds = h5::open_dataset(g.get(), "time", where_);
    const auto dims = h5::dims_of(ds.get());
    if (dims.empty()) {
      double interval = 0.0;
      h5::read_row(ds.get(), -1, Kind::Real, 0, &interval, where_);
      for (hsize_t k = 0; k < frames_; ++k) times[k] = static_cast<double>(steps_[k]) * interval;
      return times;
    }
    if (dims[0] < frames_) throw Error(where_ + ": " + element + "/time is shorter than its value");
    read_all(ds.get(), Kind::Real, frames_, times.data());
    return times;
  }

  void read_all(hid_t ds, Kind kind, hsize_t rows, void* out) {
    // First `rows` entries of a 1D dataset.
    h5::check_readable(ds, kind, where_);
    if (h5::dims_of(ds).size() != 1) throw Error(where_ + ": a step or time dataset is not one-dimensional");
    Handle fspace(H5Dget_space(ds), H5Sclose);
    const hsize_t start = 0;
    h5::check_status(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &start, nullptr, &rows, nullptr), where_,
                     "cannot select steps (corrupt file?)");
    Handle mspace(H5Screate_simple(1, &rows, nullptr), H5Sclose);
    if (rows > 0) {
      h5::check_status(H5Dread(ds, h5::memory_type(kind), mspace.get(), fspace.get(), H5P_DEFAULT, out), where_,
                       "cannot read step/time");
    }
  }

  void read_box_description() {
    if (!h5::is_group(group_.get(), "box")) throw Error(where_ + ": particle group without a box");
    box_ = h5::open_group(group_.get(), "box", where_);
    const auto d = h5::read_int_attribute(box_.get(), "dimension", where_ + ": box");
    if (d.size() != 1 || (d[0] != 2 && d[0] != 3)) throw Error(where_ + ": box dimension must be 2 or 3");
    dim_ = static_cast<int>(d[0]);
    const auto boundary = h5::read_string_attribute(box_.get(), "boundary", where_ + ": box");
    if (boundary.size() != static_cast<std::size_t>(dim_))
      throw Error(where_ + ": box boundary needs " + std::to_string(dim_) + " entries");
    for (int a = 0; a < dim_; ++a) periodic_[a] = boundary[a] == "periodic";
    has_edges_ = h5::exists(box_.get(), "edges");
    for (const char* n : {"edges", "offset"}) {
      if (h5::exists(box_.get(), n)) add_source(box_.get(), n, box_sources_, false);
    }
  }

  void add_source(hid_t parent, const std::string& name, std::vector<Source>& out, bool particles) {
    Source s;
    s.name = name;
    if (h5::is_group(parent, name)) {
      Handle g = h5::open_group(parent, name, where_);
      if (!h5::exists(g.get(), "value")) return;  // not an H5MD element
      s.value = h5::open_dataset(g.get(), "value", where_);
      s.timed = true;
      s.steps = read_steps(parent, name);
    } else {
      H5O_type_t type;
      if (!h5::object_type(parent, name, type) || type != H5O_TYPE_DATASET) return;
      s.value = h5::open_dataset(parent, name, where_);
    }
    s.kind = kind_of_dataset(s.value.get());
    // Positions, velocities and forces stored as integers (a lattice written so) are numbers
    // like any: read as reals (HDF5 converts), or every analysis finds "column 'x' is integer".
    if (particles && s.kind == Kind::Integer && (name == "position" || name == "velocity" || name == "force")) {
      s.kind = Kind::Real;
    }
    const auto dims = h5::dims_of(s.value.get());
    if (s.timed && dims.empty()) throw Error(where_ + ": " + name + "/value has no frame axis");
    const std::size_t per = dims.size() - (s.timed ? 1 : 0);  // rank of one frame's value
    if (particles) {
      if (per == 1) {
        // Integer species are LAMMPS-like types; text species (ASE's) stay species.
        s.columns = {name == "species" && s.kind == Kind::Integer ? std::string("type") : name};
      } else if (per == 2) {
        if (dims.back() < 1 || dims.back() > 64) return;
        s.columns = column_names(name, static_cast<int>(dims.back()));
      } else {
        return;  // not per-particle data kin can hold
      }
    }
    out.push_back(std::move(s));
  }

  // Size of a dataset along an axis, checked: a corrupt header must not become a giant
  // allocation or an out-of-range index.
  hsize_t extent(hid_t dataset, std::size_t axis, const std::string& element) const {
    constexpr hsize_t kMax = hsize_t{1} << 31;
    const auto dims = h5::dims_of(dataset);
    if (axis >= dims.size()) throw Error(where_ + ": " + element + " has too few dimensions");
    if (dims[axis] > kMax)
      throw Error(where_ + ": " + element + " claims " + std::to_string(dims[axis]) + " entries (corrupt file?)");
    return dims[axis];
  }

  // The row of a timed source for the current frame: the row with the frame's step (steps
  // increase through a file; usually it is the frame's own row). Never a row of another step:
  // an element sampled at other steps has no data for this frame.
  std::optional<long long> row_for(Source& s) {
    if (!s.timed) return -1;
    const std::int64_t step = steps_[frame_];
    if (frame_ < s.steps.size() && s.steps[frame_] == step) return static_cast<long long>(frame_);
    while (s.cursor < s.steps.size() && s.steps[s.cursor] < step) ++s.cursor;
    if (s.cursor < s.steps.size() && s.steps[s.cursor] == step) return static_cast<long long>(s.cursor);
    // Steps that do not increase (a file of unrelated frames): a search of its own.
    const auto it = std::find(s.steps.begin(), s.steps.end(), step);
    if (it == s.steps.end()) return std::nullopt;
    s.cursor = static_cast<std::size_t>(it - s.steps.begin());
    return static_cast<long long>(s.cursor);
  }

  void read_box(Frame& frame) {
    Box& b = frame.box;
    b.periodic = {periodic_[0], periodic_[1], dim_ == 3 ? periodic_[2] : true};
    std::vector<double> lo(dim_, 0.0);
    for (Source& s : box_sources_) {
      const auto row = row_for(s);
      if (!row) continue;
      const auto dims = h5::dims_of(s.value.get());
      const std::size_t per = dims.size() - (s.timed ? 1 : 0);
      if (s.name == "offset") {
        if (per != 1 || dims.back() != static_cast<hsize_t>(dim_))
          throw Error(where_ + ": box offset has a wrong shape");
        h5::read_row(s.value.get(), *row, Kind::Real, dim_, lo.data(), where_);
        continue;
      }
      if (per == 1 && dims.back() == static_cast<hsize_t>(dim_)) {
        std::vector<double> L(dim_);
        h5::read_row(s.value.get(), *row, Kind::Real, dim_, L.data(), where_);
        edges_ = {L[0], 0, 0, 0, L[1], 0, 0, 0, dim_ == 3 ? L[2] : 1.0};
      } else if (per == 2 && dims.back() == static_cast<hsize_t>(dim_) &&
                 dims[dims.size() - 2] == static_cast<hsize_t>(dim_)) {
        std::vector<double> m(dim_ * dim_);
        h5::read_row(s.value.get(), *row, Kind::Real, dim_, m.data(), where_);
        if (m[1] != 0.0 || (dim_ == 3 && (m[2] != 0.0 || m[5] != 0.0))) {
          throw Error(where_ +
                      ": box edges are not in LAMMPS orientation (first vector along x, second in the xy plane)");
        }
        edges_ = dim_ == 3 ? std::array<double, 9>{m[0], 0, 0, m[3], m[4], 0, m[6], m[7], m[8]}
                           : std::array<double, 9>{m[0], 0, 0, m[2], m[3], 0, 0, 0, 1.0};
      } else {
        throw Error(where_ + ": box edges have a shape that is neither [D] nor [D, D]");
      }
    }
    for (int a = 0; a < dim_; ++a) b.lo[a] = lo[a];
    b.lengths = {edges_[0], edges_[4], edges_[8]};
    b.xy = edges_[3];
    b.xz = edges_[6];
    b.yz = edges_[7];
    for (int a = 0; a < dim_; ++a) {
      if (!(b.lengths[a] > 0.0))
        throw Error(where_ + ": frame " + std::to_string(frame_) + ": box has a zero or negative edge");
    }
    for (const double v : {b.lo[0], b.lo[1], b.lo[2], b.lengths[0], b.lengths[1], b.lengths[2], b.xy, b.xz, b.yz}) {
      if (!std::isfinite(v)) throw Error(where_ + ": frame " + std::to_string(frame_) + ": box is not finite");
    }
    double offset = 0.0, rate = std::numeric_limits<double>::quiet_NaN(), shear_velocity = 0.0;
    bool sheared = false;  // a lees_edwards group with data for this frame
    for (Source& s : le_) {
      const auto row = row_for(s);
      if (!row || s.kind != Kind::Real) continue;
      sheared = true;
      double v = 0.0;
      h5::read_row(s.value.get(), *row, Kind::Real, 0, &v, where_);
      if (s.name == "offset") offset = v;
      if (s.name == "shear_rate") rate = v;
      if (s.name == "shear_velocity") shear_velocity = v;
    }
    // ESPResSo keeps the box orthogonal and the image offset apart.
    if (b.xy == 0.0 && offset != 0.0) b.xy = offset;
    if (sheared) b.set_shear(std::isnan(rate) ? shear_velocity / b.length(1) : rate);
  }

  void read_particles(Frame& frame) {
    // Particle count: ids other than the fill -1 when ids are stored, else the dataset width.
    std::size_t n = 0;
    const auto width = [&](const Source& s) {
      return static_cast<std::size_t>(extent(s.value.get(), s.timed ? 1 : 0, s.name));
    };
    n = width(*clock_);
    std::vector<std::int64_t> ids;
    for (Source& s : sources_) {
      if (s.name != "id" || s.kind != Kind::Integer || s.columns.size() != 1) continue;
      const auto row = row_for(s);
      if (!row) break;
      ids.resize(width(s));
      // Ids for fewer particles than positions would silently drop the rest (the absent ones
      // are marked by -1 in a row as wide as the positions').
      if (ids.size() != n) {
        throw Error(where_ + ": id holds " + std::to_string(ids.size()) + " particles a frame, " + clock_->name + " " +
                    std::to_string(n));
      }
      h5::read_row(s.value.get(), *row, Kind::Integer, ids.size(), ids.data(), where_);
      // Absent particles (a count that changes) fill the end of the row with id -1; a -1
      // before a present particle would drop that particle.
      n = ids.size();
      while (n > 0 && ids[n - 1] == kAbsentId) --n;
      const auto absent = std::find(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(n), kAbsentId);
      if (absent != ids.begin() + static_cast<std::ptrdiff_t>(n)) {
        throw Error(where_ + ": frame " + std::to_string(frame_) + ": particle " +
                    std::to_string(absent - ids.begin()) + " has id -1, which marks an absent particle, among " +
                    "present ones");
      }
      break;
    }
    require_memory(static_cast<double>(n) * static_cast<double>(bytes_per_particle()),
                   where_ + ": frame " + std::to_string(frame_) + " of " + std::to_string(n) + " particles");
    frame.resize(n);
    for (Source& s : sources_) {
      if (std::none_of(s.columns.begin(), s.columns.end(), [&](const std::string& c) { return keeps(c); })) continue;
      const auto row = row_for(s);
      if (!row) {
        throw Error(where_ + ": frame " + std::to_string(frame_) + ": element " + s.name + " has no data for step " +
                    std::to_string(frame.step) + " (its steps are not the position's)");
      }
      if (s.kind == Kind::Text) {
        if (s.columns.size() != 1) continue;
        std::vector<char*> p(n, nullptr);
        h5::read_row(s.value.get(), *row, Kind::Text, n, p.data(), where_);
        frame.add(s.columns[0], ColumnType::Text);
        auto col = frame.text(s.columns[0]);
        for (std::size_t i = 0; i < n; ++i) col[i] = p[i] ? p[i] : "";
        reclaim(p);
        continue;
      }
      const std::size_t k = s.columns.size();
      if (k > 1 && k != static_cast<std::size_t>(dim_) && (s.name == "position" || s.name == "velocity")) {
        throw Error(where_ + ": " + s.name + " has " + std::to_string(k) + " components in a " + std::to_string(dim_) +
                    "D box");
      }
      if (s.kind == Kind::Real) {
        buf_.resize(n * k);
        h5::read_row(s.value.get(), *row, Kind::Real, n, buf_.data(), where_);
        scatter(s, n, buf_, [&](const std::string& c) { return frame.add_real(c); });
      } else {
        ibuf_.resize(n * k);
        h5::read_row(s.value.get(), *row, Kind::Integer, n, ibuf_.data(), where_);
        scatter(s, n, ibuf_, [&](const std::string& c) { return frame.add_integer(c); });
      }
    }
  }

  // What one particle's kept columns take in memory (a frame's columns and the read buffer).
  std::size_t bytes_per_particle() const {
    std::size_t bytes = 0;
    for (const Source& s : sources_) {
      std::size_t kept = 0;
      for (const auto& c : s.columns) kept += keeps(c) ? 1 : 0;
      if (kept > 0) bytes += 8 * (kept + s.columns.size());
    }
    return bytes;
  }

  // Positions are finite, or nothing computed from them means anything.
  void check_positions(const Frame& frame) const {
    for (const char* axis : {"x", "y", "z"}) {
      if (!frame.has(axis)) continue;
      const auto v = frame.real(axis);
      const auto bad = std::find_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); });
      if (bad == v.end()) continue;
      throw Error(where_ + ": frame " + std::to_string(frame_) + ": particle " + std::to_string(bad - v.begin()) +
                  " has position " + axis + " = " + format_number(*bad) + ": positions must be finite numbers");
    }
  }

  // The kept components of a row read whole.
  template <class T, class Add>
  void scatter(const Source& s, std::size_t n, const std::vector<T>& buf, Add add) const {
    const std::size_t k = s.columns.size();
    for (const auto& c : s.columns) {
      if (keeps(c)) add(c);  // all first: adding may move the others
    }
    for (std::size_t c = 0; c < k; ++c) {
      if (!keeps(s.columns[c])) continue;
      auto col = add(s.columns[c]);
      for (std::size_t i = 0; i < n; ++i) col[i] = buf[i * k + c];
    }
  }

  static void reclaim(std::vector<char*>& p) {
    for (char* s : p) {
      if (s) H5free_memory(s);
    }
  }

  void read_observables(Frame& frame) {
    for (Source& s : observables_) {
      const auto dims = h5::dims_of(s.value.get());
      if (dims.size() != (s.timed ? 1u : 0u)) continue;  // scalars only
      const auto row = row_for(s);
      if (!row) continue;
      if (s.kind == Kind::Text) {
        char* p = nullptr;
        h5::read_row(s.value.get(), *row, Kind::Text, 0, &p, where_);
        if (p && *p) frame.meta.set(s.name, std::string(p));
        if (p) H5free_memory(p);
      } else {
        double v = 0.0;
        h5::read_row(s.value.get(), *row, Kind::Real, 0, &v, where_);
        if (!std::isnan(v)) frame.meta.set(s.name, v);
      }
    }
  }

  Handle file_, group_, box_;
  std::string where_;
  std::vector<Source> sources_, box_sources_, le_, observables_;
  Source* clock_ = nullptr;
  std::vector<std::int64_t> steps_;
  std::vector<double> times_;
  std::array<double, 9> edges_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<bool, 3> periodic_{true, true, true};
  int dim_ = 3;
  bool has_edges_ = false;
  hsize_t frames_ = 0;
  hsize_t frame_ = 0;
  std::vector<double> buf_;
  std::vector<std::int64_t> ibuf_;
  std::vector<std::string> notes_;

 public:
  const std::vector<std::string>& notes() const override { return notes_; }
  hsize_t frames() const { return frames_; }
};

Handle open_file(const std::string& path, hid_t fapl, const std::string& name) {
  h5::silence_errors();
  return Handle(h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl), name, "cannot open as HDF5 (corrupt file?)"),
                H5Fclose);
}

}  // namespace

std::uint64_t h5md_frame_count(const Reader& reader) { return dynamic_cast<const H5mdReader&>(reader).frames(); }

std::unique_ptr<Reader> make_h5md_reader(const std::string& path) {
  return std::make_unique<H5mdReader>(open_file(path, H5P_DEFAULT, path), path);
}

std::unique_ptr<Reader> make_h5md_reader_from_memory(std::string bytes, const std::string& name) {
  // The core driver reads an in-memory file image (used by tests and the fuzzer).
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl.get(), 1 << 16, 0);
  H5Pset_file_image(fapl.get(), bytes.data(), bytes.size());
  // The core driver still looks at a file of the given name when one exists: use a name that
  // does not, and `name` for messages.
  static std::atomic<long> counter{0};
  const std::string image =
      "/nonexistent/kin-memory-image-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return std::make_unique<H5mdReader>(open_file(image, fapl.get(), name), name);
}

}  // namespace kin::formats
