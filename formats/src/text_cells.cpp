#include "text_cells.hpp"

#include <algorithm>
#include <charconv>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

void append_cell(std::string& out, const Column& c, std::size_t i, std::string_view where) {
  switch (c.type()) {
    case ColumnType::Real: append_number(out, std::get<std::vector<double>>(c.data)[i]); return;
    case ColumnType::Integer: append_number(out, std::get<std::vector<std::int64_t>>(c.data)[i]); return;
    case ColumnType::Text: {
      const std::string& s = std::get<std::vector<std::string>>(c.data)[i];
      if (s.empty() || s.find_first_of(" \t\r\n") != std::string::npos) {
        throw Error(std::string(where) + ": text '" + s + "' in column '" + c.name +
                    "' cannot be written as one field (empty or has spaces)");
      }
      out += s;
      return;
    }
  }
}

namespace {

// An upper bound of a row's bytes (text cells at an estimate), so that a frame's text is laid
// out in one allocation: grown by doubling, a 2.6 MB frame was copied through a dozen buffers
// and its pages faulted in twice, a fifth of kin-gradient's time on 10^4 grains x 20 frames.
std::size_t row_bound(const std::vector<const Column*>& columns) {
  std::size_t bytes = 1;
  for (const Column* c : columns) bytes += c == nullptr ? 2 : c->type() == ColumnType::Text ? 16 : 25;
  return bytes;
}

// Rows of numbers only, laid out in one buffer sized for the longest they can be (a real's text
// is at most 25 characters, an integer's 20, each with its separator, and write_number's 32
// bytes of scratch at the end): a resize of the text per number, and the dispatch on the
// column's type per cell, were a fifth of writing a frame. False, nothing written, when a
// column is text.
bool append_numeric_rows(std::string& out, const std::vector<const Column*>& columns, std::size_t first,
                         std::size_t last) {
  struct Cell {
    const double* real = nullptr;
    const std::int64_t* integer = nullptr;
  };
  std::vector<Cell> cells;
  std::size_t row = 1;
  for (const Column* c : columns) {
    Cell cell;
    if (c != nullptr) {
      if (c->type() == ColumnType::Text) return false;
      if (c->type() == ColumnType::Real) cell.real = std::get<std::vector<double>>(c->data).data();
      if (c->type() == ColumnType::Integer) cell.integer = std::get<std::vector<std::int64_t>>(c->data).data();
    }
    row += c == nullptr ? 2 : cell.real != nullptr ? 26 : 21;
    cells.push_back(cell);
  }
  const std::size_t old = out.size();
  out.resize(old + (last - first) * row + 32);
  char* p = out.data() + old;
  for (std::size_t i = first; i < last; ++i) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (k > 0) *p++ = ' ';
      if (cells[k].real != nullptr) {
        p = write_number(p, cells[k].real[i]);
      } else if (cells[k].integer != nullptr) {
        p = std::to_chars(p, p + 24, cells[k].integer[i]).ptr;
      } else {
        *p++ = '0';
      }
    }
    *p++ = '\n';
  }
  out.resize(static_cast<std::size_t>(p - out.data()));
  return true;
}

void append_row(std::string& buf, const std::vector<const Column*>& columns, std::size_t i, std::string_view where) {
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (k > 0) buf += ' ';
    if (columns[k] == nullptr) {
      buf += '0';
    } else {
      append_cell(buf, *columns[k], i, where);
    }
  }
  buf += '\n';
}

}  // namespace

void write_rows(const std::string& head, TextOutput& out, const std::vector<const Column*>& columns, std::size_t n,
                std::string_view where, std::vector<std::string>& text) {
  // Rows are formatted in chunks, in parallel, and written in order: the bytes do not depend
  // on the thread count. Of several unwritable rows, the first chunk's error is reported.
  constexpr std::size_t kChunk = 2048;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  text.resize(16);
  for (std::size_t c0 = 0; c0 < chunks; c0 += text.size()) {
    const auto batch = static_cast<std::int64_t>(std::min(text.size(), chunks - c0));
    std::vector<std::string> errors(static_cast<std::size_t>(batch));
#pragma omp parallel for schedule(static) if (batch > 1)
    for (std::int64_t c = 0; c < batch; ++c) {
      std::string& t = text[static_cast<std::size_t>(c)];
      t.clear();
      t.reserve(kChunk * row_bound(columns));
      const std::size_t first = (c0 + static_cast<std::size_t>(c)) * kChunk;
      try {
        if (!append_numeric_rows(t, columns, first, std::min(n, first + kChunk))) {
          for (std::size_t i = first; i < std::min(n, first + kChunk); ++i) append_row(t, columns, i, where);
        }
      } catch (const Error& e) {
        errors[static_cast<std::size_t>(c)] = e.what();
      }
    }
    for (std::int64_t c = 0; c < batch; ++c) {
      if (!errors[static_cast<std::size_t>(c)].empty()) throw Error(errors[static_cast<std::size_t>(c)]);
    }
    // What came before the rows first, then the chunks as they are (no copy into head).
    if (c0 == 0) out.write(head);
    for (std::int64_t c = 0; c < batch; ++c) out.write(text[static_cast<std::size_t>(c)]);
  }
  if (chunks == 0) out.write(head);
}

void append_rows(std::string& text, const std::vector<const Column*>& columns, std::size_t n, std::string_view where) {
  if (append_numeric_rows(text, columns, 0, n)) return;
  text.reserve(text.size() + n * row_bound(columns));
  for (std::size_t i = 0; i < n; ++i) append_row(text, columns, i, where);
}

}  // namespace kin::formats
