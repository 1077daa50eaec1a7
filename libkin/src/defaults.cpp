#include "kin/defaults.hpp"

#include <cmath>

#include "kin/affine.hpp"
#include "kin/error.hpp"
#include "kin/frame_check.hpp"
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

namespace {

// The rate a choice asks for (given or fitted), and how it reads.
std::optional<Resolved> asked_rate(const Frame& frame, const ShearRateChoice& choice) {
  if (choice.fit) return Resolved{fit_shear_rate(frame), "fitted to vx(y) in each frame (--gdot auto)"};
  if (!choice.given) return std::nullopt;
  if (!std::isfinite(*choice.given)) throw Error("the shear rate given is " + format_number(*choice.given));
  return Resolved{*choice.given, "--gdot " + format_number(*choice.given)};
}

// A rate given as the frames' is theirs: a --gdot typed from a log (0.1 for a rate stored as
// 0.1000000000000001) must not make a second flow that differs by round-off.
bool is_the_frames_rate(double asked, double run) { return std::abs(asked - run) <= 1e-9 * std::abs(run); }

// The frame carries its Lees-Edwards rate: it stays the box's.
Resolved keep_frames_rate(Frame& frame, const ShearRateChoice& choice, const std::optional<Resolved>& asked) {
  const double run = frame.box.shear_rate;
  const std::string frames = "the frame's shear_rate (" + format_number(run) + ")";
  frame.meta.erase(kAffineShearRateKey);
  if (!asked) return {run, frames};
  if (choice.use == ShearRateUse::Images) {
    if (choice.fit || !is_the_frames_rate(asked->value, run)) {
      throw Error("the shear rate " + std::string(choice.fit ? "fitted" : "given") + " (" +
                  format_number(asked->value) + ") is not the frames' Lees-Edwards rate (" + format_number(run) +
                  "): here a rate only images the grains across y, and the images are the run's; leave it out");
    }
    return {run, frames};
  }
  if (!choice.fit && is_the_frames_rate(asked->value, run)) {
    return {run, asked->source + " (the frames' Lees-Edwards rate)"};
  }
  frame.meta.set(std::string(kAffineShearRateKey), asked->value);
  return {asked->value, asked->source + ", the flow subtracted; the images keep the frames' Lees-Edwards rate (" +
                            format_number(run) + ")"};
}

// The frame carries no rate: one asked for becomes the box's.
Resolved give_the_box_a_rate(Frame& frame, const ShearRateChoice& choice, const std::optional<Resolved>& asked) {
  frame.meta.erase(kAffineShearRateKey);
  Resolved rate{0.0, "none (no Lees-Edwards shear in the frames)"};
  if (asked) {
    rate = *asked;
    frame.box.set_shear(rate.value);
    // Grains a tilted box left outside its y faces wait for the images' velocity: now known.
    place_in_box(frame);
    frame.box.require_xy_shear();
  } else if (choice.required || frame.box.xy != 0.0) {
    throw Error(std::string(frame.box.xy != 0.0 ? "the box is tilted (sheared?) but " : "") +
                "the frames carry no shear rate: give --gdot RATE or --gdot auto (--gdot 0 for a static cell)");
  }
  return rate;
}

}  // namespace

Resolved resolve_shear_rate(Frame& frame, const ShearRateChoice& choice) {
  frame.box.require_xy_shear();
  const auto asked = asked_rate(frame, choice);
  Resolved rate =
      frame.box.sheared ? keep_frames_rate(frame, choice, asked) : give_the_box_a_rate(frame, choice, asked);
  // A box not periodic along y (a VTK file without its box) has no Lees-Edwards images.
  if (rate.value != 0.0 && !frame.box.periodic[1]) {
    rate.source += "; the box is not periodic along y: no Lees-Edwards images, only the affine flow uses it";
  }
  return rate;
}

}  // namespace kin
