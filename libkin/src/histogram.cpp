#include "kin/histogram.hpp"

#include <cmath>
#include <numeric>

#include "kin/error.hpp"

namespace kin {

Histogram::Histogram(double lo, double hi, int bins) : lo_(lo), hi_(hi) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) throw Error("histogram range must have lo < hi");
  if (bins < 1) throw Error("a histogram needs at least one bin");
  counts_.assign(static_cast<std::size_t>(bins), 0);
}

void Histogram::add(double x) {
  if (std::isnan(x)) {
    ++nan_;
  } else if (x < lo_) {
    ++below_;
  } else if (x > hi_) {
    ++above_;
  } else {
    const auto bin = static_cast<std::int64_t>((x - lo_) / (hi_ - lo_) * bins());
    ++counts_[static_cast<std::size_t>(std::min<std::int64_t>(bin, bins() - 1))];
  }
}

void Histogram::merge(const Histogram& o) {
  if (o.lo_ != lo_ || o.hi_ != hi_ || o.bins() != bins()) throw Error("cannot merge histograms with different bins");
  for (std::size_t k = 0; k < counts_.size(); ++k) counts_[k] += o.counts_[k];
  below_ += o.below_;
  above_ += o.above_;
  nan_ += o.nan_;
}

std::int64_t Histogram::total() const {
  return std::accumulate(counts_.begin(), counts_.end(), std::int64_t{0}) + below_ + above_;
}

double Histogram::density(int bin) const {
  const auto t = total();
  return t > 0 ? static_cast<double>(counts_[bin]) / (static_cast<double>(t) * width()) : 0.0;
}

}  // namespace kin
