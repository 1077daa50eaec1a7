// Reading time grows with the column and metadata count, not with its square (issue 34, item
// 14: 10k, 20k, 40k columns took 0.10, 0.24, 1.14 s, and 2M never finished): a frame of 10^5
// columns, or of 10^5 metadata entries, is read in under a second in every format that holds
// them, and one of twice as many in at most 2.5 times as long. On a shared machine each time is
// the process's CPU time (the other programs' load left out), the best of five reads, the two
// sizes taken in turn; each read starts with the freed memory given back to the system, as a
// tool's process starts with none (else 10^5 columns reuse the pages of the read before, while
// 2x10^5, past glibc's trim threshold, fault theirs in each time: the allocator's step, not kin's).
#include <gtest/gtest.h>
#include <malloc.h>
#include <time.h>

#include <algorithm>
#include <functional>
#include <string>

#include "kin/formats/format.hpp"
#include "kin/formats/table.hpp"
#include "support/io.hpp"
#include "support/temp_dir.hpp"

namespace kin {
namespace {

constexpr std::size_t kColumns = 100000;
constexpr std::size_t kRows = 2;

std::string names(std::size_t n, const char* separator) {
  std::string out;
  for (std::size_t k = 0; k < n; ++k) out += (k ? separator : "") + ("c" + std::to_string(k));
  return out;
}

std::string row(std::size_t r, std::size_t n, char separator) {
  std::string out = std::to_string(r + 1) + separator + "1.5" + separator + "2.5" + separator + "0.5";
  for (std::size_t k = 0; k < n; ++k) (out += separator) += "1";
  return out + "\n";
}

// n extra columns (columns) or n metadata entries (not columns), kRows grains.
std::string extxyz(std::size_t n, bool columns) {
  std::string props = "id:I:1:pos:R:3", meta;
  for (std::size_t k = 0; columns && k < n; ++k) props += ":c" + std::to_string(k) + ":R:1";
  for (std::size_t k = 0; !columns && k < n; ++k) meta += " m" + std::to_string(k) + "=" + std::to_string(k);
  std::string out = std::to_string(kRows) + "\nLattice=\"10 0 0 0 10 0 0 0 10\" Properties=" + props + meta + "\n";
  for (std::size_t r = 0; r < kRows; ++r) out += row(r, columns ? n : 0, ' ');
  return out;
}

std::string lammps_dump(std::size_t n) {
  std::string out = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" + std::to_string(kRows) +
                    "\nITEM: BOX BOUNDS pp pp pp\n0 10\n0 10\n0 10\nITEM: ATOMS id x y z " + names(n, " ") + "\n";
  for (std::size_t r = 0; r < kRows; ++r) out += row(r, n, ' ');
  return out;
}

// A kin table of n + 4 columns (columns) or of 4 columns and n header lines.
std::string table(std::size_t n, bool columns) {
  std::string out;
  for (std::size_t k = 0; !columns && k < n; ++k) out += "# m" + std::to_string(k) + "=" + std::to_string(k) + "\n";
  out += "id\tx\ty\tz" + std::string(columns ? "\t" : "") + names(columns ? n : 0, "\t") + "\n";
  for (std::size_t r = 0; r < kRows; ++r) out += row(r, columns ? n : 0, '\t');
  return out;
}

std::string kin_stream(std::size_t n, bool columns) {
  Frame f;
  f.resize(kRows);
  for (const char* c : {"x", "y", "z"}) f.add_real(c);
  f.box.lengths = {10.0, 10.0, 10.0};
  for (std::size_t k = 0; columns && k < n; ++k) f.add_real("c" + std::to_string(k));
  for (std::size_t k = 0; !columns && k < n; ++k) f.meta.set("m" + std::to_string(k), std::to_string(k));
  test::TempDir dir;
  test::write_all(dir.file("wide.kinf"), formats::Format::KinStream, {f});
  return test::read_file(dir.file("wide.kinf"));
}

// Reads every frame (or the table) of bytes; the frame's columns and metadata entries.
std::size_t read_frames(const std::string& bytes) {
  auto reader = formats::open_reader_from_memory(bytes, "wide");
  Frame f;
  std::size_t held = 0;
  while (reader->next(f)) held = f.columns().size() + f.meta.entries().size();
  return held;
}

std::size_t read_whole_table(const std::string& bytes) {
  const Table t = formats::read_table_from_memory(bytes, "wide.tsv");
  return t.columns().size() + t.meta.entries().size();
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Times {
  double once = 1e9, twice = 1e9;  // seconds, the best of the reads of n and of 2n
};

// Each kind: the bytes for a size, and how they are read (returning what the reading held,
// checked, so that nothing is optimised away).
Times time_reading(const std::function<std::string(std::size_t)>& make,
                   const std::function<std::size_t(const std::string&)>& read) {
  const std::string small = make(kColumns), big = make(2 * kColumns);
  Times t;
  for (int k = 0; k < 5; ++k) {
    for (const bool twice : {false, true}) {
      malloc_trim(0);
      const double start = cpu_seconds();
      const std::size_t held = read(twice ? big : small);
      const double took = cpu_seconds() - start;
      EXPECT_GE(held, (twice ? 2 : 1) * kColumns);
      double& best = twice ? t.twice : t.once;
      best = std::min(best, took);
    }
  }
  return t;
}

void expect_linear(const Times& t) {
  EXPECT_LT(t.once, 1.0) << "seconds to read 10^5";
  EXPECT_LE(t.twice, 2.5 * t.once) << "reading 2x10^5 took " << t.twice << " s, 10^5 " << t.once << " s";
}

TEST(WideFiles, ExtendedXyzOfManyColumnsIsReadInTimeLinearInThem) {
  expect_linear(time_reading([](std::size_t n) { return extxyz(n, true); }, read_frames));
}

TEST(WideFiles, ExtendedXyzOfManyMetadataEntriesIsReadInTimeLinearInThem) {
  expect_linear(time_reading([](std::size_t n) { return extxyz(n, false); }, read_frames));
}

TEST(WideFiles, ALammpsDumpOfManyColumnsIsReadInTimeLinearInThem) {
  expect_linear(time_reading(lammps_dump, read_frames));
}

TEST(WideFiles, AKinStreamOfManyColumnsOrMetadataEntriesIsReadInTimeLinearInThem) {
  expect_linear(time_reading([](std::size_t n) { return kin_stream(n, true); }, read_frames));
  expect_linear(time_reading([](std::size_t n) { return kin_stream(n, false); }, read_frames));
}

TEST(WideFiles, ATableOfManyColumnsOrHeaderLinesIsReadInTimeLinearInThem) {
  expect_linear(time_reading([](std::size_t n) { return table(n, true); }, read_whole_table));
  expect_linear(time_reading([](std::size_t n) { return table(n, false); }, read_whole_table));
  // And as frames (kin-pdf reads a table so).
  expect_linear(time_reading([](std::size_t n) { return table(n, true); }, read_frames));
}

TEST(WideFiles, ANameGivenTwiceAmongManyIsStillRefused) {
  std::string dump = lammps_dump(kColumns);
  dump.replace(dump.find(" c99999\n"), 8, " c5\n");
  EXPECT_EQ(test::error_of([&] { read_frames(dump); }), "wide:9: column 'c5' is named twice in ITEM: ATOMS");
  std::string xyz = extxyz(kColumns, true);
  xyz.replace(xyz.find(":c99999:"), 8, ":c7:");
  EXPECT_EQ(test::error_of([&] { read_frames(xyz); }), "wide:2: Properties names 'c7' twice");
}

}  // namespace
}  // namespace kin
