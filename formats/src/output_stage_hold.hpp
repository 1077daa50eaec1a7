#pragma once
// What the writers hand the living OutputStage (kin/formats/output_stage.hpp) instead of
// putting a file in place.
#include <string>

#include "kin/formats/format.hpp"

namespace kin::formats {

// The temporary `temp`, written whole and closed, to be renamed to `path` by the stage; false
// when no stage lives (the caller renames it now). The stage removes it if the run fails; it
// stays registered for removal on a signal until then.
bool hold_file(const std::string& temp, const std::string& path);
// A table's last bytes for an output written through (stdout, a pipe), to be written and the
// output closed by the stage; false when no stage lives.
bool hold_text(TextFile& out, std::string& bytes);
// A file an earlier output left that the new one replaces (a VTK box file of the other kind),
// to be removed by the stage once the held files are in place; false when no stage lives.
bool hold_removal(const std::string& path);

}  // namespace kin::formats
