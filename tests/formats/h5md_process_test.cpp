// H5MD read in kin's reader process (kin-h5md-reader) gives what the reader gives in process
// (KIN_H5MD_READER=in-process), byte for byte, whatever the order of reads, skips and settings;
// its errors and notes arrive as they were; no child outlives its reader.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <functional>
#include <thread>

#include "kin/error.hpp"
#include "support/io.hpp"
#include "support/random_frame.hpp"
#include "support/temp_dir.hpp"

namespace kin {
namespace {

// Runs fn with KIN_H5MD_READER=in-process, then puts back the reader process the tests were
// given (tests/CMakeLists.txt).
template <class Fn>
auto in_process(Fn fn) {
  const char* given = std::getenv("KIN_H5MD_READER");
  const std::string saved = given ? given : "";
  setenv("KIN_H5MD_READER", "in-process", 1);
  struct Restore {
    std::string saved;
    ~Restore() {
      if (saved.empty()) {
        unsetenv("KIN_H5MD_READER");
      } else {
        setenv("KIN_H5MD_READER", saved.c_str(), 1);
      }
    }
  } restore{saved};
  return fn();
}

// What a reader gives for a script of calls ('n' next, 's' skip), as kin frame stream bytes
// (every field, bit for bit), the calls' results and the notes at the end.
struct Reading {
  std::string frames, results, notes;
  bool operator==(const Reading&) const = default;
};
Reading read_script(const std::string& path, const std::string& script,
                    const std::function<void(formats::Reader&)>& set = {}) {
  test::TempDir dir;
  auto r = formats::open_reader(path);
  if (set) set(*r);
  auto w = formats::open_writer(dir.file("out.kinf"), formats::Format::KinStream);
  Reading out;
  Frame f;
  for (const char c : script) {
    const bool got = c == 'n' ? r->next(f) : r->skip();
    out.results += got ? c : '-';
    if (got && c == 'n') w->write(f);
  }
  w->close();
  out.frames = test::read_file(dir.file("out.kinf"));
  for (const auto& n : r->notes()) out.notes += n + "\n";
  return out;
}

std::vector<Frame> some_frames(int dim, int count) {
  std::vector<Frame> frames;
  for (int k = 0; k < count; ++k) {
    frames.push_back(test::random_frame({.dim = dim, .tilted = k % 2 == 1, .n = 40, .seed = 11u + k}));
    frames.back().step = 100 * k;
    frames.back().meta.set("pressure", 1.0 + k);
  }
  return frames;
}

TEST(H5mdProcess, GivesWhatTheReaderGivesInProcessWhateverTheCalls) {
  test::TempDir dir;
  test::write_all(dir.file("a.h5"), formats::Format::H5md, some_frames(3, 9));
  test::write_all(dir.file("b.h5"), formats::Format::H5md, some_frames(2, 5));
  // The reader process is the one reading (without it, nothing is read).
  const std::string given = std::getenv("KIN_H5MD_READER") ? std::getenv("KIN_H5MD_READER") : "";
  setenv("KIN_H5MD_READER", "/nonexistent/kin-h5md-reader", 1);
  EXPECT_NE(test::error_of([&] { formats::open_reader(dir.file("a.h5")); }).find("KIN_H5MD_READER=/nonexistent"),
            std::string::npos);
  setenv("KIN_H5MD_READER", given.c_str(), 1);
  // In a row (read ahead), passed over (sent on lazily), read ahead then passed over, past the end.
  for (const std::string script :
       {"nnnnnnnnnnn", "snsnsnsnsnn", "ssssnnssn", "nnnsnnnssnsnnn", "nnnnnnnnnsnn", "sssssssssssn", "nn", "n"}) {
    for (const auto* file : {"a.h5", "b.h5"}) {
      const auto path = dir.file(file);
      const auto child = read_script(path, script);
      const auto here = in_process([&] { return read_script(path, script); });
      EXPECT_EQ(child, here) << file << " " << script;
      EXPECT_FALSE(child.frames.empty());
    }
  }
  // A column selection and the dimension, set before the first read.
  const auto set = [](formats::Reader& r) {
    r.select_columns({"vx", "mol"});
    r.set_dimension(3);
  };
  const auto path = dir.file("a.h5");
  EXPECT_EQ(read_script(path, "nnnsnn", set), in_process([&] { return read_script(path, "nnnsnn", set); }));
}

TEST(H5mdProcess, SettingsChangedBetweenReadsAreTheNextReadsSettings) {
  test::TempDir dir;
  test::write_all(dir.file("a.h5"), formats::Format::H5md, some_frames(3, 6));
  const auto read = [&] {
    auto r = formats::open_reader(dir.file("a.h5"));
    std::vector<std::size_t> columns;
    Frame f;
    for (int k = 0; k < 6 && r->next(f); ++k) {
      columns.push_back(f.columns().size());
      // After frames read ahead, a selection: they are read again with it.
      if (k == 2) r->select_columns({"vx"});
    }
    return columns;
  };
  const auto child = read();
  EXPECT_EQ(child, in_process(read));
  EXPECT_LT(child.back(), child.front());
}

TEST(H5mdProcess, ErrorsAndNotesArriveAsTheReaderGaveThem) {
  test::TempDir dir;
  test::write_all(dir.file("a.h5"), formats::Format::H5md, some_frames(2, 3));
  const auto wrong_dim = [&] {
    return test::error_of([&] {
      auto r = formats::open_reader(dir.file("a.h5"));
      r->set_dimension(3);
      Frame f;
      r->next(f);
    });
  };
  EXPECT_EQ(wrong_dim(), in_process(wrong_dim));
  EXPECT_NE(wrong_dim().find("the file's box is 2D, but --dim 3 was given"), std::string::npos);
  // No box/edges: a note with the first frame read.
  const std::string path = dir.file("a.h5");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_GE(H5Ldelete(f, "particles/all/box/edges", H5P_DEFAULT), 0);
  H5Fclose(f);
  const auto child = read_script(path, "snn");
  EXPECT_EQ(child, in_process([&] { return read_script(path, "snn"); }));
  EXPECT_NE(child.notes.find("no box/edges"), std::string::npos) << child.notes;
  // Not H5MD: refused at open, the same words.
  const hid_t g = H5Fcreate(dir.file("plain.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(g);
  const auto open_plain = [&] { return test::error_of([&] { formats::open_reader(dir.file("plain.h5")); }); };
  EXPECT_EQ(open_plain(), in_process(open_plain));
  EXPECT_NE(open_plain().find("not H5MD"), std::string::npos) << open_plain();
}

TEST(H5mdProcess, MemoryImagesToo) {
  test::TempDir dir;
  const auto frames = some_frames(3, 4);
  test::write_all(dir.file("a.h5"), formats::Format::H5md, frames);
  const auto bytes = test::read_file(dir.file("a.h5"));
  const auto child = test::read_all_from_memory(bytes, "image.h5");
  EXPECT_EQ(child, frames);
  EXPECT_EQ(child, in_process([&] { return test::read_all_from_memory(bytes, "image.h5"); }));
}

TEST(H5mdProcess, ReadersOnThreadsAtOnceAndNoChildOutlivesItsReader) {
  test::TempDir dir;
  const auto frames = some_frames(3, 5);
  test::write_all(dir.file("a.h5"), formats::Format::H5md, frames);
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 5; ++k) ok[t] += test::read_all(dir.file("a.h5")) == frames;
      auto left = formats::open_reader(dir.file("a.h5"));  // destroyed before its end
      Frame f;
      left->next(f);
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(ok, std::vector<int>(4, 5));
  int status;
  EXPECT_EQ(waitpid(-1, &status, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

}  // namespace
}  // namespace kin
