#pragma once
// What part of which inputs a statistic holds (DESIGN.md: "A merge refuses a part it has seen"):
// per input, an identity of its content and the indices of the frames taken from it. Parts of
// one file split by --frames or --shard hold disjoint frames and merge; a table given twice, a
// copy of it, the same part through stdin, or two runs over overlapping frames do not.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kin {

class PartRecord {
 public:
  // Frame `index` (counted from 0 in its input) of the input whose identity is `source`.
  void add(const std::string& source, std::int64_t index);
  // Adds other's frames; throws kin::Error naming the input and the first frame both hold.
  void merge(const PartRecord& other);
  bool empty() const { return frames_.empty(); }
  std::int64_t frames() const;

  // "SOURCE@A-B/S,C,...;SOURCE@..." (runs of indices with a stride), sources in order; "" when
  // empty. from_text throws kin::Error on a malformed record.
  std::string to_text() const;
  static PartRecord from_text(const std::string& text);

  friend bool operator==(const PartRecord&, const PartRecord&) = default;

 private:
  std::map<std::string, std::vector<std::int64_t>> frames_;  // sorted, no repeats
};

// An input's identity for a PartRecord: its size and a 64-bit FNV-1a hash of its first bytes
// ("SIZE-HASH"; "stream-HASH" when the size is unknown, as for stdin).
std::string content_identity(std::optional<std::uint64_t> size, const void* first_bytes, std::size_t count);

}  // namespace kin
