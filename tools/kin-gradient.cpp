// kin-gradient: the per-grain velocity gradient of the paper's eq. (4) and its parts.
#include <atomic>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "kin/velocity_gradient.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Add each grain's velocity gradient L(a,b) = dv_a/dx_b, by least squares over its neighbours "
      "closer than the cutoff (eq. 4 of Shekari et al. 2023), as columns Lxx Lxy Lyx Lyy (3D: all "
      "nine, and the symmetric D.. and antisymmetric W.. parts), eps_s = (Lxy+Lyx)/2, "
      "w = (Lxy-Lyx)/2, eps_v = trace, and the neighbour count. Relative velocities include the "
      "Lees-Edwards image velocity (shear rate from --gdot or the frames). A grain gets NaN, counted "
      "on stderr, with fewer than --min-neighbours neighbours or when the sum of r r^T over its "
      "neighbours is near singular: smallest eigenvalue below --min-eigen-ratio times the largest "
      "(collinear neighbours).",
      "kin-gradient"};
  kin::tools::FrameInput input;
  kin::tools::FrameOutput output;
  kin::tools::ShearRateOption gdot;
  kin::tools::Verbosity verbosity;
  kin::VelocityGradientOptions options;
  kin::tools::NeighbourOptions neighbours;
  kin::tools::add_frame_input(app, input);
  kin::tools::add_frame_output(app, output);
  kin::tools::add_shear_rate_option(app, gdot);
  kin::tools::add_neighbour_options(app, neighbours);
  kin::tools::add_fit_conditioning_options(app, options.min_neighbours, options.min_eigen_ratio, 2,
                                           "Fewest neighbours for a gradient (at least 2)", "sum r r^T");
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    std::vector<kin::VelocityGradient> gradients;  // one per thread (each keeps its buffers)
    for (int t = 0; t < kin::tools::filter_threads(); ++t) gradients.emplace_back(options);
    std::atomic<std::size_t> grains = 0, too_few = 0, singular = 0, nan_velocities = 0;
    std::atomic<bool> said = false;
    kin::tools::filter_frames(app, input, output, [&](kin::Frame& frame) {
      kin::tools::resolve_shear_rate(frame, gdot, false, kin::ShearRateUse::Images);
      auto& gradient = gradients[static_cast<std::size_t>(kin::tools::filter_thread())];
      const double cutoff = kin::tools::resolve_cutoff(frame, neighbours);
      if (verbosity.verbose && !said.exchange(true)) {
        kin::tools::info(kin::tools::describe_cutoff(frame, neighbours) + ", at least " +
                         std::to_string(options.min_neighbours) + " neighbours, eigenvalue ratio above " +
                         kin::tools::readable(options.min_eigen_ratio));
      }
      const auto counts = gradient.apply(frame, cutoff);
      grains += counts.grains;
      too_few += counts.too_few_neighbours;
      singular += counts.near_singular;
      nan_velocities += counts.nan_velocities;
    });
    kin::tools::info("grains " + std::to_string(grains) + ", NaN: " + std::to_string(too_few) +
                     " with too few neighbours, " + std::to_string(singular) + " near singular" +
                     (nan_velocities > 0 ? ", " + std::to_string(nan_velocities) + " from NaN velocities" : ""));
    return 0;
  });
}
