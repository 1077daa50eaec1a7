#include "shear_output.hpp"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

namespace {

std::uint64_t crc_of(std::uint64_t crc, std::string_view bytes) {
  while (!bytes.empty()) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(bytes.size(), 1u << 30));
    crc = crc32(static_cast<uLong>(crc), reinterpret_cast<const Bytef*>(bytes.data()), n);
    bytes.remove_prefix(n);
  }
  return crc;
}

}  // namespace

Checkpoint load_checkpoint(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a directory, not a checkpoint");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the checkpoint: " + std::strerror(errno));
  try {
    std::string extra;
    auto run = sim::PlaneShearRun::load(in, &extra);
    const auto record = sim::FramesRecord::parse(extra);
    return Checkpoint{std::move(run), record.bytes, record.crc};
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  } catch (const std::exception& e) {  // the stream's own ("basic_filebuf::underflow error")
    throw Error(path + ": cannot read the checkpoint: " + e.what());
  }
}

ShearOutput::ShearOutput(const std::string& output, const std::string& checkpoint) : checkpoint_(checkpoint) {
  formats::Format format = formats::Format::ExtXyz;
  if (output != "-") format = *formats::format_from_extension(output);
  writer_ = formats::open_writer(output, format);
  if (!checkpoint_.empty()) encoder_ = formats::open_writer("-", formats::Format::ExtXyz);
}

void ShearOutput::start() {
  if (!checkpoint_.empty()) std::filesystem::remove(frames_path(checkpoint_));
}

void ShearOutput::replay(const Checkpoint& saved, std::int64_t frames) {
  frames_bytes_ = saved.frames_bytes;
  const std::string path = frames_path(checkpoint_);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (frames > 0 && (ec || size < frames_bytes_)) {
    throw Error(path + ": the frames written before the checkpoint are missing or cut short");
  }
  if (!ec) std::filesystem::resize_file(path, frames_bytes_);
  std::string bytes;
  if (frames_bytes_ > 0) {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  frames_crc_ = crc_of(0, bytes);
  if (frames_crc_ != saved.frames_crc || bytes.size() != frames_bytes_) {
    throw Error(path + ": damaged, or not the frames file of " + checkpoint_ + " (its checksum differs)");
  }
  if (frames == 0) return;
  auto reader = formats::open_reader_from_memory(std::move(bytes), path);
  Frame frame;
  std::int64_t n = 0;
  while (reader->next(frame)) {
    writer_->write(frame);
    ++n;
  }
  if (n != frames) {
    throw Error(path + ": holds " + std::to_string(n) + " frames, the checkpoint says " + std::to_string(frames));
  }
}

void ShearOutput::write(const Frame& frame) {
  writer_->write(frame);
  if (checkpoint_.empty()) return;
  // The frame as extended XYZ (exact: shortest round-trip numbers), appended to the frames file.
  encoder_->encode(frame, 0, encoded_);
  std::ofstream out(frames_path(checkpoint_), std::ios::binary | std::ios::app);
  out.write(encoded_.data(), static_cast<std::streamsize>(encoded_.size()));
  out.close();
  if (!out) throw Error(frames_path(checkpoint_) + ": cannot append the frame");
  frames_bytes_ += encoded_.size();
  frames_crc_ = crc_of(frames_crc_, encoded_);
}

void ShearOutput::checkpoint(const sim::PlaneShearRun& run) {
  std::ostringstream out;
  run.save(out, sim::FramesRecord{frames_bytes_, frames_crc_}.text());
  formats::write_file_atomically(checkpoint_, out.str());
}

void ShearOutput::close() {
  writer_->close();
  if (checkpoint_.empty()) return;
  std::filesystem::remove(checkpoint_);
  std::filesystem::remove(frames_path(checkpoint_));
}

}  // namespace kin::tools
