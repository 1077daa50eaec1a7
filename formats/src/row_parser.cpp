#include "row_parser.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <memory>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

namespace {

[[noreturn]] void bad_token(const LineReader& in, std::int64_t line, const Slot& s, std::string_view tok,
                            const char* want) {
  in.fail_at(line, "column '" + s.label + "': '" + printable(tok) + "' is not " + want);
}

}  // namespace

RowParser::RowParser(const std::vector<Slot>& slots, Frame& frame, std::string row_name)
    : slots_(slots), what_(std::move(row_name)) {
  // Create every column first: adding one may move the others' Column objects.
  frame.reserve(frame.columns().size() + slots.size());
  targets_.reserve(slots.size());
  for (const Slot& s : slots) {
    if (s.kind == SlotKind::Skip) continue;
    const bool integer = s.kind == SlotKind::Integer || s.kind == SlotKind::Logical;
    frame.add(s.column, integer ? ColumnType::Integer : s.kind == SlotKind::Text ? ColumnType::Text : ColumnType::Real);
  }
  for (std::size_t k = 0; k < slots.size(); ++k) {
    const Slot& s = slots[k];
    Target t{s.kind, k};
    switch (s.kind) {
      case SlotKind::Integer:
      case SlotKind::Logical: t.integer = frame.integer(s.column).data(); break;
      case SlotKind::Text: t.text = frame.text(s.column).data(); break;
      case SlotKind::Skip: break;
      default: t.real = frame.real(s.column).data(); break;
    }
    targets_.push_back(t);
  }
}

void RowParser::parse(const LineReader& in, std::string_view line, std::size_t i, std::int64_t line_number) const {
  const char* p = line.data();
  const char* end = p + line.size();
  const std::size_t nf = targets_.size();
  auto field_end = [end](const char* q) {
    while (q < end && *q != ' ' && *q != '\t') ++q;
    return q;
  };
  std::size_t k = 0;
  for (;; ++k) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    if (p == end) break;
    const char* start = p;
    if (k >= nf) {  // counted, reported below
      p = field_end(p);
      continue;
    }
    const Target& t = targets_[k];
    // One pass per field: the number is parsed as the field is scanned.
    switch (t.kind) {
      case SlotKind::Real:
      case SlotKind::Half: {
        double v;
        p = parse_real_field(start, end, v);
        if (p == nullptr)
          bad_token(in, line_number, slots_[t.slot], {start, static_cast<std::size_t>(field_end(start) - start)},
                    "a number");
        t.real[i] = t.kind == SlotKind::Half ? v * 0.5 : v;
        break;
      }
      case SlotKind::Integer:
        p = parse_int_field(start, end, t.integer[i]);
        if (p == nullptr)
          bad_token(in, line_number, slots_[t.slot], {start, static_cast<std::size_t>(field_end(start) - start)},
                    "an integer");
        break;
      case SlotKind::Text:
        p = field_end(start);
        t.text[i].assign(start, p);
        break;
      case SlotKind::Skip: p = field_end(start); break;
      case SlotKind::Logical: {
        p = field_end(start);
        const std::string_view tok(start, static_cast<std::size_t>(p - start));
        if (tok == "T" || tok == "True" || tok == "true" || tok == "1") {
          t.integer[i] = 1;
        } else if (tok == "F" || tok == "False" || tok == "false" || tok == "0") {
          t.integer[i] = 0;
        } else {
          bad_token(in, line_number, slots_[t.slot], tok, "a logical (T or F)");
        }
        break;
      }
    }
  }
  if (k != nf) {
    in.fail_at(line_number, what_ + " has " + std::to_string(k) + " fields, header names " + std::to_string(nf));
  }
}

namespace {

// Parses a batch of rows, in parallel when it is large enough to pay for the threads. The
// frame comes out the same whatever the thread count; of several bad rows, the first is
// reported.
void parse_batch(const LineReader& in, const RowParser& rows, const std::vector<std::string_view>& batch,
                 std::size_t first_row, std::int64_t first_line) {
  const auto count = static_cast<std::int64_t>(batch.size());
  std::int64_t bad = count;
  std::string message;
#pragma omp parallel for schedule(static) if (count >= 4096)
  for (std::int64_t k = 0; k < count; ++k) {
    try {
      rows.parse(in, batch[k], first_row + static_cast<std::size_t>(k), first_line + k);
    } catch (const Error& e) {
#pragma omp critical(kin_row_error)
      if (k < bad) {
        bad = k;
        message = e.what();
      }
    }
  }
  if (bad < count) throw Error(message);
}

}  // namespace

void skip_unkept(std::vector<Slot>& slots, const Reader& reader) {
  for (Slot& s : slots) {
    if (!reader.keeps(s.column)) s.kind = SlotKind::Skip;
  }
}

namespace {

// A row count beyond the rows there are runs into the next frame: say so, not that its header
// is a bad row.
void parse_or_explain(const LineReader& in, const RowParser& rows, const std::vector<std::string_view>& batch,
                      std::size_t first_row, std::int64_t first_line, std::size_t n, const RowFormat& format) {
  try {
    parse_batch(in, rows, batch, first_row, first_line);
  } catch (const Error&) {
    for (std::size_t k = 0; k < batch.size(); ++k) {
      if (!format.starts_frame(batch[k])) continue;
      in.fail_at(first_line + static_cast<std::int64_t>(k),
                 format.count + " says " + std::to_string(n) + ", but the frame's rows end after " +
                     std::to_string(first_row + k) + " (this line starts another frame)");
    }
    throw;
  }
}

// Positions are finite, or nothing computed from them means anything.
void check_positions(const LineReader& in, const Frame& frame, std::size_t first_row, std::size_t rows,
                     std::int64_t first_line) {
  static const char* const kAxes[] = {"x", "y", "z"};
  for (const char* axis : kAxes) {
    const auto index = frame.index_of(axis);
    if (!index || frame.columns()[*index].type() != ColumnType::Real) continue;
    const auto& v = std::get<std::vector<double>>(frame.columns()[*index].data);
    for (std::size_t k = 0; k < rows; ++k) {
      if (std::isfinite(v[first_row + k])) continue;
      in.fail_at(first_line + static_cast<std::int64_t>(k), std::string("position ") + axis + " is " +
                                                                format_number(v[first_row + k]) +
                                                                ": positions must be finite numbers");
    }
  }
}

}  // namespace

void read_rows(LineReader& in, std::size_t n, const std::vector<Slot>& slots, Frame& frame, const RowFormat& format) {
  const std::string& row_name = format.row_name;
  const std::string& what = format.what;
  // Up to a million rows are allocated at once (a frame is usually read whole); beyond that
  // the frame grows as rows arrive.
  constexpr std::size_t kFirst = 1 << 20;
  std::size_t capacity = std::min(n, kFirst);
  frame.resize(capacity);
  auto rows = std::make_unique<RowParser>(slots, frame, row_name);
  std::size_t i = 0;
  while (i < n) {
    std::int64_t first_line = 0;
    const auto& batch = in.next_batch(n - i, first_line);
    const std::size_t got = batch.size();
    if (got == 0) in.expect(what);  // throws: the input ended inside the frame
    if (i + got > capacity) {
      capacity = std::min(n, std::max(2 * capacity, i + got));
      frame.resize(capacity);
      rows = std::make_unique<RowParser>(slots, frame, row_name);  // columns moved
    }
    parse_or_explain(in, *rows, batch, i, first_line, n, format);
    check_positions(in, frame, i, got, first_line);
    i += got;
  }
  if (n == 0) frame.resize(0);
}

}  // namespace kin::formats
