#pragma once
// Outputs checked against inputs before anything is written (DESIGN.md, "Errors and data"):
// users lose files in ordinary mistakes — a forgotten output name (`kin-convert dump.*.txt`
// makes the series' last file the output), a report path equal to the input.
#include <string>
#include <vector>

namespace kin::formats {

// The files reading `input` opens: the file itself ("-": whatever stdin is), and the files it
// names or that sit beside it to be read with it — a .pvd's data sets, a .pvtp's pieces, a VTK
// data file's box file, a MercuryDPM .data's .restart. Unreadable collections list only
// themselves (their reader says what is wrong).
std::vector<std::string> files_read(const std::string& input);

struct Output {
  std::string path;    // "-" for stdout
  std::string option;  // how the user named it, for messages ("-o", "--report", "OUT")
};

// Throws kin::UsageError, before anything is written, when an output is one of the files the
// inputs read (same device and inode, as cp and mv check; stdout too, as cat checks), when two
// outputs are the same file or the same descriptor of the tool ("-" and /dev/stdout: both
// stdout, whatever it is), and, unless `force`, when an output that exists looks like a file
// of the inputs' numbered series (the same name with another number, or a box file of one):
// "dump.300.txt looks like the next file of the inputs' series: did you forget the output?".
// A VTK output's box files and a .pvd's pieces count as the output.
void check_outputs(const std::vector<Output>& outputs, const std::vector<std::string>& inputs, bool force);

// Throws kin::UsageError when two inputs are one file (by device and inode: `run.xyz ./run.xyz`,
// a link), or two files of one numbered series hold the same snapshot (dump.200.txt and
// dump.200.txt.gz, as `dump.*` matches both): their frames would count twice.
void check_inputs_distinct(const std::vector<std::string>& inputs);

}  // namespace kin::formats
