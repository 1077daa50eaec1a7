#include "kin/part.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

void PartRecord::add(const std::string& source, std::int64_t index) {
  auto& v = frames_[source];
  // Frames come in order: appending is the common case.
  if (v.empty() || v.back() < index) {
    v.push_back(index);
    return;
  }
  const auto at = std::lower_bound(v.begin(), v.end(), index);
  if (at == v.end() || *at != index) v.insert(at, index);
}

void PartRecord::merge(const PartRecord& other) {
  for (const auto& [source, theirs] : other.frames_) {
    auto& mine = frames_[source];
    std::vector<std::int64_t> both;
    std::set_intersection(mine.begin(), mine.end(), theirs.begin(), theirs.end(), std::back_inserter(both));
    if (!both.empty()) {
      throw Error("it holds frame " + std::to_string(both.front()) + " of input " + source + " (" +
                  std::to_string(both.size()) + " frames in all) that another part holds already");
    }
    std::vector<std::int64_t> joined;
    std::merge(mine.begin(), mine.end(), theirs.begin(), theirs.end(), std::back_inserter(joined));
    mine = std::move(joined);
  }
}

std::int64_t PartRecord::frames() const {
  std::int64_t n = 0;
  for (const auto& [source, v] : frames_) n += static_cast<std::int64_t>(v.size());
  return n;
}

std::string PartRecord::to_text() const {
  std::string out;
  for (const auto& [source, v] : frames_) {
    if (!out.empty()) out += ';';
    out += source;
    out += '@';
    // Runs of equal strides: 0-9 (stride 1), 1-97/4, a lone index as it is.
    for (std::size_t k = 0; k < v.size();) {
      std::size_t end = k + 1;
      const std::int64_t stride = end < v.size() ? v[end] - v[k] : 1;
      while (end < v.size() && v[end] - v[end - 1] == stride) ++end;
      if (k > 0) out += ',';
      out += std::to_string(v[k]);
      if (end - k > 1) {
        out += '-' + std::to_string(v[end - 1]);
        if (stride != 1) out += '/' + std::to_string(stride);
      }
      k = end;
    }
  }
  return out;
}

PartRecord PartRecord::from_text(const std::string& text) {
  PartRecord r;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    const auto at = item.rfind('@');
    if (at == std::string::npos || at == 0) throw Error("part record '" + item + "' has no SOURCE@FRAMES");
    const std::string source = item.substr(0, at);
    std::size_t p = at + 1;
    while (p < item.size()) {
      std::size_t q = item.find(',', p);
      if (q == std::string::npos) q = item.size();
      const std::string run = item.substr(p, q - p);
      const auto dash = run.find('-'), slash = run.find('/');
      const auto first = parse_int(run.substr(0, std::min(dash, run.size())));
      const auto last = dash == std::string::npos ? first : parse_int(run.substr(dash + 1, slash - dash - 1));
      const auto stride =
          slash == std::string::npos ? std::optional<std::int64_t>(1) : parse_int(run.substr(slash + 1));
      if (!first || !last || !stride || *stride < 1 || *last < *first || *first < 0 ||
          (*last - *first) / *stride > 1000000000) {
        throw Error("part record: '" + run + "' is not FIRST[-LAST[/STRIDE]]");
      }
      for (std::int64_t k = *first; k <= *last; k += *stride) r.add(source, k);
      p = q + 1;
    }
    start = end + 1;
  }
  return r;
}

std::string content_identity(std::optional<std::uint64_t> size, const void* first_bytes, std::size_t count) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64
  const auto* p = static_cast<const unsigned char*>(first_bytes);
  for (std::size_t k = 0; k < count; ++k) h = (h ^ p[k]) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return (size ? std::to_string(*size) : std::string("stream")) + "-" + hex;
}

}  // namespace kin
