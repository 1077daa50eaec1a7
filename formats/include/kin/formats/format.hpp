#pragma once
// One interface for every trajectory format: open_reader() sniffs the format from content
// (gzip magic, HDF5 signature, kin's frame stream magic, LAMMPS "ITEM:", extxyz count line) and
// accepts "-" for stdin;
// open_writer() writes a file whole or not at all.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kin/frame.hpp"
#include "kin/frame_check.hpp"

namespace kin::formats {

// A format: its name, one row of the backend table (formats/src/backend_table.cpp: how it is
// sniffed, read and written, its aliases and extensions). The formats kin has are named below;
// a format added to the table is a Format by its name without any change here.
// Table: a TSV result table ('#' header lines, a line of names, rows), read only, as frames
// of real columns holding its rows, so that the statistics tools read tables and streams alike.
// Vtk: VTK XML particle files (.vtp, .vtu, their parallel pieces, .pvd collections).
// MercuryData: MercuryDPM's .data files (read only).
// KinStream: kin's binary frame stream between kin tools (.kinf; DESIGN.md), exact and unparsed.
class Format {
 public:
  constexpr explicit Format(std::string_view name) : name_(name) {}
  constexpr std::string_view name() const { return name_; }
  friend constexpr bool operator==(const Format& a, const Format& b) { return a.name_ == b.name_; }
  static const Format LammpsDump, ExtXyz, H5md, Table, Vtk, MercuryData, KinStream;

 private:
  std::string_view name_;
};
inline constexpr Format Format::LammpsDump{"lammps"};
inline constexpr Format Format::ExtXyz{"extxyz"};
inline constexpr Format Format::H5md{"h5md"};
inline constexpr Format Format::Table{"table"};
inline constexpr Format Format::Vtk{"vtk"};
inline constexpr Format Format::MercuryData{"mercurydpm"};
inline constexpr Format Format::KinStream{"kin"};

std::string_view to_string(Format format);  // "lammps", "extxyz", "h5md", "table", "vtk", "mercurydpm", "kin"
// A format by its name or an alias (dump, lammpstrj, xyz, h5, hdf5, vtp, ...).
std::optional<Format> parse_format(std::string_view name);
// The format a file name implies by its extension (".gz" looked through), if any.
std::optional<Format> format_from_extension(std::string_view path);
// The names (and, with aliases, every other name) of the formats kin writes, for --to.
std::vector<std::string> writable_format_names(bool with_aliases = false);

class Reader {
 public:
  virtual ~Reader() = default;
  // Reads the next frame into `frame` (its previous content is replaced). Returns false only at
  // a clean end of input, at a frame boundary; a truncated or malformed frame throws
  // kin::Error naming the file and line. Every frame returned holds the frame model's
  // invariants (kin::check_frame) and the dimension of the input's first frame: a frame that
  // does not is an error naming it, whatever the format.
  bool next(Frame& frame);
  // Passes over the next frame without parsing its numbers; same contract as next().
  bool skip();
  virtual Format format() const = 0;
  // Whether the input was compressed, and how: "gzip" or "zstd" ("" when not).
  bool compressed() const { return !compression_.empty(); }
  const std::string& compression() const { return compression_; }
  void set_compression(std::string how) { compression_ = std::move(how); }  // (open_reader's)
  // What a user should know of how the input was read (a box made up around the points, ids
  // given in file order), each once, and what may make the numbers less than they should be
  // (positions stored in single precision); filled as frames are read.
  virtual const std::vector<std::string>& notes() const;
  virtual const std::vector<std::string>& warnings() const;
  const std::string& name() const { return name_; }
  // Whether the last frame read had no step of its own (an extended XYZ frame without
  // Timestep=, a MercuryDPM .data frame, a VTK file with neither a step nor a number in its
  // name): its step is then its index in the file, and FrameSource numbers such frames over all
  // its inputs, as they would be numbered read as one stream.
  bool stepless() const { return stepless_; }
  // What identifies the input's content (its size and a hash of its first bytes), set by
  // open_reader. (Statistics identify frames by what they hold instead: kin/part.hpp.)
  const std::string& identity() const { return identity_; }
  void set_identity(std::string identity) { identity_ = std::move(identity); }

  // Frames read after this need hold only these columns (empty, the default: all of them),
  // so that a tool that reads three columns of ten does not pay for parsing ten. The
  // positions x, y, z and the ids are always kept (the box and the dimension may be worked out
  // from the positions, and ids and positions identify a frame: kin/part.hpp); a reader may keep
  // more (tables keep all). What is passed over is not parsed:
  // a bad number there goes unnoticed, a missing field does not.
  void select_columns(std::vector<std::string> columns) { selection_ = std::move(columns); }
  const std::vector<std::string>& selected_columns() const { return selection_; }
  // Whether frames keep `column` (when the input has it).
  bool keeps(std::string_view column) const;

