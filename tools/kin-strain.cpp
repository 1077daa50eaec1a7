// kin-strain: each grain's local deformation over a lag or since a reference frame (F, D2min,
// strain), as columns of the frames.
#include <cstdint>
#include <optional>
#include <string>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/time_options.hpp"
#include "kin/strain.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Add each grain's local deformation between a reference frame and this one: the deformation gradient F "
      "that maps the vectors to its neighbours closer than the cutoff best from then to now (F = W V^-1, "
      "W = sum d d0^T, V = sum d0 d0^T), the nonaffine residual D2min = sum |d - F d0|^2 (Falk & Langer 1998), "
      "the strain E, shear_strain and volumetric_strain, as columns D2min shear_strain volumetric_strain, "
      "Fxx Fxy Fyx Fyy (3D: all nine), Exx Eyy Exy (3D: and Ezz Exz Eyz) and strain_neighbours. The reference is "
      "--lag K frames before (default 1; the first K frames are not written) or the fixed frame --reference N "
      "(0 the first; the frames before it are not written). A shard (--shard K/N) reads the frames its own are "
      "measured against too, and gives each the numbers of the unsplit run; the grains are followed from each "
      "reference frame anew, so the time grows with --lag. Grains are followed by id through periodic and "
      "Lees-Edwards images (shear rate from --gdot or the frames), so a neighbour is the same image at both "
      "times however far the grains went. --convention ovito (the default: OVITO's Atomic Strain; neighbours in "
      "the reference frame; D2min not divided by their count; E = (F^T F - I)/2; von Mises shear strain; 2D as "
      "plane strain) or lammps (fix nonaffine/displacement d2min; neighbours now; D2min divided by their count; "
      "E = F^T F - I; deviatoric strain sqrt(E':E'/2); LAMMPS itself writes sqrt(D2min)). A grain gets NaN, "
      "counted on stderr, where OVITO and LAMMPS write 0: not in the reference frame, fewer than "
      "--min-neighbours neighbours, or V near singular (eigenvalue ratio below --min-eigen-ratio). Frames go on "
      "as a stream (extended XYZ on stdout) or to -o FILE.",
      "kin-strain"};
  kin::tools::FrameInput input;
  kin::tools::FrameOutput output;
  kin::tools::ShearRateOption gdot;
  kin::tools::NeighbourOptions neighbours;
  kin::tools::Verbosity verbosity;
  kin::StrainOptions options;
  std::int64_t lag = 1;
  std::optional<std::int64_t> reference;
  std::optional<double> dt;
  std::string convention = "ovito";
  kin::tools::add_frame_input(app, input);
  kin::tools::add_frame_output(app, output);
  kin::tools::add_shear_rate_option(app, gdot);
  kin::tools::add_neighbour_options(app, neighbours);
  auto* lag_option = app.add_option("--lag", lag, "Measure each frame against the one K frames before")
                         ->capture_default_str()
                         ->check(kin::tools::integer_range(1, 1000000000));
  app.add_option("--reference", reference, "Measure every frame against frame N (0 the first given)")
      ->check(kin::tools::integer_range(0, 1000000000))
      ->excludes(lag_option);
  app.add_option("--convention", convention, "ovito or lammps (what D2min and the strain measures mean)")
      ->capture_default_str()
      ->check(CLI::IsMember({"ovito", "lammps"}));
  kin::tools::add_fit_conditioning_options(app, options.min_neighbours, options.min_eigen_ratio, 1,
                                           "Fewest neighbours for F (default: the dimension, OVITO's rule)", "V");
  kin::tools::add_dt_option(app, dt);
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    options.convention = *kin::parse_strain_convention(convention);
    // A shard reads the frames its own are measured against: the lag before each, or all from
    // the fixed reference on.
    if (reference) {
      input.context.from = *reference;
    } else {
      input.context.before = lag;
    }
    std::optional<kin::AtomicStrain> strain;
    std::int64_t frames = 0;
    kin::StrainCounts total;
    kin::tools::filter_frames_in_order(
        app, input, output,
        [&](kin::Frame& frame, const kin::tools::FrameSource& source) {
          // A tilted box with no shear rate is refused: the image across y would stand still.
          kin::tools::resolve_shear_rate(frame, gdot, false, kin::ShearRateUse::Flow);
          if (!strain) {
            options.cutoff = neighbours.cutoff.value_or(0.0);
            options.diameter = neighbours.diameter.value_or(0.0);
            if (verbosity.verbose) {
              kin::tools::info(neighbours.cutoff || neighbours.diameter
                                   ? kin::tools::describe_cutoff(frame, neighbours)
                                   : "cutoff 2 d, d the mean diameter of each reference frame");
            }
            strain.emplace(options, kin::StrainReference{lag, reference}, kin::GrainTracker::Options{dt});
          }
          frames += source.in_part();
          const auto counts = strain->add(frame, source.selected_index(), source.in_part());
          if (!counts) return false;
          total += *counts;
          return true;
        },
        [&](const kin::tools::FrameSource& source) -> std::string {
          // A shard holds a part of the run: its frames may all come before their reference,
          // and then its share of the output is none (the shards' files together are the run's).
          const std::int64_t run = source.selected_index() + 1, first_measured = reference ? *reference : lag;
          if (!input.shard.whole() && frames > 0 && run > first_measured) {
            kin::tools::info("shard " + std::to_string(input.shard.k) + "/" + std::to_string(input.shard.n) + ": " +
                             "none of its " + std::to_string(frames) +
                             " frames has its reference: none written, no file made");
            return "";
          }
          return "the input has " + std::to_string(run) + " frame" + (run == 1 ? "" : "s") + ": " +
                 (reference ? "--reference " + std::to_string(*reference) + " is not among them"
                            : "--lag " + std::to_string(lag) + " needs more than " + std::to_string(lag));
        });
    if (!strain) return 0;
    for (const auto& note : strain->notes()) kin::tools::info(note);
    const std::int64_t skipped = reference ? *reference : lag;
    kin::tools::info("grains " + std::to_string(total.grains) + " (" + std::string(kin::to_string(options.convention)) +
                     " convention; the first " + std::to_string(skipped) +
                     " frames have no reference and are not written), NaN: " + std::to_string(total.without_reference) +
                     " not in the reference frame, " + std::to_string(total.too_few_neighbours) +
                     " with too few neighbours, " + std::to_string(total.near_singular) + " near singular" +
                     (total.lost_pairs > 0 ? "; " + std::to_string(total.lost_pairs) +
                                                 " neighbour pairs left out (a grain missing from one frame)"
                                           : ""));
    return 0;
  });
}
