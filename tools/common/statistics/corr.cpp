// kin-corr's table: along y, the numerator sum at each separation and the sum of v_i^2 (exact)
// beside C and its length; the map, each offset's sum of per-frame correlations and the sums
// of the frames' edge vectors beside C, the offsets and the lengths.
#include <sstream>

#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

namespace {

std::string grid_text(const CorrelationMap::State& s) {
  std::vector<std::string> n{std::to_string(s.n[0]), std::to_string(s.n[1])};
  if (s.dim == 3) n.push_back(std::to_string(s.n[2]));
  return join(n, 'x');
}

}  // namespace

void CorrResult::write(TableWriter& table) const {
  write_part(table, part);
  table.meta("column", column);
  table.meta("diameter", diameter);
  table.meta("coarse_graining", width);
  table.meta("max", max);
  if (!max_cut.empty()) table.meta("max_cut", max_cut);
  table.meta("frames", frames);
  const double d = diameter;
  if (map) {
    const auto s = map->state();
    const bool three = s.dim == 3;
    table.meta("grid", grid_text(s));
    table.meta("grid_spacing", spacing);
    table.meta("ell_x", map->length_x(max * d) / d);
    table.meta("ell_y", map->length_y(max * d) / d);
    if (three) table.meta("ell_z", map->length_z(max * d) / d);
    std::vector<double> edges;
    for (const auto& row : s.edges) edges.insert(edges.end(), std::begin(row), std::end(row));
    table.meta("edge_sums", join(edges, ' '));
    std::vector<std::pair<std::string, ColumnType>> names;
    for (const char* n : {"i", "j", "k"}) {
      if (three || n[0] != 'k') names.emplace_back(n, ColumnType::Integer);
    }
    for (const char* n : {"dx", "dy", "dz"}) {
      if (three || n[1] != 'z') names.emplace_back(n, ColumnType::Real);
    }
    names.emplace_back("C", ColumnType::Real);
    names.emplace_back("C_sum", ColumnType::Real);
    table.columns(names);
    // Offsets from -n/2 to n/2 - 1 along each grid axis, so that gnuplot draws the map centred.
    const int nx = s.n[0], ny = s.n[1], nz = s.n[2];
    for (int k = -nz / 2; k < nz - nz / 2; ++k) {
      for (int j = -ny / 2; j < ny - ny / 2; ++j) {
        for (int i = -nx / 2; i < nx - nx / 2; ++i) {
          const Vec3 o = map->offset(i, j, k);
          table.cell(std::int64_t{i}).cell(std::int64_t{j});
          if (three) table.cell(std::int64_t{k});
          table.cell(o[0] / d).cell(o[1] / d);
          if (three) table.cell(o[2] / d);
          const auto cell = static_cast<std::size_t>((((k + nz) % nz) * ny + (j + ny) % ny) * nx + (i + nx) % nx);
          table.cell(map->at(i, j, k)).cell(s.sum[cell]);
          table.end_row();
        }
      }
    }
    return;
  }
  const auto c = along->correlation();
  table.meta("grains", along->grains());
  table.meta("ell", integrate(along->deltas(), c));
  table.meta("denominator", along->denominator());
  table.columns({{"delta", ColumnType::Real}, {"C", ColumnType::Real}, {"C_sum", ColumnType::Real}});
  for (std::size_t k = 0; k < c.size(); ++k) {
    table.cell(along->deltas()[k]).cell(c[k]).cell(along->numerator()[k]);
    table.end_row();
  }
}

CorrResult CorrResult::read(const Table& t) {
  CorrResult r;
  r.column = t.meta_text("column");
  r.diameter = t.meta_number("diameter");
  r.width = t.meta_number("coarse_graining");
  r.max = t.meta_number("max");
  if (const auto* cut = t.meta.find("max_cut")) r.max_cut = *cut;
  r.frames = static_cast<std::int64_t>(t.meta_number("frames"));
  r.part = read_part(t);
  if (r.part && r.part->frames() != r.frames) {
    throw Error("frames=" + std::to_string(r.frames) + ", but its part record holds " +
                std::to_string(r.part->frames()) + " frames");
  }
  if (t.meta.has("grid")) {
    r.spacing = t.meta_number("grid_spacing");
    CorrelationMap::State s;
    s.dim = t.has("k") ? 3 : 2;
    std::stringstream grid(t.meta_text("grid"));
    std::string part;
    for (int a = 0; std::getline(grid, part, 'x'); ++a) {
      const auto v = parse_int(part);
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
    s.frames = r.frames;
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
    r.map = CorrelationMap::from_state(r.spacing * r.diameter, r.width * r.diameter, std::move(s));
    return r;
  }
  r.along = CorrelationAlongY::from_sums(t.numbers("delta"), r.width, t.numbers("C_sum"), t.meta_number("denominator"),
                                         r.frames, static_cast<std::int64_t>(t.meta_number("grains")));
  return r;
}

void CorrResult::merge(const CorrResult& o) {
  require_same("the kind of table", std::string(o.map ? "a map" : "C along y"),
               std::string(map ? "a map" : "C along y"));
  require_same("column", o.column, column);
  require_same("diameter", format_number(o.diameter), format_number(diameter));
  require_same("coarse_graining", format_number(o.width), format_number(width));
  if (o.max != max && (!o.max_cut.empty() || !max_cut.empty())) {
    throw Error("max differs: " + format_number(o.max) + " here, " + format_number(max) +
                " in the first table (the default --max was cut to each part's half box: give every part the same "
                "--max)");
  }
  require_same("max", format_number(o.max), format_number(max));
  if (map) {
    require_same("grid_spacing", format_number(o.spacing), format_number(spacing));
    if (o.map->nx() != map->nx() || o.map->ny() != map->ny() || o.map->nz() != map->nz()) {
      throw Error("grid differs: " + grid_text(o.map->state()) + " here, " + grid_text(map->state()) +
                  " in the first table (the parts' first frames differ in size: give every part the same "
                  "kin-corr --grid-cells)");
    }
    map->merge(*o.map);
  } else {
    require_same("separations", join(o.along->deltas()), join(along->deltas()));
    along->merge(*o.along);
  }
  merge_parts(part, o.part);
  frames += o.frames;
}

}  // namespace kin::tools
