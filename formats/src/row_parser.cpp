#include "row_parser.hpp"

#include <algorithm>
#include <charconv>
#include <memory>

#include "kin/number_format.hpp"

namespace kin::formats {

namespace {

[[noreturn]] void bad_token(const LineReader& in, const Slot& s, std::string_view tok, const char* want) {
  in.fail("column '" + s.label + "': '" + std::string(tok) + "' is not " + want);
}

}  // namespace

RowParser::RowParser(const std::vector<Slot>& slots, Frame& frame, std::string row_name)
    : slots_(slots), what_(std::move(row_name)) {
  // Create every column first: adding one may move the others' Column objects.
  for (const Slot& s : slots) {
    const bool integer = s.kind == SlotKind::Integer || s.kind == SlotKind::Logical;
    frame.add(s.column, integer ? ColumnType::Integer
                                : s.kind == SlotKind::Text ? ColumnType::Text : ColumnType::Real);
  }
  for (std::size_t k = 0; k < slots.size(); ++k) {
    const Slot& s = slots[k];
    Target t{s.kind, k};
    switch (s.kind) {
      case SlotKind::Integer:
      case SlotKind::Logical: t.integer = frame.integer(s.column).data(); break;
      case SlotKind::Text: t.text = frame.text(s.column).data(); break;
      default: t.real = frame.real(s.column).data(); break;
    }
    targets_.push_back(t);
  }
}

void RowParser::parse(const LineReader& in, std::string_view line, std::size_t i) {
  const char* p = line.data();
  const char* end = p + line.size();
  const std::size_t nf = targets_.size();
  std::size_t k = 0;
  for (;; ++k) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    if (p == end) break;
    const char* start = p;
    while (p < end && *p != ' ' && *p != '\t') ++p;
    if (k >= nf) continue;  // counted, reported below
    const Target& t = targets_[k];
    const char* s = *start == '+' ? start + 1 : start;  // from_chars refuses a leading '+'
    switch (t.kind) {
      case SlotKind::Integer: {
        const auto r = std::from_chars(s, p, t.integer[i]);
        if (r.ec != std::errc() || r.ptr != p || s == p) {
          bad_token(in, slots_[t.slot], {start, static_cast<std::size_t>(p - start)}, "an integer");
        }
        break;
      }
      case SlotKind::Real:
      case SlotKind::Half: {
        double v;
        if (!parse_real(start, p, v)) {
          bad_token(in, slots_[t.slot], {start, static_cast<std::size_t>(p - start)}, "a number");
        }
        t.real[i] = t.kind == SlotKind::Half ? v * 0.5 : v;
        break;
      }
      case SlotKind::Text: t.text[i].assign(start, p); break;
      case SlotKind::Logical: {
        const std::string_view tok(start, static_cast<std::size_t>(p - start));
        if (tok == "T" || tok == "True" || tok == "true" || tok == "1") {
          t.integer[i] = 1;
        } else if (tok == "F" || tok == "False" || tok == "false" || tok == "0") {
          t.integer[i] = 0;
        } else {
          bad_token(in, slots_[t.slot], tok, "a logical (T or F)");
        }
        break;
      }
    }
  }
  if (k != nf) {
    in.fail(what_ + " has " + std::to_string(k) + " fields, header names " + std::to_string(nf));
  }
}

void read_rows(LineReader& in, std::size_t n, const std::vector<Slot>& slots, Frame& frame, const std::string& row_name,
               const std::string& what) {
  constexpr std::size_t kFirst = 1 << 12;
  std::size_t capacity = std::min(n, kFirst);
  frame.resize(capacity);
  auto rows = std::make_unique<RowParser>(slots, frame, row_name);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == capacity) {
      capacity = std::min(n, 2 * capacity);
      frame.resize(capacity);
      rows = std::make_unique<RowParser>(slots, frame, row_name);  // columns moved
    }
    rows->parse(in, in.expect(what), i);
  }
  if (n == 0) frame.resize(0);
}

}  // namespace kin::formats
