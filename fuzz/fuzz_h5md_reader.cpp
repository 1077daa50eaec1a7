// libFuzzer target for the H5MD reader itself, in this process, on in-memory HDF5 file images:
// coverage of kin's reader code guides the fuzzer. libhdf5 1.10 crashes and loops on some
// corrupt files; run in process, those end this target too, so `make fuzz` runs it past them
// and fuzz/triage_h5md.sh sorts its crashes: one in kin's code fails, and every one must be a
// one-line error when read as kin reads H5MD, in its own process (fuzz_h5md.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "backends.hpp"
#include "kin/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto reader =
        kin::formats::make_h5md_reader_from_memory(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    // Half the inputs read with a column selection, as the statistics tools read.
    if (size > 0 && (data[size - 1] & 1)) reader->select_columns({"vx", "radius"});
    kin::Frame frame;
    for (int k = 0; k < 16 && reader->next(frame); ++k) {
    }
  } catch (const kin::Error&) {
  }
  return 0;
}
