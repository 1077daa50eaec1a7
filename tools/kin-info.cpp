// kin-info: what is in a trajectory file (format, frames, particles, columns, box, time
// range, metadata), one "key: value" line each, for people and for grep.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/formats/series.hpp"
#include "kin/number_format.hpp"

namespace {

std::string vec(const kin::Vec3& v, int dim) {
  std::string s;
  for (int a = 0; a < dim; ++a) {
    if (a) s += ' ';
    kin::append_number(s, v[a]);
  }
  return s;
}

void describe(const std::string& path, int dim, std::ostream& out) {
  auto reader = kin::formats::open_reader(path);
  reader->set_dimension(dim);
  kin::Frame first, frame;
  if (!reader->next(first)) throw kin::Error(reader->name() + ": no frames");
  std::int64_t frames = 1;
  std::size_t nmin = first.size(), nmax = first.size();
  std::int64_t last_step = first.step;
  double tmin = first.time, tmax = first.time;
  while (reader->next(frame)) {
    ++frames;
    nmin = std::min(nmin, frame.size());
    nmax = std::max(nmax, frame.size());
    last_step = frame.step;
    tmin = std::min(tmin, frame.time);
    tmax = std::max(tmax, frame.time);
  }
  const kin::Box& b = first.box;
  out << "file: " << reader->name() << '\n'
      << "format: " << kin::formats::to_string(reader->format())
      << (reader->compressed() ? " (" + reader->compression() + ")" : std::string()) << '\n'
      << "frames: " << frames << '\n'
      << "particles: " << nmin;
  if (nmax != nmin) out << ".." << nmax;
  out << '\n' << "dimension: " << first.dim << '\n' << "columns:";
  for (const auto& c : first.columns()) out << ' ' << c.name << ':' << kin::to_string(c.type());
  out << '\n' << "box lo: " << vec(b.lo, first.dim) << '\n' << "box hi: " << vec(b.hi(), first.dim) << '\n';
  if (b.triclinic()) {
    out << "box tilt: xy=" << kin::format_number(b.xy);
    if (first.dim == 3) out << " xz=" << kin::format_number(b.xz) << " yz=" << kin::format_number(b.yz);
    out << '\n';
  }
  out << "periodic:";
  for (int a = 0; a < first.dim; ++a) out << ' ' << (b.periodic[a] ? "yes" : "no");
  out << '\n';
  if (b.shear_rate != 0.0) out << "lees-edwards shear rate: " << kin::format_number(b.shear_rate) << '\n';
  out << "steps: " << first.step << ".." << last_step << '\n';
  if (std::isnan(tmin)) {
    out << "time: none\n";
  } else {
    out << "time: " << kin::format_number(tmin) << ".." << kin::format_number(tmax) << '\n';
  }
  for (const auto& [key, value] : first.meta.entries()) out << "meta " << key << ": " << value << '\n';
  for (const auto& note : reader->notes()) out << "note: " << note << '\n';
  for (const auto& warning : reader->warnings()) out << "warning: " << warning << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Describe trajectory files: format, frame count, particles, columns, box, time range and "
      "the first frame's metadata, and what the reader had to assume (notes) or could not keep exact "
      "(warnings). Formats are recognised from content: LAMMPS dump (plain, gzip, zstd), extended XYZ, "
      "H5MD, VTK XML (.vtp, .vtu, .pvtp, .pvtu, .pvd), MercuryDPM .data (its .restart beside it gives the "
      "periodic and Lees-Edwards box); '-' reads stdin.",
      "kin-info"};
  std::vector<std::string> inputs;
  app.add_option("files", inputs, "Trajectory files ('-' for stdin)")->required();
  int dim = 0;
  kin::tools::add_dimension_option(app, dim);
  kin::tools::add_time_limit_option(app);
  kin::tools::Verbosity verbosity;
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    kin::tools::check_outputs(inputs);
    // A glob names the box files beside VTK data ('post/dump*'): they are the data's boxes,
    // described with it.
    std::string said;
    inputs = kin::formats::data_files_of(inputs, said);
    if (!said.empty()) kin::tools::info(said);
    int status = 0, described = 0;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (kin::tools::stdin_is_terminal_input(inputs[i])) {
        std::cerr << app.help();
        return kin::tools::kExitUsage;
      }
      try {
        std::ostringstream text;
        describe(inputs[i], dim, text);
        if (described++ > 0) std::cout << '\n';
        std::cout << text.str();
      } catch (const kin::Error& e) {
        kin::tools::error(e.what());
        status = kin::tools::kExitData;  // keep going over the other files
      }
    }
    return status;
  });
}
