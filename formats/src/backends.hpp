#pragma once
// The format backends behind open_reader / open_writer; each lives in its own file, and the
// backend table (backend_table.cpp) has a row for each.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "byte_source.hpp"
#include "kin/formats/format.hpp"
#include "line_reader.hpp"

namespace kin::formats {

std::unique_ptr<Reader> make_lammps_dump_reader(std::unique_ptr<LineReader> in);
std::unique_ptr<Writer> make_lammps_dump_writer(const std::string& path);
std::unique_ptr<Reader> make_extxyz_reader(std::unique_ptr<LineReader> in);
std::unique_ptr<Writer> make_extxyz_writer(const std::string& path);
std::unique_ptr<Reader> make_table_reader(std::unique_ptr<LineReader> in);
// H5MD reads a file on disk, or an in-memory image (name used in messages).
std::unique_ptr<Reader> make_h5md_reader(const std::string& path);
std::unique_ptr<Reader> make_h5md_reader_from_memory(std::string bytes, const std::string& name);
std::unique_ptr<Writer> make_h5md_writer(const std::string& path);
// The frames an H5MD reader's file holds (make_h5md_reader's; for its process, below).
std::uint64_t h5md_frame_count(const Reader& reader);
// H5MD read by the reader above in a process of its own, kin-h5md-reader (h5md_channel.hpp):
// what the backend table reads H5MD with. KIN_H5MD_READER=in-process reads in this process.
std::unique_ptr<Reader> make_h5md_child_reader(const std::string& path);
std::unique_ptr<Reader> make_h5md_child_reader_from_memory(std::string bytes, const std::string& name);
// VTK XML: the bytes of the file sniffed (read whole) and its path (for the files beside it).
std::unique_ptr<Reader> make_vtk_reader(std::string bytes, const std::string& name);
std::unique_ptr<Writer> make_vtk_writer(const std::string& path);
// A text input's lines, gzip or zstd undone ('-' is stdin).
std::unique_ptr<LineReader> open_text_lines(const std::string& path);
std::unique_ptr<LineReader> open_text_lines_from_memory(std::string bytes, const std::string& name);
std::unique_ptr<Reader> make_mercury_reader(std::unique_ptr<LineReader> in);
bool looks_like_mercury(std::string_view first_line);
// The .restart beside a MercuryDPM .data file (run.data and run.data.N: run.restart).
std::string mercury_restart_path(const std::string& data_path);

// A row of the backend table: how a format is recognised from content (never by name), read and
// written. A format has one of the ways of reading: binary (magic at the start: HDF5, read from
// a file or from bytes in memory), whole text (its first line matched, read whole: VTK's XML),
// or text lines (its first line matched, read line by line).
struct Backend {
  Format format;
  std::string_view title;                    // as messages name it ("H5MD")
  std::vector<std::string_view> aliases;     // other names for --to
  std::vector<std::string_view> extensions;  // without the dot
  std::vector<std::string_view> prefixes;    // of a file name without an extension (LAMMPS's "dump.")
  // What its content starts with, for the message on an unknown format ("a LAMMPS dump has
  // 'ITEM: ...'"); for a binary format said apart ("H5MD is HDF5").
  std::string_view looks;
  std::string_view magic;      // binary
  std::string_view container;  // a binary format's kind of file, for messages ("HDF5")
  std::function<std::unique_ptr<Reader>(const std::string& path)> read_file;
  std::function<std::unique_ptr<Reader>(std::string bytes, const std::string& name)> read_memory;
  // Binary read as a stream of bytes (a pipe, stdin, a file): kin's frame stream.
  std::function<std::unique_ptr<Reader>(std::unique_ptr<ByteSource> in, const std::string& name)> read_stream;
  // Text: whether the first non-blank line is this format's; fallback lines are tried after
  // every format's own (a TSV without kin's '#' lines).
  std::function<bool(std::string_view line)> first_line, fallback_line;
  std::function<std::unique_ptr<Reader>(std::string bytes, const std::string& name)> read_whole;
  std::function<std::unique_ptr<Reader>(std::unique_ptr<LineReader> in)> read_lines;
  std::function<std::unique_ptr<Writer>(const std::string& path)> write;  // empty: read only
  std::string_view why_not_written;                                       // then: why
};
const std::vector<Backend>& backends();
const Backend& backend(Format format);  // throws kin::Error for a format not in the table

}  // namespace kin::formats
