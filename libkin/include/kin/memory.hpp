#pragma once
// Memory a request needs, worked out before it is allocated: a corrupt header or an option
// off by orders of magnitude gets one clear sentence with the numbers, not a process that
// grows until the kernel kills it.
#include <cstddef>
#include <optional>
#include <string>

namespace kin {

// This machine's physical memory, in bytes.
std::size_t physical_memory();

// What this process may allocate: the physical memory, or less under `ulimit -v` / `-d`
// (RLIMIT_AS, RLIMIT_DATA).
std::size_t memory_limit();

// "<what> needs N GB, more than this machine's M GB of memory" (or "than the M GB this process
// may have (ulimit)") when bytes exceeds memory_limit() (or overflowed: pass the product
// computed in double); nullopt when it fits.
std::optional<std::string> memory_shortfall(double bytes, const std::string& what);

// Throws kin::Error with memory_shortfall's sentence when bytes does not fit.
void require_memory(double bytes, const std::string& what);

// "1.5 GB", "320 MB", "12 kB": a size as a person reads it.
std::string readable_bytes(double bytes);

}  // namespace kin
