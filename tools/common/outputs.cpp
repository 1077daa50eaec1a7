#include "common/outputs.hpp"

#include "kin/formats/output_check.hpp"

namespace kin::tools {

namespace {
struct Declared {
  std::string option;
  const std::string* path;
};
std::vector<Declared> g_outputs;
bool g_force = false;
const std::string kStdout = "-";

void add_force(CLI::App& app) {
  if (app.get_option_no_throw("--force") != nullptr) return;
  app.add_flag("--force", g_force,
               "Write over an existing file that looks like one of the inputs' numbered series (a forgotten "
               "output name); an output that is an input is refused all the same");
}
}  // namespace

void declare_output(CLI::App& app, const std::string& option, const std::string& path) {
  add_force(app);
  g_outputs.push_back({option, &path});
}

void declare_stdout(CLI::App& app) { declare_output(app, "stdout", kStdout); }

void check_outputs(const std::vector<std::string>& inputs) {
  std::vector<formats::Output> outputs;
  for (const auto& d : g_outputs) outputs.push_back({*d.path, d.option});
  formats::check_outputs(outputs, inputs, g_force);
}

}  // namespace kin::tools