  // The dimension of the frames, when the user knows it (2 or 3; 0, the default: from the
  // input). Formats that say it (H5MD, extended XYZ's dimension=) must agree. A LAMMPS dump
  // does not say it: without this, its first frame decides (2D when it has no z, or every z
  // and vz is exactly 0, as LAMMPS writes 2D runs), and a later frame that breaks the rule is
  // an error naming its line.
  void set_dimension(int dim) { dimension_ = dim; }
  int dimension() const { return dimension_; }

 protected:
  explicit Reader(std::string name) : name_(std::move(name)) {}
  // What a format implements: next() and skip() without the checks every format shares.
  virtual bool read_next(Frame& frame) = 0;
  virtual bool skip_next() = 0;
  // Said by read_next of a frame without a step (next() sets it false before each frame).
  void mark_stepless() { stepless_ = true; }

 private:
  std::string name_;
  std::int64_t frames_ = 0;  // read or passed over, for messages
  DimensionCheck dimension_check_;
  std::vector<std::string> selection_;
  int dimension_ = 0;
  std::string compression_;
  std::string identity_ = "unknown";
  bool stepless_ = false;
};

class Writer {
 public:
  virtual ~Writer() = default;  // without close(), a file being written is removed
  // Writes a frame; one that breaks the frame model's invariants (kin::check_frame), or whose
  // dimension is not the first frame's, is refused before a byte of it is written, so that what
  // kin writes kin reads back.
  void write(const Frame& frame);
  // Text formats can lay a frame out apart from writing it, so that a tool lays out several
  // frames at once and puts them in order: encode() replaces `out` with the frame's bytes and
  // touches nothing shared (it may run on several threads at once, on one thread each);
  // `index` is the number of frames written before this one. Formats that cannot (H5MD)
  // return false. put() writes what encode() made, as write() would have. Checked as write().
  bool encode(const Frame& frame, std::int64_t index, std::string& out) const;
  virtual void put(std::string_view encoded);
  // Flushes and commits: the file appears under its name only now. Throws on any I/O error
  // (a full disk is a failure, not a shorter file).
  virtual void close() = 0;

 protected:
  // What a format implements: write() and encode() without the checks every format shares.
  virtual void write_next(const Frame& frame) = 0;
  virtual bool encode_next(const Frame& frame, std::int64_t index, std::string& out) const;

 private:
  void check(const Frame& frame) const;
  mutable std::atomic<int> dim_{0};  // the first frame's (encode() runs on several threads)
};

// A text file written whole or not at all, as the writers write theirs: "-" is stdout, a name
// ending in ".gz" is gzip-compressed, a device, FIFO or pipe is written straight through, a
// symlink's target is replaced. Destroyed without close(), nothing appears.
class TextFile {
 public:
  explicit TextFile(const std::string& path);
  ~TextFile();
  TextFile(TextFile&&) noexcept;
  TextFile& operator=(TextFile&&) noexcept;
  void write(std::string_view bytes);
  // Flushes and commits; throws kin::Error on any I/O error.
  void close();
  // Whether it is written straight through (stdout, a pipe, a device), not a file replaced whole.
  bool direct() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// How long reading an H5MD file may take to open it or to read one frame before the file is
// refused (libhdf5 loops forever on some damaged files), in seconds; 0, the default: 10 s plus
// 1 s per 100 MB of the file, or KIN_H5MD_TIME_LIMIT when set. For the readers opened after.
void set_h5md_time_limit(double seconds);

// Writes bytes to path whole or not at all (a temporary in the same folder, renamed).
void write_file_atomically(const std::string& path, std::string_view bytes);

// Removes the temporaries that writing `path` left behind in an earlier process that was
// killed before it could (".NAME.tmpPID", PID no longer running): a resumed run's clean-up.
void remove_stale_temporaries(const std::string& path);

// Installs handlers for SIGTERM, SIGINT, SIGHUP and SIGPIPE that remove the temporaries of the
// files being written, then end the process by the same signal (a tool's main calls it; a
// signal already ignored stays ignored).
void remove_temporaries_on_signals();

// path "-" reads stdin (not for H5MD, which needs a seekable file). H5MD is read in a process of
// its own, kin's program kin-h5md-reader (found beside the program or the Python module that
// runs this code, else on PATH, or where KIN_H5MD_READER says; KIN_H5MD_READER=in-process reads
// in this process): libhdf5 crashes or loops on some damaged files, and then that is a
// kin::Error naming the file and the frame, as any other damage.
std::unique_ptr<Reader> open_reader(const std::string& path);
// Reads from bytes held in memory; `name` is used in messages. H5MD works too.
std::unique_ptr<Reader> open_reader_from_memory(std::string bytes, std::string name);
// path "-" writes stdout (not for H5MD). A path ending in ".gz" is gzip-compressed (text
// formats).
std::unique_ptr<Writer> open_writer(const std::string& path, Format format);

}  // namespace kin::formats
