// libFuzzer target for the LAMMPS dump reader.
#include "fuzz_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kin::fuzz::read_text(data, size, kin::formats::make_lammps_dump_reader);
}
