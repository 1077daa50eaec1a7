#pragma once
// The files a tool writes, declared with their options and checked against what it reads
// before anything is written (formats::check_outputs: an output that is an input, two outputs
// that are one file, an existing file of the inputs' series named as an output). The first
// declaration adds --force.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace kin::tools {

// `path` is read when the check runs (it may be set after parsing, as kin-convert's OUT is).
void declare_output(CLI::App& app, const std::string& option, const std::string& path);
// A tool whose results go to stdout: stdout is checked too (`kin-pdf run.xyz >> run.xyz`).
void declare_stdout(CLI::App& app);
// Runs the check of every declared output against `inputs` (FrameSource calls it; tools with
// inputs of their own call it themselves). Throws kin::UsageError.
void check_outputs(const std::vector<std::string>& inputs);

}  // namespace kin::tools
