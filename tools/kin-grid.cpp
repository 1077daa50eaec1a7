// kin-grid: a column averaged on a regular grid over the box, for pictures (gnuplot "with
// image", ParaView).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/table.hpp"
#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/formats/vtk_image.hpp"
#include "kin/grid_average.hpp"
#include "kin/number_format.hpp"

namespace {

// --slab AXIS=A:B (x, y or z), in d.
kin::Slab parse_slab(const std::string& text) {
  const auto colon = text.find(':');
  if (text.size() > 2 && text[1] == '=' && std::string_view("xyz").find(text[0]) != std::string_view::npos &&
      colon != std::string::npos) {
    const auto a = kin::parse_double(text.substr(2, colon - 2)), b = kin::parse_double(text.substr(colon + 1));
    if (a && b && std::isfinite(*a) && std::isfinite(*b) && *a < *b) {
      return {static_cast<int>(std::string_view("xyz").find(text[0])), *a, *b};
    }
  }
  throw CLI::ValidationError("--slab", "expected AXIS=A:B (AXIS x, y or z) with A < B (in d), got '" + text + "'");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Average a column over the grains of each cell of a regular lab grid of cells about SIZE across (n = max(1, "
      "round(L/SIZE)) per edge) over the box's cuboid [lo, lo + L) (a unit cell of the lattice whatever the tilt: "
      "grains of a tilted or Lees-Edwards box are taken through their images into it). 2D frames, or 3D frames "
      "with --slab AXIS=A:B (the grains with A <= AXIS < B, in d; z=A:B gives an x-y map, y=A:B an x-z one): a "
      "table of the two other axes' cell centres (x y, or x z, or y z, in d), value and count, one "
      "line a cell, a blank line after each row of cells and two between frames (gnuplot's index); draw with "
      "plot 'grid.tsv' using 2:3:4 with image. 3D frames with -o FILE.vti: the whole 3D field as VTK image "
      "data for ParaView (point data at the cells' centres: the column's mean and the count; one file per frame, "
      "FILE_K.vti, when there are several). Empty cells hold NaN.",
      "kin-grid"};
  kin::tools::FrameInput input;
  kin::tools::Verbosity verbosity;
  std::string column, slab_text, output = "-";
  double cell = 1.0;
  std::optional<double> diameter;
  kin::tools::add_frame_input(app, input);
  app.add_option("-c,--column", column, "The column to map")->required();
  app.add_option("--cell", cell, "Cell size, in d")->capture_default_str()->check(kin::tools::positive());
  app.add_option("--slab", slab_text, "3D frames: average the slab AXIS=A:B (in d, AXIS x, y or z) to a 2D grid");
  app.add_option("-o,--output", output, "Where the grid goes: '-' (a table on stdout) or FILE.vti (3D frames)");
  kin::tools::declare_output(app, "-o", output);
  kin::tools::add_diameter_option(app, diameter);
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    std::optional<kin::Slab> slab_d;
    if (app.count("--slab") > 0) slab_d = parse_slab(slab_text);  // an empty one is refused, not ignored
    const bool image = output != "-";
    if (image && (output.size() < 4 || output.substr(output.size() - 4) != ".vti")) {
      throw CLI::ValidationError("--output", "'" + output + "' is not a .vti file (or '-' for a table)");
    }
    if (image && slab_d)
      throw CLI::ValidationError("--slab", "is for the table; -o FILE.vti writes the whole 3D field");
    std::optional<kin::tools::TableWriter> table;
    if (!image) {
      table.emplace("kin-grid");
      table->meta("column", column);
      table->meta("cell", cell);
      if (slab_d) table->meta("slab", slab_text);
    }
    std::int64_t frames = 0;
    std::vector<kin::formats::VtkImage> images;
    input.columns = {column, "radius"};
    kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t index) {
      kin::tools::require_column(frame, column, input);
      const double d = kin::tools::resolve_diameter(frame, diameter);
      if (frame.dim == 3 && !slab_d && !image) {
        throw CLI::ValidationError("--slab",
                                   "3D frames: give --slab z=A:B (or x=, y=) for a 2D grid, or -o FILE.vti for the 3D "
                                   "field");
      }
      if (image && frame.dim != 3) throw kin::Error("a 2D frame: -o FILE.vti is for 3D frames; drop -o for a table");
      std::optional<kin::Slab> slab;
      if (slab_d) slab = kin::Slab{slab_d->axis, slab_d->lo * d, slab_d->hi * d};
      const kin::GridAverage g = kin::grid_average(frame, column, cell * d, slab);
      if (image) {
        kin::formats::VtkImage im;
        std::vector<double> mean, count;
        for (int a = 0; a < 3; ++a) {
          im.points[a] = g.n[a];
          im.spacing[a] = g.spacing[a] / d;
          im.origin[a] = g.centre(0, 0, 0)[a] / d;
        }
        for (int k = 0; k < g.n[2]; ++k) {
          for (int j = 0; j < g.n[1]; ++j) {
            for (int i = 0; i < g.n[0]; ++i) {
              mean.push_back(g.mean(i, j, k));
              count.push_back(static_cast<double>(g.count[g.index(i, j, k)]));
            }
          }
        }
        im.arrays = {{column, std::move(mean)}, {"count", std::move(count)}};
        images.push_back(std::move(im));
        ++frames;
        return;
      }
      if (frames++ == 0) {
        table->columns({{"frame", kin::ColumnType::Integer},
                        {std::string(1, "xyz"[g.axes[0]]), kin::ColumnType::Real},
                        {std::string(1, "xyz"[g.axes[1]]), kin::ColumnType::Real},
                        {column, kin::ColumnType::Real},
                        {"count", kin::ColumnType::Integer}});
      } else {
        table->blank_line();  // gnuplot's blocks: two blank lines between frames
        table->blank_line();
      }
      for (int j = 0; j < g.n[1]; ++j) {
        for (int i = 0; i < g.n[0]; ++i) {
          const kin::Vec3 c = g.centre(i, j);
          table->cell(index).cell(c[g.axes[0]] / d).cell(c[g.axes[1]] / d).cell(g.mean(i, j));
          table->cell(g.count[g.index(i, j, 0)]);
          table->end_row();
        }
        table->blank_line();  // and one between rows of cells ('with image', 'splot')
      }
    });
    if (table) table->close();
    // The images once every frame has been read: a run that fails writes none.
    for (std::size_t k = 0; k < images.size(); ++k) {
      std::string path = output;
      if (images.size() > 1) path = output.substr(0, output.size() - 4) + "_" + std::to_string(k) + ".vti";
      kin::formats::write_vtk_image(path, images[k]);
    }
    return 0;
  });
}
