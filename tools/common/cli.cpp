#include "cli.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "common/pipe_waiting.hpp"
#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/number_format.hpp"
#include "kin/settings_text.hpp"

namespace kin::tools {

namespace {
std::string g_tool = "kin";
bool g_quiet = false;

double now_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void warn(const std::string& message) { std::cerr << g_tool << ": warning: " << message << '\n'; }
void info(const std::string& message) {
  if (!g_quiet) std::cerr << g_tool << ": " << message << '\n';
}
void error(const std::string& message) { std::cerr << g_tool << ": error: " << message << '\n'; }

int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  wait_passively_in_pipelines(argv);
  g_tool = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    error(e.what());  // one line, as every other error (--help says the usage)
    return kExitUsage;
  }
  // A killed run leaves no half-written file behind.
  formats::remove_temporaries_on_signals();
  // OMP_NUM_THREADS past the processors this process may run on (its affinity): libgomp fails
  // to create thousands ("Thread creation failed", exit 1 with no kin message), and more
  // threads than processors wait on each other at every barrier.
  omp_set_num_threads(available_threads(omp_get_max_threads()));
  int status = 0;
  try {
    status = body();
  } catch (const UsageShown&) {
    status = kExitUsage;
  } catch (const CLI::Error& e) {
    error(e.what());
    status = kExitUsage;
  } catch (const kin::UsageError& e) {
    error(e.what());
    status = kExitUsage;
  } catch (const kin::Error& e) {
    error(e.what());
    status = kExitData;
  } catch (const std::bad_alloc&) {
    error("out of memory");
    status = kExitData;
  } catch (const std::exception& e) {
    error(e.what());
    status = kExitData;
  }
  // What went to stdout must have arrived: a full disk or closed pipe is a failure.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    error("write error on stdout");
    if (status == 0) status = kExitData;
  }
  return status;
}

void add_verbosity(CLI::App& app, Verbosity& v) {
  app.add_flag("-q,--quiet", v.quiet, "Print nothing on stderr but errors and warnings");
  app.add_flag("-v,--verbose", v.verbose, "Print more about what is done");
  app.callback([&v] { g_quiet = v.quiet; });
}

FrameSelection parse_frame_selection(const std::string& text) {
  // An unset shell variable ($SLICE) is no selection: frame 0 alone would be a silent answer.
  if (text.empty()) throw CLI::ValidationError("--frames", "is empty (expected FIRST:LAST:STEP, e.g. '0', '::10')");
  FrameSelection s;
  std::vector<std::string> parts{""};
  for (const char c : text) {
    if (c == ':') {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  if (parts.size() > 3) throw CLI::ValidationError("--frames", "expected FIRST:LAST:STEP, got '" + text + "'");
  auto number = [&](const std::string& p) -> std::int64_t {
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(p, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != p.size() || v < 0) {
      throw CLI::ValidationError("--frames", "'" + p + "' is not a frame index (0, 1, ...) in '" + text + "'");
    }
    return v;
  };
  if (!parts[0].empty()) s.first = number(parts[0]);
  if (parts.size() == 1) {
    s.last = s.first + 1;  // a single index selects that frame
    return s;
  }
  if (!parts[1].empty()) s.last = number(parts[1]);
  if (parts.size() == 3 && !parts[2].empty()) s.step = number(parts[2]);
  if (s.step < 1) throw CLI::ValidationError("--frames", "STEP must be at least 1");
  return s;
}

void add_frames_option(CLI::App& app, FrameSelection& selection) {
  app.add_option_function<std::string>(
         "--frames", [&selection](const std::string& t) { selection = parse_frame_selection(t); },
         "Frames to use, FIRST:LAST:STEP counted from 0, LAST excluded (like a Python slice): "
         "'::10' every tenth, '5:' from the sixth, '3' the fourth only")
      ->type_name("SLICE");
}

std::vector<std::string> split_list(const std::string& text) { return kin::split_list(text); }

std::vector<std::string> column_list(const std::string& option, const std::string& text) {
  try {
    return kin::column_list(text);
  } catch (const UsageError& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

std::vector<double> number_list(const std::string& option, const std::string& text) {
  try {
    return kin::parse_positive_numbers(text);
  } catch (const UsageError& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

std::string readable(double v) { return kin::readable(v); }

namespace {

// A validator of real values in a range; `description` is how the range reads.
CLI::Validator real_range(const std::function<bool(double)>& inside, const std::string& description) {
  return CLI::Validator(
      [inside, description](std::string& text) -> std::string {
        const auto v = kin::parse_double(text);
        if (!v) return "'" + text + "' is not a number";
        if (!std::isfinite(*v) || !inside(*v)) return "'" + text + "' is not " + description;
        return {};
      },
      description);
}

}  // namespace

CLI::Validator positive() {
  return real_range([](double v) { return v > 0.0; }, "a positive number");
}

CLI::Validator non_negative() {
  return real_range([](double v) { return v >= 0.0; }, "a number >= 0");
}

CLI::Validator in_range(double lo, double hi) {
  return real_range([lo, hi](double v) { return v >= lo && v <= hi; },
                    "a number in [" + readable(lo) + ", " + readable(hi) + "]");
}

CLI::Validator above_up_to(double lo, double hi) {
  return real_range([lo, hi](double v) { return v > lo && v <= hi; },
                    "a number in (" + readable(lo) + ", " + readable(hi) + "]");
}

CLI::Validator integer_range(std::int64_t lo, std::int64_t hi) {
  const std::string description = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, description](std::string& text) -> std::string {
        const auto v = kin::parse_int(text);
        if (!v || *v < lo || *v > hi) return "'" + text + "' is not " + description;
        return {};
      },
      description);
}

int available_threads(int requested) {
  const int processors = omp_get_num_procs();
  if (requested <= processors) return requested;
  warn(std::to_string(requested) + " threads asked for, but this process may run on " + std::to_string(processors) +
       " processors (its CPU affinity): using " + std::to_string(processors));
  return processors;
}

bool stdin_is_terminal_input(const std::string& input) { return input == "-" && ::isatty(0); }

Progress::Progress(bool enabled) : enabled_(enabled && ::isatty(2)) {}

Progress::~Progress() {
  if (shown_) std::cerr << '\n';
}

void Progress::update(const std::string& text) {
  if (!enabled_) return;
  const double t = now_seconds();
  if (last_ >= 0.0 && t - last_ < 1.0) return;
  last_ = t;
  std::cerr << '\r' << g_tool << ": " << text << "\033[K" << std::flush;
  shown_ = true;
}

}  // namespace kin::tools
