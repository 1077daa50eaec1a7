// kin-pairs: a TSV of neighbour pairs per frame with their separation and relative velocity.
#include <string>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/table.hpp"
#include "kin/frame_setting.hpp"
#include "kin/grains.hpp"
#include "kin/pairs.hpp"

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
      kin::tools::resolve_shear_rate(frame, gdot, false, kin::ShearRateUse::Images);
      const double cut = kin::tools::resolve_cutoff(frame, neighbours);
      const bool three = frame.dim == 3;
      if (!started) {
        if (verbosity.verbose) kin::tools::info(kin::tools::describe_cutoff(frame, neighbours));
        // What the rows are, as a pair frame says it (a rate fitted to each frame differs by frame).
        kin::Metadata rows;
        kin::set_pair_rows(rows, frame, cut);
        if (gdot.value == "auto") rows.set("pairs_shear_rate", std::string(kin::FrameSetting::kPerFrame));
        for (const auto& [key, value] : rows.entries()) table.meta(key, value);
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
      const kin::Frame pairs = kin::pair_frame(frame, cut, neighbours.diameter);
      const auto i = pairs.integer("i"), j = pairs.integer("j");
      std::vector<std::span<const double>> reals;
      for (const char* n : {"rx", "ry", "rz", "r", "dvx", "dvy", "dvz"}) {
        if (pairs.has(n)) reals.push_back(pairs.real(n));
      }
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        table.cell(index).cell(i[k]).cell(j[k]);
        for (const auto& column : reals) table.cell(column[k]);
        table.end_row();
      }
    });
    table.close();
    return 0;
  });
}
