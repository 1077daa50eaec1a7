#include "kin/formats/box_override.hpp"

#include <cmath>

#include "box_codec.hpp"
#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/formats/series.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

namespace {

std::vector<std::string> split(const std::string& text, char at) {
  std::vector<std::string> out{""};
  for (const char c : text) {
    if (c == at) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

double number(const std::string& text, const std::string& whole) {
  const auto v = parse_double(text);
  if (!v || !std::isfinite(*v)) throw UsageError("--box: '" + text + "' is not a finite number in '" + whole + "'");
  return *v;
}

}  // namespace

Box parse_box(const std::string& text) {
  const std::string usage = "expected XLO:XHI,YLO:YHI[,ZLO:ZHI][,xy=T,xz=T,yz=T] or LX,LY[,LZ], got '" + text + "'";
  Box b;
  b.periodic = {true, true, true};
  int axis = 0;
  for (const auto& item : split(text, ',')) {
    if (item.size() > 3 && item[2] == '=' &&
        (item.compare(0, 2, "xy") == 0 || item.compare(0, 2, "xz") == 0 || item.compare(0, 2, "yz") == 0)) {
      const double t = number(item.substr(3), text);
      (item[0] == 'x' ? (item[1] == 'y' ? b.xy : b.xz) : b.yz) = t;
      continue;
    }
    if (axis == 3 || item.empty()) throw UsageError("--box: " + usage);
    const auto bounds = split(item, ':');
    if (bounds.size() == 2) {
      b.lo[axis] = number(bounds[0], text);
      b.lengths[axis] = edge_length(b.lo[axis], number(bounds[1], text));
    } else if (bounds.size() == 1) {
      b.lo[axis] = 0.0;
      b.lengths[axis] = number(bounds[0], text);
    } else {
      throw UsageError("--box: " + usage);
    }
    if (!(b.lengths[axis] > 0.0))
      throw UsageError("--box: the edge along " + std::string(1, "xyz"[axis]) + " is not positive in '" + text + "'");
    ++axis;
  }
  if (axis < 2) throw UsageError("--box: " + usage);
  if (axis == 2) normalise_2d(b);
  return b;
}

std::array<bool, 3> parse_periodic_axes(const std::string& text) {
  std::array<bool, 3> periodic{false, false, false};
  if (text == "none") return periodic;
  const auto axes = split(text, ',');
  for (const auto& a : axes) {
    if (a.size() != 1 || std::string_view("xyz").find(a[0]) == std::string_view::npos) {
      throw UsageError("--periodic: expected axes like 'x,y' (or 'none'), got '" + text + "'");
    }
    bool& flag = periodic[static_cast<std::size_t>(a[0] - 'x')];
    if (flag) throw UsageError("--periodic: names " + a + " twice");
    flag = true;
  }
  return periodic;
}

void BoxOverride::read_boxes_from(const std::vector<std::string>& paths) {
  from_ = paths.size() == 1 ? paths[0] : paths[0] + " (" + std::to_string(paths.size()) + " files)";
  for (const auto& path : in_series_order(paths)) {
    auto reader = open_reader(path);
    reader->select_columns({"id"});  // the boxes are wanted, not the particles' columns
    Frame f;
    while (reader->next(f)) {
      if (!by_step_.emplace(f.step, f.box).second) {
        throw UsageError("--box-from " + from_ + ": two frames of step " + std::to_string(f.step) +
                         ": boxes are matched by step");
      }
    }
  }
  if (by_step_.empty()) throw UsageError("--box-from " + from_ + ": no frames");
}

std::string BoxOverride::apply(Frame& frame) const {
  if (!active()) return "";
  const bool sheared = frame.box.sheared;
  const double rate = frame.box.shear_rate;
  std::string done;
  if (!by_step_.empty()) {
    const auto it = by_step_.find(frame.step);
    if (it == by_step_.end()) {
      throw Error("no box for step " + std::to_string(frame.step) + " in --box-from " + from_ + " (steps " +
                  std::to_string(by_step_.begin()->first) + " to " + std::to_string(by_step_.rbegin()->first) + ")");
    }
    frame.box = it->second;
    done = "boxes from " + from_ + ", matched by step";
  } else if (box_) {
    frame.box = *box_;
    done = "the box of --box";
  }
  if (sheared) frame.box.set_shear(rate);
  if (frame.dim == 2) normalise_2d(frame.box);
  if (periodic_) {
    for (int a = 0; a < frame.dim; ++a) frame.box.periodic[a] = (*periodic_)[a];
    std::string axes;
    for (int a = 0; a < frame.dim; ++a) {
      if ((*periodic_)[a]) axes += (axes.empty() ? "" : ",") + std::string(1, "xyz"[a]);
    }
    done += (done.empty() ? "" : "; ") + std::string("periodic along ") + (axes.empty() ? "no axis" : axes) +
            " (--periodic)";
  }
  return done;
}

}  // namespace kin::formats
