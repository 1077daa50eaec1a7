#pragma once
// What every kin tool shares: the error and exit-status policy, frame selection, output
// checks and progress. A tool's main is: build a CLI::App, declare options (the shared ones
// through these helpers), then `return kin::tools::run(app, argc, argv, body)`.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "kin/formats/frame_source.hpp"

namespace kin::tools {

// Exit statuses: 0 success (and --help), 1 bad data, 2 bad usage.
inline constexpr int kExitData = 1;
inline constexpr int kExitUsage = 2;

// Parses argv and runs body. kin::Error and other exceptions become "<tool>: error: <what>"
// on stderr and status 1; CLI11 parse errors status 2. stdout is flushed and checked before a
// 0 is returned (a full disk is a failure).
int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// "<tool>: warning: ..." / "<tool>: ..." on stderr (the tool name comes from the App).
void warn(const std::string& message);
void info(const std::string& message);  // silenced by -q
void error(const std::string& message);

// -q/--quiet and -v/--verbose.
struct Verbosity {
  bool quiet = false;
  bool verbose = false;
};
void add_verbosity(CLI::App& app, Verbosity& v);

// --frames FIRST:LAST:STEP, 0-based like a Python slice (LAST excluded, each part optional:
// "::10" is every tenth frame, "5:" from the sixth on).
using FrameSelection = formats::FrameSelection;
FrameSelection parse_frame_selection(const std::string& text);  // throws CLI::ValidationError
void add_frames_option(CLI::App& app, FrameSelection& selection);

// "a,b,c" -> {a, b, c}: list options are one argument, so that they never swallow the inputs
// that follow them on the command line.
std::vector<std::string> split_list(const std::string& text);
// A list of column names for `option`: throws CLI::ValidationError (exit 2) when it names none
// or a column twice.
std::vector<std::string> column_list(const std::string& option, const std::string& text);
// Positive numbers and FIRST:LAST:STEP ranges (kin::parse_positive_numbers) for `option`.
std::vector<double> number_list(const std::string& option, const std::string& text);

// Validators for numeric options: NaN and infinities are refused, and the range is said as a
// person writes it ("a positive number", "a number in [0, 1]"), in --help and in the error.
CLI::Validator positive();
CLI::Validator non_negative();
CLI::Validator in_range(double lo, double hi);     // lo <= v <= hi
CLI::Validator above_up_to(double lo, double hi);  // lo < v <= hi
CLI::Validator integer_range(std::int64_t lo, std::int64_t hi);
// "2.5", "1e-06", "1e+300": a number as it reads in a message.
std::string readable(double v);

// The threads to run: `requested`, or the processors this process may run on (its affinity
// mask, as omp_get_num_procs counts them) when it asks for more (said on stderr): a thread per
// processor is what the tools' loops use well, and libgomp fails on thousands. run() applies
// it to OMP_NUM_THREADS before a tool's body.
int available_threads(int requested);

// Thrown by a tool's body after it printed its usage (stdin is a terminal): exit status 2.
struct UsageShown {};

// True when the input is stdin ("-") attached to a terminal: print usage instead of waiting.
bool stdin_is_terminal_input(const std::string& input);

// A progress line on stderr, at most once a second, only when stderr is a terminal.
class Progress {
 public:
  explicit Progress(bool enabled);
  ~Progress();
  void update(const std::string& text);

 private:
  bool enabled_;
  double last_ = -1.0;
  bool shown_ = false;
};

}  // namespace kin::tools
