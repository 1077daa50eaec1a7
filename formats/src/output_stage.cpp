#include "kin/formats/output_stage.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kin/error.hpp"
#include "output_stage_hold.hpp"
#include "temporaries.hpp"

namespace kin::formats {

struct OutputStage::Held {
  struct File {
    std::string temp, path;
  };
  std::vector<File> files;
  std::vector<std::pair<TextFile, std::string>> texts;
  std::vector<std::string> removals;
};

namespace {
OutputStage::Held* g_stage = nullptr;  // the living stage's
}  // namespace

OutputStage::OutputStage() : held_(std::make_unique<Held>()) {
  if (g_stage != nullptr) throw std::logic_error("kin: an OutputStage while another lives");
  g_stage = held_.get();
}

OutputStage::~OutputStage() {
  if (g_stage == held_.get()) g_stage = nullptr;
  for (const auto& f : held_->files) {
    ::unlink(f.temp.c_str());
    unregister_temporary(f.temp);
  }
}

void OutputStage::commit() {
  g_stage = nullptr;  // what is closed from now on is put in place at once
  auto& files = held_->files;
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (std::rename(files[k].temp.c_str(), files[k].path.c_str()) != 0) {
      const int e = errno;
      files.erase(files.begin(), files.begin() + static_cast<std::ptrdiff_t>(k));  // in place: not removed
      throw FileError(files.front().path + ": cannot rename into place: " + std::strerror(e));
    }
    unregister_temporary(files[k].temp);
  }
  files.clear();
  for (const auto& path : held_->removals) ::unlink(path.c_str());
  held_->removals.clear();
  for (auto& [out, bytes] : held_->texts) {
    out.write(bytes);
    out.close();
  }
  held_->texts.clear();
}

bool hold_file(const std::string& temp, const std::string& path) {
  if (g_stage == nullptr) return false;
  g_stage->files.push_back({temp, path});
  return true;
}

bool hold_removal(const std::string& path) {
  if (g_stage == nullptr) return false;
  g_stage->removals.push_back(path);
  return true;
}

bool hold_text(TextFile& out, std::string& bytes) {
  if (g_stage == nullptr) return false;
  g_stage->texts.emplace_back(std::move(out), std::move(bytes));
  return true;
}

}  // namespace kin::formats
