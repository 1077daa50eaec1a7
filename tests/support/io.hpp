#pragma once
// Reading and writing whole trajectories in tests.
#include <string>
#include <vector>

#include "kin/formats/format.hpp"
#include "support/print.hpp"

namespace kin::test {

inline std::vector<Frame> read_all(const std::string& path) {
  auto r = formats::open_reader(path);
  std::vector<Frame> frames;
  Frame f;
  while (r->next(f)) frames.push_back(f);
  return frames;
}

inline std::vector<Frame> read_all_from_memory(const std::string& bytes, const std::string& name = "mem") {
  auto r = formats::open_reader_from_memory(bytes, name);
  std::vector<Frame> frames;
  Frame f;
  while (r->next(f)) frames.push_back(f);
  return frames;
}

inline void write_all(const std::string& path, formats::Format format, const std::vector<Frame>& frames) {
  auto w = formats::open_writer(path, format);
  for (const auto& f : frames) w->write(f);
  w->close();
}

// The message of the kin::Error that fn throws, or "" when it throws none.
template <class Fn>
std::string error_of(Fn fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace kin::test
