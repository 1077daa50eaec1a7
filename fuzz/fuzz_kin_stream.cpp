// libFuzzer target for kin's frame stream. Each record's CRC-32 is made right before the bytes are
// read (the harness walks the records as the reader will), so that the fuzzer's changes reach the
// frames' content instead of stopping at the checksum; a frame the reader takes then goes through
// the analyses a tool would run on it (neighbours, the velocity gradient, a PDF and an REV
// curve), since what a damaged but checksummed frame broke was the tools after the reader.
#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "byte_source.hpp"
#include "kin/error.hpp"
#include "kin/statistics/pdf.hpp"
#include "kin/statistics/rev.hpp"
#include "kin/velocity_gradient.hpp"
#include "kin_stream.hpp"

namespace {

namespace ks = kin::formats::kin_stream;

// Rewrites the CRC of every whole record after the header.
void fix_checksums(std::string& bytes) {
  std::size_t at = ks::kHeaderBytes;
  while (at + ks::kRecordHead <= bytes.size()) {
    std::uint64_t length;
    std::memcpy(&length, bytes.data() + at + 4, 8);
    if (length > bytes.size() - at - ks::kRecordHead || bytes.size() - at - ks::kRecordHead - length < 4) return;
    const std::size_t body = ks::kRecordHead + static_cast<std::size_t>(length);
    const auto crc = static_cast<std::uint32_t>(crc32_z(0L, reinterpret_cast<const Bytef*>(bytes.data() + at), body));
    std::memcpy(bytes.data() + at + body, &crc, 4);
    at += body + 4;
  }
}

// What the tools do with a frame; kin::Error is an expected outcome, anything else a bug.
void analyse(kin::Frame& frame) {
  if (frame.size() > 2000 || !frame.has("vx") || !frame.has("vy")) return;
  kin::place_in_box(frame);
  kin::VelocityGradient gradient(kin::VelocityGradientOptions{});
  gradient.apply(frame, 1.0);
  kin::PdfSettings pdf_settings;
  pdf_settings.columns = {"vx"};
  kin::PdfStatistic pdf(pdf_settings);
  pdf.add(frame);
  pdf.table();
  kin::RevSettings rev_settings;
  rev_settings.columns = {"vx"};
  rev_settings.widths = {1.0, 2.0, 4.0};
  rev_settings.thresholds = {0.95};
  rev_settings.diameter = 1.0;
  kin::RevStatistic rev(rev_settings);
  rev.add(frame);
  rev.table();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  fix_checksums(bytes);
  try {
    auto reader =
        kin::formats::make_kin_stream_reader(std::make_unique<kin::formats::MemorySource>(std::move(bytes)), "fuzz");
    // Half the inputs read with a column selection, as the statistics tools read.
    if (size > 0 && (data[size - 1] & 1)) reader->select_columns({"vx", "vy", "radius"});
    kin::Frame frame;
    for (int k = 0; k < 16; ++k) {
      if (k % 3 == 2 ? !reader->skip() : !reader->next(frame)) break;
      if (k % 3 != 2) {
        try {
          analyse(frame);
        } catch (const kin::Error&) {
        }
      }
    }
  } catch (const kin::Error&) {
  }
  return 0;
}
