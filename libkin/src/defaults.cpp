#include "kin/defaults.hpp"

#include <cmath>

#include "kin/affine.hpp"
#include "kin/error.hpp"
#include "kin/grains.hpp"
#include "kin/number_format.hpp"

namespace kin {

Resolved resolve_diameter(const Frame& frame, std::optional<double> given) {
  if (given) return {*given, "--diameter"};
  if (const auto d = mean_diameter(frame)) {
    if (!(*d > 0.0) || !std::isfinite(*d)) {
      throw Error("the mean diameter from the frame is " + format_number(*d) + ": give --diameter D");
    }
    const bool radius = frame.has("radius") && frame.size() > 0;
    return {*d, radius ? "the mean of the radius column" : "the frames' mean_diameter"};
  }
  if (frame.size() == 0 && frame.has("radius")) {
    throw Error("the frame has no grains to take the mean diameter from: give --diameter D");
  }
  throw Error("the frames have no radius column nor mean_diameter metadata: give --diameter D");
}

Resolved resolve_cutoff(const Frame& frame, std::optional<double> cutoff, std::optional<double> diameter) {
  if (cutoff && !diameter && !mean_diameter(frame)) return {*cutoff, format_number(*cutoff) + " (--cutoff)"};
  const Resolved d = resolve_diameter(frame, diameter);
  const double value = cutoff ? *cutoff : 2.0 * d.value;
  const std::string how =
      cutoff ? format_number(*cutoff) + " (--cutoff)" : format_number(value) + " (2 d, the default)";
  return {value, how + ", d = " + format_number(d.value) + " (" + d.source + ")"};
}

Resolved resolve_shear_rate(Frame& frame, const ShearRateChoice& choice) {
  double rate = 0.0;
  std::string source;
  if (choice.fit) {
    rate = fit_shear_rate(frame);
    source = "fitted to vx(y) in each frame (--gdot auto)";
  } else if (choice.given) {
    if (!std::isfinite(*choice.given)) throw Error("the shear rate given is " + format_number(*choice.given));
    rate = *choice.given;
    source = "--gdot " + format_number(rate);
  } else if (frame.box.sheared) {
    rate = frame.box.shear_rate;
    source = "the frame's shear_rate (" + format_number(rate) + ")";
  } else if (choice.required || frame.box.xy != 0.0) {
    throw Error(std::string(frame.box.xy != 0.0 ? "the box is tilted (sheared?) but " : "") +
                "the frames carry no shear rate: give --gdot RATE or --gdot auto (--gdot 0 for a static cell)");
  } else {
    source = "none (no Lees-Edwards shear in the frames)";
  }
  if (choice.fit || choice.given || frame.box.sheared) frame.box.set_shear(rate);
  frame.box.require_xy_shear();
  // A box not periodic along y (a VTK file without its box) has no Lees-Edwards images.
  if (rate != 0.0 && !frame.box.periodic[1]) {
    source += "; the box is not periodic along y: no Lees-Edwards images, only the affine flow uses it";
  }
  return {rate, source};
}

}  // namespace kin
