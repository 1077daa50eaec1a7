// kin-convert: any trajectory format to any other, with frame and column selection.
#include <iostream>
#include <optional>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "kin/axes.hpp"
#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/number_format.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Convert trajectories between LAMMPS dump (plain, gzip or zstd), extended XYZ, H5MD, VTK (.vtp, .vtu, "
      "their parallel pieces, .pvd collections) and kin's binary frame stream (.kinf), and read MercuryDPM .data "
      "files. Input formats are recognised from "
      "content; the output format "
      "comes from --to, else from OUT's extension (.dump/.lammpstrj, .xyz/.extxyz, .h5/.h5md, .kinf, .vtp/.vtu for "
      "one frame, .pvd for a collection; '.gz' compresses text). With one file named, frames go to stdout as "
      "extended XYZ (--to kin: kin's binary frames, exact and fastest into another kin tool); with two or more, the "
      "last is OUT unless -o names it; inputs "
      "that are one numbered series (dump.1000.txt, dump.200.txt) are read in the order of their numbers. A file "
      "is written whole or not at all. LAMMPS dumps keep no metadata but the units and time.",
      "kin-convert"};
  std::vector<std::string> files;
  std::string output, to;
  std::string columns;
  kin::tools::FrameInput input;
  kin::tools::Verbosity verbosity;
  app.add_option("files", files, "Input trajectories ('-' for stdin), then the output file ('-' for stdout)")
      ->required();
  app.add_option("-o,--output", output, "Output file ('-' for stdout); then every file named is an input");
  app.add_option("--to", to, "Output format: " + kin::join(kin::formats::writable_format_names(), ','))
      ->check(CLI::IsMember(kin::formats::writable_format_names(true)));
  app.add_option("--columns", columns,
                 "Keep only these columns (comma-separated), in kin's names "
                 "(id type x y z vx vy vz radius omegaz ...)");
  kin::tools::add_frames_option(app, input.frames);
  kin::tools::add_dimension_option(app, input.dim);
  kin::tools::add_box_options(app, input);
  kin::tools::add_time_limit_option(app);
  std::string axes;
  app.add_option("--axes", axes,
                 "Permute the axes, exactly: new x,y,z from these old axes, e.g. 'x,z,y' brings a run sheared in xz "
                 "(flow x, gradient z) to kin's shear (flow x, gradient y); positions, vectors, angular "
                 "velocities (their sign flips under an odd permutation), velocity gradients and the box move with "
                 "them. A box with no LAMMPS form after the permutation is refused")
      ->type_name("AXES");
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_output(app, "OUT", output);

  return kin::tools::run(app, argc, argv, [&] {
    if (app.count("--output") == 0) {
      output = files.size() == 1 ? "-" : files.back();
      if (files.size() > 1) files.pop_back();
    }
    input.paths = files;
    std::optional<kin::formats::Format> format;
    if (!to.empty()) {
      format = kin::formats::parse_format(to);
    } else if (output == "-") {
      format = kin::formats::Format::ExtXyz;
    } else {
      format = kin::formats::format_from_extension(output);
      if (!format) {
        throw CLI::ValidationError("output", "cannot tell the format of '" + output +
                                                 "' from its extension; give --to " +
                                                 kin::join(kin::formats::writable_format_names(), '|'));
      }
    }
    std::vector<std::string> keep;
    if (app.count("--columns") > 0) keep = kin::tools::column_list("--columns", columns);
    std::optional<kin::AxisPermutation> permutation;
    if (app.count("--axes") > 0) {  // an empty one too: refused, not ignored
      try {
        permutation = kin::parse_axis_permutation(axes);
      } catch (const kin::Error& e) {
        throw CLI::ValidationError("--axes", e.what());
      }
    }
    input.pass_repeats = true;  // (what a statistic would count twice, a conversion passes on)
    kin::tools::FrameSource source = kin::tools::open_frames(app, input);
    kin::Frame frame;
    if (!source.next(frame)) return 0;
    auto writer = kin::formats::open_writer(output, *format);
    kin::tools::Progress progress(!verbosity.quiet);
    std::int64_t written = 0;
    do {
      try {
        if (permutation) kin::permute_axes(frame, *permutation);
        if (!keep.empty()) frame.select(keep);
      } catch (const kin::Error& e) {
        throw kin::Error(source.where() + ": " + e.what());
      }
      writer->write(frame);
      ++written;
      progress.update("frame " + std::to_string(source.index()) + ", " + std::to_string(written) + " written");
    } while (source.next(frame));
    writer->close();
    if (verbosity.verbose) kin::tools::info("wrote " + std::to_string(written) + " frames");
    return 0;
  });
}
