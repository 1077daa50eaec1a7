#include "kin/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

#include "kin/error.hpp"

namespace kin {

std::size_t physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) return std::size_t{1} << 40;  // unknown: 1 TB
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(size);
}

std::string readable_bytes(double bytes) {
  static const char* const kUnits[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  int unit = 0;
  while (bytes >= 1000.0 && unit < 6) {
    bytes /= 1000.0;
    ++unit;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, bytes < 10.0 && unit > 0 ? "%.1f %s" : "%.0f %s", bytes, kUnits[unit]);
  return buf;
}

std::size_t memory_limit() {
  std::size_t limit = physical_memory();
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit r {};
    if (::getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY && r.rlim_cur < limit) {
      limit = static_cast<std::size_t>(r.rlim_cur);
    }
  }
  return limit;
}

std::optional<std::string> memory_shortfall(double bytes, const std::string& what) {
  const std::size_t physical = physical_memory(), limit = memory_limit();
  if (bytes <= static_cast<double>(limit)) return std::nullopt;
  const std::string have = limit < physical
                               ? "the " + readable_bytes(static_cast<double>(limit)) + " this process may have (ulimit)"
                               : "this machine's " + readable_bytes(static_cast<double>(physical)) + " of memory";
  return what + " needs " + (bytes < 1e30 ? readable_bytes(bytes) : std::string("over 10^30 bytes")) + ", more than " +
         have;
}

void require_memory(double bytes, const std::string& what) {
  if (const auto message = memory_shortfall(bytes, what)) throw Error(*message);
}

}  // namespace kin
