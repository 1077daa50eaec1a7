// libFuzzer target for H5MD as kin reads it: in kin's H5MD reader process (kin-h5md-reader,
// formats/src/h5md_channel.hpp), the path of the tools and the Python module, on in-memory
// HDF5 file images. libhdf5 crashes and loops on some damaged files; there, that is a kin::Error
// naming the file and the frame, so any crash of this target is kin's own, and fails `make
// fuzz`. (The reader's code itself is fuzzed in process, guided by its coverage:
// fuzz_h5md_reader.cpp.)
#include <cstddef>
#include <cstdint>
#include <new>
#include <string>

#include "backends.hpp"
#include "kin/error.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // A file libhdf5 loops on is refused well before libFuzzer's -timeout.
  kin::formats::set_h5md_time_limit(3);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto reader = kin::formats::make_h5md_child_reader_from_memory(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    // Half the inputs read with a column selection, as the statistics tools read; frames read
    // one after the other (the child reads ahead) and passed over.
    if (size > 0 && (data[size - 1] & 1)) reader->select_columns({"vx", "radius"});
    kin::Frame frame;
    for (int k = 0; k < 16; ++k) {
      if (k % 4 == 3 ? !reader->skip() : !reader->next(frame)) break;
    }
  } catch (const kin::Error&) {
  } catch (const std::bad_alloc&) {  // the child's, thrown again here
  }
  return 0;
}
