#pragma once
// kin::Error: the one exception type of the library. Its message is a complete sentence
// with context ("run.dump:1234: ATOMS line has 6 fields, header names 7"); only a tool's
// main turns it into "kin-xxx: error: ..." and an exit status.
#include <stdexcept>
#include <string>
#include <string_view>

namespace kin {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// The request is wrong, not the data (an output that is one of the inputs, a grid no memory
// holds): a tool exits 2 for it, as for a bad option.
class UsageError : public Error {
 public:
  using Error::Error;
};

// A file the system would not open, read or write (the message ends with its reason, strerror's):
// the Python module raises it as an OSError.
class FileError : public Error {
 public:
  using Error::Error;
};

// Bytes of an input quoted in a message, made printable: control bytes (a NUL would cut the
// message short) become \xNN.
inline std::string printable(std::string_view bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size());
  for (const char c : bytes) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace kin
