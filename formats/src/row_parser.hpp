#pragma once
// The per-particle row parser shared by the text readers: one whitespace-separated field per
// slot, each parsed with std::from_chars straight into its frame column.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "kin/formats/format.hpp"
#include "kin/frame.hpp"
#include "line_reader.hpp"

namespace kin::formats {

// Half: stored as value / 2; Skip: a field passed over unparsed (a column not asked for).
enum class SlotKind { Integer, Real, Half, Text, Logical, Skip };

struct Slot {
  std::string label;   // name in the file, for messages
  std::string column;  // frame column it fills
  SlotKind kind;
};

class RowParser {
 public:
  // Creates (or finds) every slot's column in frame, already sized. row_name names a row in
  // messages ("ATOMS line"). The slots must outlive the parser.
  RowParser(const std::vector<Slot>& slots, Frame& frame, std::string row_name);
  // Parses row i from text that is line `line_number` of in; throws "name:line: ..." on a bad
  // token or a wrong field count. Rows are independent: threads may parse different rows.
  void parse(const LineReader& in, std::string_view line, std::size_t i, std::int64_t line_number) const;

 private:
  struct Target {  // small, for the inner loop
    SlotKind kind;
    std::size_t slot;  // index into slots_
    double* real = nullptr;
    std::int64_t* integer = nullptr;
    std::string* text = nullptr;
  };
  // Not a copy (72 bytes a column, as much again as the frame's own at 10^5 columns): the
  // slots outlive the parser, a reader's member or read_rows' argument.
  const std::vector<Slot>& slots_;
  std::vector<Target> targets_;
  std::string what_;
};

// Passes over the fields of the columns the reader does not keep (Reader::select_columns).
void skip_unkept(std::vector<Slot>& slots, const Reader& reader);

// How a text format's frame is read: what its rows are called in messages, and how the start
// of the next frame looks (so that a count larger than the rows gets a message of its own).
struct RowFormat {
  std::string row_name;  // "ATOMS line"
  std::string what;      // "an ATOMS line", for the truncation message
  std::string count;     // "NUMBER OF ATOMS", what announced the rows
  std::function<bool(std::string_view line)> starts_frame;
};

// Reads n rows into frame (columns created from slots). Past a million rows the frame grows
// as rows arrive, so a header announcing 10^12 particles in a truncated file fails at its end
// instead of allocating first. Positions (x, y, z) must be finite: a NaN or an infinity there
// is an error naming its line.
void read_rows(LineReader& in, std::size_t n, const std::vector<Slot>& slots, Frame& frame, const RowFormat& format);

}  // namespace kin::formats
