#pragma once
// kin::Error: the one exception type of the library. Its message is a complete sentence
// with context ("run.dump:1234: ATOMS line has 6 fields, header names 7"); only a tool's
// main turns it into "kin-xxx: error: ..." and an exit status.
#include <stdexcept>
#include <string>

namespace kin {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace kin
