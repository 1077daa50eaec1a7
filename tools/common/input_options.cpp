#include "common/input_options.hpp"

#include <cmath>

#include "common/outputs.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

void add_frame_input(CLI::App& app, FrameInput& input) {
  app.add_option("inputs", input.paths, "Input trajectories or tables ('-', the default, for stdin)");
  add_frames_option(app, input.frames);
  app.add_option_function<std::string>(
         "--shard",
         [&input](const std::string& text) {
           const auto slash = text.find('/');
           const auto k = parse_int(text.substr(0, slash));
           const auto n = slash == std::string::npos ? std::nullopt : parse_int(text.substr(slash + 1));
           if (!k || !n || *n < 1 || *k < 1 || *k > *n) {
             throw CLI::ValidationError("--shard", "expected K/N with 1 <= K <= N, got '" + text + "'");
           }
           input.shard.k = *k;
           input.shard.n = *n;
         },
         "K/N: read the K-th of N parts of the frames (after --frames), for runs split over jobs whose "
         "tables kin-merge adds up: by stride (frames K-1, K-1+N, ... of the selection) or --shard-by block")
      ->type_name("K/N");
  app.add_option_function<std::string>(
         "--shard-by", [&input](const std::string& how) { input.shard.blocks = how == "block"; },
         "How --shard parts the frames: stride (every N-th) or block (runs of consecutive frames; a first "
         "pass counts them)")
      ->check(CLI::IsMember({"stride", "block"}))
      ->type_name("stride|block");
  add_dimension_option(app, input.dim);
  add_box_options(app, input);
  add_time_limit_option(app);
}

void add_time_limit_option(CLI::App& app) {
  app.add_option_function<double>(
         "--h5md-time-limit",
         [](double seconds) {
           if (!(seconds > 0.0) || !std::isfinite(seconds)) {
             throw CLI::ValidationError("--h5md-time-limit", "must be a positive number of seconds");
           }
           formats::set_h5md_time_limit(seconds);
         },
         "Seconds that reading an H5MD file may take to open it, and to read each frame, before the file is "
         "refused: H5MD is read in a process of its own, since libhdf5 crashes and loops forever on some damaged "
         "files (default 10 plus 1 per 100 MB of the file; or KIN_H5MD_TIME_LIMIT)")
      ->type_name("SECONDS");
}

void add_box_options(CLI::App& app, FrameInput& input) {
  app.add_option("--box", input.box,
                 "One box for every frame, for files that hold none (YADE's VTK) or the wrong one: "
                 "XLO:XHI,YLO:YHI[,ZLO:ZHI][,xy=T,xz=T,yz=T] or LX,LY[,LZ] (lo at 0); periodic unless --periodic "
                 "says otherwise")
      ->type_name("BOX");
  app.add_option("--box-from", input.box_from,
                 "The boxes of another file or series of the same run (a LAMMPS/LIGGGHTS text dump, quoted if a "
                 "glob: 'post/dump*.txt'), matched by step, periodicity included")
      ->type_name("FILE");
  app.add_option("--periodic", input.periodic,
                 "The periodic axes of whatever box the frames have, e.g. x,y (VTK box files hold extents only), "
                 "or none")
      ->type_name("AXES");
}

void add_dimension_option(CLI::App& app, int& dim) {
  app.add_option("--dim", dim,
                 "The frames' dimension, 2 or 3, when the input does not say it: a LAMMPS dump is 2D when its first "
                 "frame has no z or every z and vz is 0; --dim 3 keeps a 3D run whose first frame lies in a plane")
      ->check(CLI::IsMember({2, 3}));
}

void add_frame_output(CLI::App& app, FrameOutput& output) {
  app.add_option("-o,--output", output.path,
                 "Where the frames go: '-' (stdout, extended XYZ, the default) or a file whose extension "
                 "names the format");
  app.add_option("--to", output.to,
                 "Format of the frames written: kin (binary, exact and fastest between kin tools: tool --to kin | "
                 "tool), " +
                     kin::join(formats::writable_format_names(), ','))
      ->check(CLI::IsMember(formats::writable_format_names(true)));
  declare_output(app, "-o", output.path);
}

}  // namespace kin::tools
