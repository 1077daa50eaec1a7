// kin tables (kin/formats/table.hpp) read as frames: each frame holds up to kRows rows (fewer
// when that is over kCells cells: a table of 10^5 columns would take 52 GB a frame), columns
// of the table's types (a table that does not say them: real where its first row holds a
// number, else text), and the '# key=value' header lines as metadata, so that the frame tools
// (kin-pdf, kin-fit) read tables too.
#include <algorithm>

#include "backends.hpp"
#include "kin/error.hpp"
#include "row_parser.hpp"
#include "table_header.hpp"

namespace kin::formats {

namespace {

constexpr std::size_t kRows = 1 << 16;
constexpr std::size_t kCells = std::size_t{1} << 22;  // 32 MB of numbers

SlotKind slot_kind(ColumnType type) {
  switch (type) {
    case ColumnType::Integer: return SlotKind::Integer;
    case ColumnType::Real: return SlotKind::Real;
    case ColumnType::Text: return SlotKind::Text;
  }
  return SlotKind::Real;
}

class TableReader : public Reader {
 public:
  explicit TableReader(std::unique_ptr<LineReader> in) : Reader(in->name()), in_(std::move(in)) {
    header_ = read_table_header(*in_);
    std::vector<ColumnType> types = header_.types;
    if (types.empty()) {
      std::string_view first;
      while (in_->peek(first) && trim(first).empty()) in_->next(first);
      const auto cells = in_->peek(first) ? split_row(first, header_.tabs) : std::vector<std::string_view>();
      for (std::size_t k = 0; k < header_.names.size(); ++k) {
        types.push_back(k < cells.size() && cell_type(cells[k]) == ColumnType::Text ? ColumnType::Text
                                                                                    : ColumnType::Real);
      }
    }
    for (std::size_t k = 0; k < header_.names.size(); ++k) {
      slots_.push_back({header_.names[k], header_.names[k], slot_kind(types[k])});
    }
  }

  Format format() const override { return Format::Table; }

  bool read_next(Frame& frame) override {
    frame.clear();
    frame.meta = header_.meta;
    frame.box.periodic = {false, false, false};
    const std::size_t most = std::clamp<std::size_t>(kCells / std::max<std::size_t>(slots_.size(), 1), 1, kRows);
    frame.resize(most);
    RowParser rows(slots_, frame, "table row");
    std::size_t n = 0;
    std::string_view line;
    while (n < most && in_->next(line)) {
      if (trim(line).empty()) continue;
      if (line.front() == '#') in_->fail("a '#' line among the rows (a table's header lines come first)");
      if (header_.tabs) {
        const auto cells = split_row(line, true);
        for (const auto c : cells) {
          if (c.empty()) in_->fail("an empty cell");
        }
      }
      rows.parse(*in_, line, n++, in_->line_number());
    }
    frame.resize(n);
    return n > 0;
  }

  bool skip_next() override {
    Frame f;
    return next(f);
  }

 private:
  std::unique_ptr<LineReader> in_;
  TableHeader header_;
  std::vector<Slot> slots_;
};

}  // namespace

std::unique_ptr<Reader> make_table_reader(std::unique_ptr<LineReader> in) {
  return std::make_unique<TableReader>(std::move(in));
}

}  // namespace kin::formats
