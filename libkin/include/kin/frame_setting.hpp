#pragma once
// A setting a statistic takes from its frames rather than from its own settings (what a PDF's rows
// are and, for neighbour pairs, their cutoff and the images' shear rate; the affine flow's shear
// rate of an MSD): recorded in its table as the one value every frame had, or "per-frame" when they
// differed, so that a merge of parts made otherwise is refused naming it.
#include <optional>
#include <string>

namespace kin {

class FrameSetting {
 public:
  // A frame's value.
  void observe(const std::string& value) {
    if (!value_) {
      value_ = value;
    } else if (*value_ != value) {
      value_ = kPerFrame;
    }
  }
  bool seen() const { return value_.has_value(); }
  // The value, "per-frame", or `none` before any frame.
  std::string text(const std::string& none = "") const { return value_.value_or(none); }
  // As read back from a table.
  void set(std::string value) { value_ = std::move(value); }
  void reset() { value_.reset(); }
  // Another part's, for a merge: throws kin::Error "<name> differs: A here, B in the first table"
  // when both have seen frames and their values differ.
  void merge(const FrameSetting& other, const std::string& name);

  static constexpr const char* kPerFrame = "per-frame";

 private:
  std::optional<std::string> value_;
};

}  // namespace kin
