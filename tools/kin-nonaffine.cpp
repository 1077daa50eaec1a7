// kin-nonaffine: adds the velocity fluctuations about the affine shear flow, dvx dvy (dvz).
#include "common/cli.hpp"
#include "common/frames.hpp"
#include "kin/affine.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Add nonaffine velocities to each frame: dvx = vx - (u0 + gdot (y - y_c)), dvy = vy - <vy> "
      "(3D: dvz = vz - <vz>), y_c the box centre, u0 = <vx - gdot (y - y_c)> the frame's streaming "
      "velocity (so each component has zero mean per frame; grains with NaN take no part). The shear rate gdot comes "
      "from --gdot, else the frames' Lees-Edwards shear rate; stderr says which. Frames go on as a "
      "stream (extended XYZ on stdout) or to -o FILE.",
      "kin-nonaffine"};
  kin::tools::FrameInput input;
  kin::tools::FrameOutput output;
  kin::tools::ShearRateOption gdot;
  kin::tools::Verbosity verbosity;
  kin::tools::add_frame_input(app, input);
  kin::tools::add_frame_output(app, output);
  kin::tools::add_shear_rate_option(app, gdot);
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    kin::tools::filter_frames(app, input, output, [&](kin::Frame& frame) {
      const double rate = kin::tools::resolve_shear_rate(frame, gdot, true, kin::ShearRateUse::Flow);
      kin::add_nonaffine_velocities(frame, rate);
    });
    return 0;
  });
}
