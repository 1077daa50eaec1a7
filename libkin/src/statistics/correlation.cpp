// The correlation's table: along y, the numerator sum at each separation and the sum of v_i^2
// (exact) beside C and its length; the map, each offset's sum of per-frame correlations and the
// sums of the frames' edge vectors beside C, the offsets and the lengths.
#include "kin/statistics/correlation.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "kin/defaults.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

std::string grid_text(const CorrelationMap::State& s) {
  std::vector<std::string> n{std::to_string(s.n[0]), std::to_string(s.n[1])};
  if (s.dim == 3) n.push_back(std::to_string(s.n[2]));
  return join(n, 'x');
}

}  // namespace

CorrelationStatistic::CorrelationStatistic(CorrelationSettings settings) : settings_(std::move(settings)) {}

CorrelationStatistic::~CorrelationStatistic() = default;

void CorrelationStatistic::reset() {
  frames_ = 0;
  set_part(std::nullopt);
  if (along_) along_->reset();
  if (map_) {
    // The same grid again: a map fixes it on its first frame.
    const std::array<int, 3> cells{map_->nx(), map_->ny(), map_->dim() == 3 ? map_->nz() : 0};
    map_ = std::make_unique<CorrelationMap>(settings_.spacing * diameter_, settings_.width * diameter_, cells);
  }
}

// Past half the box height a periodic box's C along y is that of the image coming back
// (C(19.5 d) = -0.02 in a box 12.6 d high) and ell would integrate it. (The map's lengths stop at
// half of each edge by themselves: its grid holds one box.)
void CorrelationStatistic::start(const Frame& frame) {
  diameter_ = resolve_diameter(frame, settings_.diameter).value;
  dimension_ = frame.dim;
  frame.box.require_shear_axes();
  const double d = diameter_;
  if (settings_.map) {
    int given = 0;
    for (const int n : settings_.grid_cells) given += n > 0;
    if (given > 0 && given != frame.dim) {
      throw UsageError("--grid-cells gives " + std::to_string(given) + " counts for " + std::to_string(frame.dim) +
                       "D frames");
    }
    map_ = std::make_unique<CorrelationMap>(settings_.spacing * d, settings_.width * d, settings_.grid_cells);
    return;
  }
  double& max = settings_.max;
  if (frame.box.periodic[1]) {
    const double half = frame.box.length(1) / 2.0 / d;
    if (max > half) {
      if (!settings_.default_max) {
        throw UsageError("--max " + readable(max) + " d is past half the box (Ly/2 = " + readable(half) +
                         " d): beyond it C is that of the periodic image");
      }
      if (settings_.part_of_split_run) {
        throw UsageError("--max: the default " + readable(max) + " d is past half this part's box (Ly/2 = " +
                         readable(half) + " d): give every part of a --shard run the same --max");
      }
      const double last = std::floor(half / settings_.step * (1.0 + 1e-12)) * settings_.step;  // on the steps' grid
      max_cut_ = "the default " + readable(max) + " d cut to " + readable(last) +
                 " d, within Ly/2 = " + readable(half) + " d (ell integrates C from 0 to it)";
      max = last;
    }
  }
  std::vector<double> deltas;
  for (double x = 0.0; x <= max * (1.0 + 1e-12); x += settings_.step) {
    deltas_.push_back(x);
    deltas.push_back(x * d);
  }
  if (deltas.size() < 2) throw UsageError("--step is larger than --max: one separation only");
  along_.emplace(deltas, settings_.width * d);
}

void CorrelationStatistic::add(const Frame& frame) {
  if (!frame.has(settings_.column)) throw Error("no column '" + settings_.column + "'");
  if (!along_ && !map_) start(frame);
  if (dimension_ == 0) dimension_ = frame.dim;  // (a table along y does not say it)
  if (frame.dim != dimension_) {
    throw Error("the frame is " + std::to_string(frame.dim) + "D, the first was " + std::to_string(dimension_) + "D");
  }
  frame.box.require_shear_axes();  // C along y is along the gradient of kin's shear
  if (map_) {
    map_->add(frame, settings_.column);
  } else {
    along_->add(frame, settings_.column);
  }
  ++frames_;
}

