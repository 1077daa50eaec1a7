#include "kin/frame_setting.hpp"

#include "kin/statistic.hpp"

namespace kin {

void FrameSetting::merge(const FrameSetting& other, const std::string& name) {
  if (!other.value_) return;
  if (!value_) {
    value_ = other.value_;
    return;
  }
  require_same(name, *other.value_, *value_);
}

}  // namespace kin
