// kin's binary frame stream: frames round-trip bit for bit (every column type, 2D and 3D,
// Lees-Edwards boxes, NaN, infinities, -0, subnormals, empty frames and frames of one grain), from
// a file and from bytes as a pipe gives them; a stream cut short, cut between frames or with a
// flipped bit is refused naming the frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "kin/error.hpp"
#include "kin/formats/frame_source.hpp"
#include "support/io.hpp"
#include "support/random_frame.hpp"
#include "support/temp_dir.hpp"

namespace kin {
namespace {

using formats::Format;

// Frames of one dimension (a stream holds one) with every kind of value a column or the header
// can hold.
std::vector<Frame> awkward_frames(int dim) {
  std::vector<Frame> out;
  {
    Frame f = test::random_frame({.dim = dim, .tilted = true, .n = 7, .seed = static_cast<std::uint64_t>(dim)});
    f.box.set_shear(0.25);
    f.time = 12.5;
    f.step = -3;
    f.meta.set("pressure", 1.5);
    f.meta.set("note", std::string("spaces, \"quotes\", tabs\tand = signs"));
    auto v = f.add_real("odd");
    const double odd[] = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(),
                          -0.0,
                          std::numeric_limits<double>::denorm_min(),
                          std::numeric_limits<double>::max(),
                          5e-324 * 3};
    for (std::size_t i = 0; i < f.size(); ++i) v[i] = odd[i % 7];
    auto big = f.add_integer("big");
    for (std::size_t i = 0; i < f.size(); ++i) {
      big[i] = i % 2 ? std::numeric_limits<std::int64_t>::min() : std::numeric_limits<std::int64_t>::max();
    }
    f.add("label", ColumnType::Text);
    auto label = f.text("label");
    for (std::size_t i = 0; i < f.size(); ++i) label[i] = i == 0 ? "" : "grain " + std::to_string(i) + " é";
    out.push_back(f);
  }
  Frame empty;  // no grain at all, no time
  empty.dim = dim;
  empty.add_real("x"), empty.add_real("y");
  if (dim == 3) empty.add_real("z");
  out.push_back(empty);
  out.push_back(test::random_frame({.dim = dim, .n = 1, .seed = 9}));
  return out;
}

bool same_bits(const Frame& a, const Frame& b) {
  if (!(a == b)) return false;  // reals bit for bit; the box by value
  for (int k = 0; k < 3; ++k) {
    if (std::signbit(a.box.lo[k]) != std::signbit(b.box.lo[k])) return false;
  }
  return true;
}

void round_trips_bit_for_bit(const std::vector<Frame>& frames);

TEST(KinStream, EveryKindOfFrameRoundTripsBitForBitFromAFileAndFromAStream) {
  for (const int dim : {2, 3}) {
    SCOPED_TRACE(dim);
    round_trips_bit_for_bit(awkward_frames(dim));
  }
}

void round_trips_bit_for_bit(const std::vector<Frame>& frames) {
  test::TempDir dir;
  test::write_all(dir.file("a.kinf"), Format::KinStream, frames);
  const auto from_file = test::read_all(dir.file("a.kinf"));
  const auto from_stream = test::read_all_from_memory(test::read_file(dir.file("a.kinf")));
  ASSERT_EQ(from_file.size(), frames.size());
  ASSERT_EQ(from_stream.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_TRUE(same_bits(from_file[k], frames[k])) << "frame " << k;
    EXPECT_TRUE(same_bits(from_stream[k], frames[k])) << "frame " << k;
    EXPECT_EQ(std::isnan(from_file[k].time), std::isnan(frames[k].time));
  }
  // The negative zero and the subnormals are the same bits, not only equal values.
  const auto odd = from_file[0].real("odd");
  EXPECT_TRUE(std::signbit(odd[3]));
  EXPECT_EQ(odd[4], std::numeric_limits<double>::denorm_min());
  // And the file is sniffed by its magic, whatever its name.
  std::filesystem::copy(dir.file("a.kinf"), dir.file("frames.txt"));
  EXPECT_EQ(test::read_all(dir.file("frames.txt")).size(), frames.size());
}

TEST(KinStream, AnEmptyStreamHasNoFrames) {
  test::TempDir dir;
  test::write_all(dir.file("none.kinf"), Format::KinStream, {});
  EXPECT_TRUE(test::read_all(dir.file("none.kinf")).empty());
}

TEST(KinStream, SelectedFramesAndColumnsAreTheSameFrames) {
  test::TempDir dir;
  std::vector<Frame> frames;
  for (std::uint64_t k = 0; k < 6; ++k) frames.push_back(test::random_frame({.dim = 3, .n = 30, .seed = k}));
  test::write_all(dir.file("six.kinf"), Format::KinStream, frames);
  auto r = formats::open_reader(dir.file("six.kinf"));
  Frame f;
  ASSERT_TRUE(r->skip());
  ASSERT_TRUE(r->skip());
  r->select_columns({"id", "vx"});
  ASSERT_TRUE(r->next(f));
  EXPECT_EQ(f.size(), 30u);
  EXPECT_TRUE(f.has("vx") && f.has("x") && f.has("id"));
  EXPECT_FALSE(f.has("vy"));
  EXPECT_EQ(f.real("vx")[5], frames[2].real("vx")[5]);
  EXPECT_EQ(f.real("z")[7], frames[2].real("z")[7]);
  ASSERT_TRUE(r->skip());
  ASSERT_TRUE(r->next(f));
  EXPECT_EQ(f.real("vx")[0], frames[4].real("vx")[0]);
  ASSERT_TRUE(r->skip());
  EXPECT_FALSE(r->next(f));
}

std::string error_reading(const std::string& bytes) {
  return test::error_of([&] { test::read_all_from_memory(bytes, "s.kinf"); });
}

TEST(KinStream, ACutOrDamagedStreamIsRefusedNamingTheFrame) {
  test::TempDir dir;
  std::vector<Frame> frames;
  for (std::uint64_t k = 0; k < 3; ++k) frames.push_back(test::random_frame({.dim = 2, .n = 40, .seed = k}));
  test::write_all(dir.file("three.kinf"), Format::KinStream, frames);
  const std::string bytes = test::read_file(dir.file("three.kinf"));
  // Where each record starts: the header is 16 bytes, a record 12 + length + 4.
  std::vector<std::size_t> starts{16};
  for (int k = 0; k < 3; ++k) {
    std::uint64_t length;
    std::memcpy(&length, bytes.data() + starts.back() + 4, 8);
    starts.push_back(starts.back() + 12 + length + 4);
  }
  // Cut inside frame 1: named.
  EXPECT_EQ(error_reading(bytes.substr(0, starts[1] + 100)),
            "s.kinf: frame 1 is cut short: the stream ends inside its record");
  EXPECT_EQ(error_reading(bytes.substr(0, starts[1] + 5)),
            "s.kinf: frame 1 is cut short: the stream ends inside its record");
  // Cut between frames (a writer that stopped): no end record.
  EXPECT_NE(error_reading(bytes.substr(0, starts[2])).find("stops after 2 frames without its end record"),
            std::string::npos);
  // A flipped bit in frame 2's numbers, or in its length.
  std::string flipped = bytes;
  flipped[starts[2] + 200] = static_cast<char>(flipped[starts[2] + 200] ^ 0x10);
  EXPECT_EQ(error_reading(flipped), "s.kinf: frame 2 is damaged: its checksum does not match its bytes");
  std::string longer = bytes;
  longer[starts[2] + 4] = static_cast<char>(longer[starts[2] + 4] ^ 0x01);
  EXPECT_NE(error_reading(longer).find("frame 2"), std::string::npos) << error_reading(longer);
  // A length damaged to a terabyte is read as far as the stream goes, not allocated: a cut.
  std::string huge = bytes;
  huge[starts[2] + 4 + 5] = static_cast<char>(huge[starts[2] + 4 + 5] ^ 0x01);
  EXPECT_EQ(error_reading(huge), "s.kinf: frame 2 is cut short: the stream ends inside its record");
  // Another version, or bytes after the end.
  std::string v2 = bytes;
  v2[8] = 2;
  EXPECT_NE(error_reading(v2).find("version 2"), std::string::npos);
  EXPECT_NE(error_reading(bytes + "x").find("bytes after the stream's end record"), std::string::npos);
  // The frames before a damaged one are read (a tool writes them on before it stops).
  auto r = formats::open_reader_from_memory(flipped, "s.kinf");
  Frame f;
  EXPECT_TRUE(r->next(f));
  EXPECT_TRUE(r->next(f));
  EXPECT_THROW(r->next(f), Error);
}

}  // namespace
}  // namespace kin