std::vector<double> CorrelationStatistic::correlation() const {
  return along_ ? along_->correlation() : std::vector<double>{};
}

Table CorrelationStatistic::table() const {
  Table t;
  set_meta(t, "statistic", std::string(kName));
  write_part(t);
  set_meta(t, "column", settings_.column);
  set_meta(t, "diameter", diameter_);
  set_meta(t, "coarse_graining", settings_.width);
  set_meta(t, "max", settings_.max);
  if (!max_cut_.empty()) set_meta(t, "max_cut", max_cut_);
  set_meta(t, "frames", frames_);
  const double d = diameter_;
  if (settings_.map) {
    if (!map_) throw Error("a correlation map of no frame");
    const auto s = map_->state();
    const bool three = s.dim == 3;
    set_meta(t, "grid", grid_text(s));
    set_meta(t, "grid_spacing", settings_.spacing);
    set_meta(t, "ell_x", map_->length_x(settings_.max * d) / d);
    set_meta(t, "ell_y", map_->length_y(settings_.max * d) / d);
    if (three) set_meta(t, "ell_z", map_->length_z(settings_.max * d) / d);
    std::vector<double> edges;
    for (const auto& row : s.edges) edges.insert(edges.end(), std::begin(row), std::end(row));
    set_meta(t, "edge_sums", join(edges, ' '));
    auto& ci = t.add_integer("i");
    auto& cj = t.add_integer("j");
    std::vector<std::int64_t>* ck = three ? &t.add_integer("k") : nullptr;
    auto& dx = t.add_real("dx");
    auto& dy = t.add_real("dy");
    std::vector<double>* dz = three ? &t.add_real("dz") : nullptr;
    auto& c = t.add_real("C");
    auto& c_sum = t.add_real("C_sum");
    // Offsets from -n/2 to n/2 - 1 along each grid axis, so that gnuplot draws the map centred.
    const int nx = s.n[0], ny = s.n[1], nz = s.n[2];
    for (int k = -nz / 2; k < nz - nz / 2; ++k) {
      for (int j = -ny / 2; j < ny - ny / 2; ++j) {
        for (int i = -nx / 2; i < nx - nx / 2; ++i) {
          const Vec3 o = map_->offset(i, j, k);
          ci.push_back(i);
          cj.push_back(j);
          if (three) ck->push_back(k);
          dx.push_back(o[0] / d);
          dy.push_back(o[1] / d);
          if (three) dz->push_back(o[2] / d);
          const auto cell = static_cast<std::size_t>((((k + nz) % nz) * ny + (j + ny) % ny) * nx + (i + nx) % nx);
          c.push_back(map_->at(i, j, k));
          c_sum.push_back(s.sum[cell]);
        }
      }
    }
    return t;
  }
  if (!along_) throw Error("a correlation of no frame");
  const auto c = along_->correlation();
  set_meta(t, "grains", along_->grains());
  set_meta(t, "ell", integrate(deltas_, c));
  set_meta(t, "denominator", along_->denominator());
  auto& delta = t.add_real("delta");
  auto& cc = t.add_real("C");
  auto& c_sum = t.add_real("C_sum");
  for (std::size_t k = 0; k < c.size(); ++k) {
    delta.push_back(deltas_[k]);
    cc.push_back(c[k]);
    c_sum.push_back(along_->numerator()[k]);
  }
  return t;
}

