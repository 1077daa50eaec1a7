// kin-pairs: a TSV of neighbour pairs per frame with their separation and relative velocity.
#include <string>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/table.hpp"
#include "kin/grains.hpp"
#include "kin/neighbours.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Write every pair of neighbours (centre distance below the cutoff, 2 d by default) of each "
      "frame as a TSV row: frame, i, j (ids when the frames have them, else indices from 0), the "
      "separation r^ij = r_j - r_i (rx ry [rz] r) and the relative velocity v^ij = v_j - v_i "
      "(dvx dvy [dvz]) with the Lees-Edwards image velocity (shear rate from --gdot or the frames). "
      "Each pair once, i < j in index order.",
      "kin-pairs"};
  kin::tools::FrameInput input;
  kin::tools::ShearRateOption gdot;
  kin::tools::Verbosity verbosity;
  kin::tools::NeighbourOptions neighbours;
  kin::tools::add_frame_input(app, input);
  kin::tools::add_shear_rate_option(app, gdot);
  kin::tools::add_neighbour_options(app, neighbours);
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    kin::tools::TableWriter table("kin-pairs");
    bool started = false;
    kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t index) {
      kin::tools::resolve_shear_rate(frame, gdot, false);
      const double cut = kin::tools::resolve_cutoff(frame, neighbours);
      const bool three = frame.dim == 3;
      if (!started) {
        if (verbosity.verbose) kin::tools::info(kin::tools::describe_cutoff(frame, neighbours));
        table.meta("cutoff", cut);
        // d for --units inertial downstream, when it is known (the cutoff may have been given).
        const auto d = neighbours.diameter ? neighbours.diameter : kin::mean_diameter(frame);
        if (d) table.meta("mean_diameter", *d);
        for (const char* key : {"density", "pressure", "inertial_number"}) {
          if (const auto* v = frame.meta.find(key)) table.meta(key, *v);
        }
        std::vector<std::pair<std::string, kin::ColumnType>> names;
        for (const char* n : {"frame", "i", "j"}) names.emplace_back(n, kin::ColumnType::Integer);
        for (const char* n : {"rx", "ry", "rz", "r", "dvx", "dvy", "dvz"}) {
          if (three || (std::string_view(n) != "rz" && std::string_view(n) != "dvz")) {
            names.emplace_back(n, kin::ColumnType::Real);
          }
        }
        table.columns(names);
        started = true;
      }
      const auto z = three ? frame.real("z") : std::span<const double>();
      const auto pairs = kin::find_pairs(frame.box, frame.dim, frame.real("x"), frame.real("y"), z, cut);
      const bool ids = frame.has("id");
      const auto id = ids ? frame.integer("id") : std::span<const std::int64_t>();
      const kin::PairVelocities pair_velocity(frame);
      for (const auto& p : pairs) {
        const kin::Vec3 dv = pair_velocity(p);
        table.cell(index).cell(ids ? id[p.i] : std::int64_t{p.i}).cell(ids ? id[p.j] : std::int64_t{p.j});
        for (int a = 0; a < frame.dim; ++a) table.cell(p.dr[a]);
        table.cell(std::sqrt(p.dr[0] * p.dr[0] + p.dr[1] * p.dr[1] + p.dr[2] * p.dr[2]));
        for (int a = 0; a < frame.dim; ++a) table.cell(dv[a]);
        table.end_row();
      }
    });
    table.close();
    return 0;
  });
}