std::unique_ptr<Statistic> CorrelationStatistic::from_table(const Table& t) {
  CorrelationSettings settings;
  settings.column = t.meta_text("column");
  settings.width = t.meta_number("coarse_graining");
  settings.max = t.meta_number("max");
  settings.map = t.meta.has("grid");
  settings.diameter = t.meta_number("diameter");
  if (settings.map) settings.spacing = t.meta_number("grid_spacing");
  auto r = std::make_unique<CorrelationStatistic>(settings);
  r->diameter_ = *settings.diameter;
  if (const auto* cut = t.meta.find("max_cut")) r->max_cut_ = *cut;
  r->frames_ = static_cast<std::int64_t>(t.meta_number("frames"));
  r->read_part(t);
  if (r->part() && r->part()->frames() != r->frames_) {
    throw Error("frames=" + std::to_string(r->frames_) + ", but its part record holds " +
                std::to_string(r->part()->frames()) + " frames");
  }
  const double d = r->diameter_;
  if (settings.map) {
    CorrelationMap::State s;
    s.dim = t.has("k") ? 3 : 2;
    std::stringstream grid(t.meta_text("grid"));
    std::string item;
    for (int a = 0; std::getline(grid, item, 'x'); ++a) {
      const auto v = parse_int(item);
      if (a > 2 || !v || *v < 1) throw Error("grid '" + t.meta_text("grid") + "' is not NXxNY(xNZ)");
      s.n[a] = static_cast<int>(*v);
    }
    std::stringstream edges(t.meta_text("edge_sums"));
    for (auto& row : s.edges) {
      for (double& e : row) {
        std::string word;
        edges >> word;
        const auto v = parse_double(word);
        if (!v) throw Error("edge_sums is not 9 numbers");
        e = *v;
      }
    }
    s.frames = r->frames_;
    const std::size_t cells = static_cast<std::size_t>(s.n[0]) * s.n[1] * s.n[2];
    s.sum.assign(cells, 0.0);
    const auto ii = t.integer("i"), jj = t.integer("j");
    const auto kk = s.dim == 3 ? std::vector<std::int64_t>(t.integer("k").begin(), t.integer("k").end())
                               : std::vector<std::int64_t>(ii.size(), 0);
    const auto sums = t.numbers("C_sum");
    if (sums.size() != cells) throw Error("the map has " + std::to_string(sums.size()) + " rows for its grid's cells");
    for (std::size_t row = 0; row < sums.size(); ++row) {
      const auto wrap = [](std::int64_t v, int n) { return static_cast<std::size_t>(((v % n) + n) % n); };
      const std::size_t c = (wrap(kk[row], s.n[2]) * s.n[1] + wrap(jj[row], s.n[1])) * s.n[0] + wrap(ii[row], s.n[0]);
      s.sum[c] = sums[row];
    }
    r->dimension_ = s.dim;
    r->map_ = CorrelationMap::from_state(settings.spacing * d, settings.width * d, std::move(s));
    return r;
  }
  r->deltas_ = t.numbers("delta");
  std::vector<double> deltas = r->deltas_;
  for (double& x : deltas) x *= d;
  r->along_ = CorrelationAlongY::from_sums(deltas, settings.width * d, t.numbers("C_sum"), t.meta_number("denominator"),
                                           r->frames_, static_cast<std::int64_t>(t.meta_number("grains")));
  return r;
}

void CorrelationStatistic::merge(const Statistic& other) {
  const auto& o = same_statistic<CorrelationStatistic>(*this, other);
  const auto& mine = settings_;
  const auto& theirs = o.settings_;
  require_same("the kind of table", std::string(theirs.map ? "a map" : "C along y"),
               std::string(mine.map ? "a map" : "C along y"));
  require_same("column", theirs.column, mine.column);
  require_same("diameter", format_number(o.diameter_), format_number(diameter_));
  require_same("coarse_graining", format_number(theirs.width), format_number(mine.width));
  if (theirs.max != mine.max && (!o.max_cut_.empty() || !max_cut_.empty())) {
    throw Error("max differs: " + format_number(theirs.max) + " here, " + format_number(mine.max) +
                " in the first table (the default --max was cut to each part's half box: give every part the same "
                "--max)");
  }
  require_same("max", format_number(theirs.max), format_number(mine.max));
  if (mine.map) {
    require_same("grid_spacing", format_number(theirs.spacing), format_number(mine.spacing));
    if (!map_ || !o.map_) throw Error("a correlation map of no frame");
    if (o.map_->nx() != map_->nx() || o.map_->ny() != map_->ny() || o.map_->nz() != map_->nz()) {
      throw Error("grid differs: " + grid_text(o.map_->state()) + " here, " + grid_text(map_->state()) +
                  " in the first table (the parts' first frames differ in size: give every part the same "
                  "kin-corr --grid-cells)");
    }
    map_->merge(*o.map_);
  } else {
    if (!along_ || !o.along_) throw Error("a correlation of no frame");
    require_same("separations", join(o.deltas_), join(deltas_));
    along_->merge(*o.along_);
  }
  merge_part(o);
  frames_ += o.frames_;
}

}  // namespace kin
