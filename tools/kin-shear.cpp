// kin-shear: the reference DEM, the paper's plane-shear flow at a given inertial number.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "common/cli.hpp"
#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/formats/output_check.hpp"
#include "kin/sim/plane_shear.hpp"
#include "shear_output.hpp"

namespace {

std::string duration_text(double seconds) {
  const auto s = static_cast<long long>(std::llround(seconds));
  char buf[64];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, s / 60 % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  }
  return buf;
}

// A fresh run must not take the name of an interrupted one's checkpoint: it would overwrite
// it, then remove it at the end, and the interrupted run could not be resumed.
void refuse_to_overwrite(const std::string& checkpoint, const std::string& output) {
  if (checkpoint.empty() || !std::filesystem::exists(checkpoint)) return;
  std::string what = "holds a run that did not finish";
  try {
    const auto saved = kin::tools::load_checkpoint(checkpoint);
    const auto& run = saved.run;
    what += " (I = " + kin::tools::readable(run.parameters().inertial) + ", " + std::to_string(run.intervals_done()) +
            " of " + std::to_string(run.intervals_total()) + " intervals)";
  } catch (const kin::Error&) {
    what = "exists and is no checkpoint kin-shear can resume";
  }
  throw CLI::ValidationError("--checkpoint", checkpoint + " " + what +
                                                 ": resume it with 'kin-shear --restart --checkpoint " + checkpoint +
                                                 " -o " + output + "', or remove " + checkpoint + " and " +
                                                 kin::tools::ShearOutput::frames_path(checkpoint) + " to start afresh");
}

// Threads when neither --threads nor OMP_NUM_THREADS says: one per 4000 grains, up to the
// processors. Measured (2-core machine, 0.3 strain): 2 threads against 1 take 1.5x as long at
// 1000 grains, the same at 3000, 0.71x at 10000; with the other core busy, 5.9x as long at 300
// grains (0.71 s against 0.12 s: threads waiting at the step's barriers for a descheduled one).
int default_threads(std::int64_t grains) {
  return static_cast<int>(std::clamp<std::int64_t>(grains / 4000, 1, omp_get_num_procs()));
}

// The trajectory, the checkpoint and the checkpoint's frames file are three files: one named as
// another would be overwritten or removed by the run (and --restart reads the last two).
void refuse_colliding_paths(const std::string& output, const std::string& checkpoint, bool restart) {
  namespace fs = std::filesystem;
  using kin::formats::Output;
  if (!checkpoint.empty()) {
    const std::string frames = kin::tools::ShearOutput::frames_path(checkpoint);
    kin::formats::check_outputs(
        {{output, "-o"}, {checkpoint, "--checkpoint"}, {frames, "the checkpoint's frames file"}}, {}, true);
    if (restart) kin::formats::check_outputs({{output, "-o"}}, {checkpoint, frames}, true);
  }
  constexpr std::string_view kFrames = ".frames.xyz";
  if (restart || !output.ends_with(kFrames)) return;
  const std::string owner = output.substr(0, output.size() - kFrames.size());
  std::error_code ec;
  if (owner != checkpoint && fs::exists(owner, ec)) {
    throw kin::UsageError("-o " + output + " is the frames file of the checkpoint " + owner +
                          " (a run that did not finish): name another output, or resume that run with --restart "
                          "--checkpoint " +
                          owner);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Simulate the plane-shear flow of Shekari et al. 2023 (section II): 2D disks with diameters uniform in "
      "d(1 +- 0.2), linear spring-dashpot contacts (k_n = STIFFNESS P, damping from the restitution "
      "coefficient), Cundall-Strack friction, Lees-Edwards periodic boundaries at gdot = I/t_i and constant "
      "pressure P, from a loose random packing; preshear, then one frame every EVERY strain. Units: d = rho = "
      "P = 1, so t_i = 1. Frames carry id type radius x y vx vy omegaz (lab velocities; the box tilt is the "
      "Lees-Edwards offset) and, averaged since the previous frame, sigma_xx sigma_yy sigma_xy (compressive "
      "positive), friction_coefficient = -sigma_xy/sigma_yy, solid_fraction, coordination. Time step: "
      "1/STEPS_PER_CONTACT of the contact time of the two lightest grains, rounded down to a whole number of "
      "steps per frame. "
      "Results are identical for a seed whatever --threads.",
      "kin-shear"};
  kin::sim::PlaneShearParameters prm;
  std::string output, checkpoint;
  bool restart = false;
  int threads = 0;
  kin::tools::Verbosity verbosity;
  std::vector<CLI::Option*> physics;
  using kin::tools::above_up_to, kin::tools::in_range, kin::tools::integer_range;
  physics.push_back(app.add_option("--inertial,-I", prm.inertial, "Inertial number I = gdot t_i")
                        ->capture_default_str()
                        ->check(in_range(1e-6, 10.0)));
  physics.push_back(app.add_option("--grains,-N", prm.grains, "Number of grains")
                        ->capture_default_str()
                        ->check(integer_range(2, 100000000)));
  physics.push_back(app.add_option("--length,-L", prm.length, "Box length along x, in d")
                        ->capture_default_str()
                        ->check(in_range(10.0, 1e6)));
  physics.push_back(app.add_option("--preshear", prm.preshear, "Strain before recording")
                        ->capture_default_str()
                        ->check(in_range(0.0, 1e6)));
  physics.push_back(
      app.add_option("--strain", prm.strain, "Strain recorded")->capture_default_str()->check(above_up_to(0.0, 1e6)));
  physics.push_back(app.add_option("--every", prm.every, "Strain between frames (at most 10^7 frames)")
                        ->capture_default_str()
                        ->check(above_up_to(0.0, 1e6)));
  physics.push_back(app.add_option("--seed", prm.seed, "Random seed of the initial packing")->capture_default_str());
  physics.push_back(app.add_option("--friction", prm.law.friction, "Coulomb friction coefficient")
                        ->capture_default_str()
                        ->check(in_range(0.0, 100.0)));
  std::string friction_cap = "compressive";
  physics.push_back(app.add_option("--friction-cap", friction_cap,
                                   "The Coulomb limit's normal force: compressive (mu max(F_n, 0): no friction "
                                   "while the damped normal force pulls, at the end of a contact) or magnitude "
                                   "(mu |F_n|, as LAMMPS's pair granular)")
                        ->capture_default_str()
                        ->check(CLI::IsMember({"compressive", "magnitude"})));
  physics.push_back(app.add_option("--restitution", prm.law.restitution, "Normal restitution coefficient")
                        ->capture_default_str()
                        ->check(above_up_to(0.0, 1.0)));
  physics.push_back(app.add_option("--stiffness", prm.law.normal_stiffness, "Normal stiffness k_n in units of P")
                        ->capture_default_str()
                        ->check(in_range(10.0, 1e9)));
  double steps_per_contact = 1.0 / prm.time_step_fraction;
  physics.push_back(app.add_option("--steps-per-contact", steps_per_contact,
                                   "Time steps per contact time of the two lightest grains (the time step's fraction "
                                   "of it: a head-on collision's restitution is exact to 1e-3 at 50)")
                        ->capture_default_str()
                        ->check(in_range(5.0, 1e6)));
  app.add_option("-o,--output", output,
                 "Output trajectory (format from the extension: .dump/.lammpstrj, .xyz, .h5; '-' writes an "
                 "extended XYZ stream to stdout)")
      ->required();
  app.add_option("--checkpoint", checkpoint,
                 "Write the run's exact state to FILE after every EVERY strain (preshear included), and the frames "
                 "so far beside it (FILE.frames.xyz); both are removed when the run completes");
  app.add_flag("--restart", restart,
               "Continue the run saved in --checkpoint: the physical options come from it, the frames written "
               "so far are written again, and the rest follow exactly as if the run had not stopped");
  app.add_option("--threads", threads,
                 "OpenMP threads (default: OMP_NUM_THREADS, else one per 4000 grains up to the processors this "
                 "process may use: fewer grains a thread spend more time waiting at each step than computing)")
      ->check(integer_range(1, 1000000));
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    if (threads > 0) omp_set_num_threads(kin::tools::available_threads(threads));
    if (restart && checkpoint.empty()) throw CLI::ValidationError("--restart", "needs --checkpoint FILE");
    std::unique_ptr<kin::sim::PlaneShearRun> run;
    if (output != "-" && !kin::formats::format_from_extension(output)) {
      throw CLI::ValidationError(
          "--output", "cannot tell the format of '" + output + "' from its extension (use .dump, .xyz or .h5)");
    }
    refuse_colliding_paths(output, checkpoint, restart);
    std::optional<kin::tools::Checkpoint> saved;
    if (restart) {
      for (const CLI::Option* o : physics) {
        if (o->count() > 0) {
          throw CLI::ValidationError(o->get_name(), "with --restart the run's parameters come from the checkpoint");
        }
      }
      saved.emplace(kin::tools::load_checkpoint(checkpoint));
      run = std::make_unique<kin::sim::PlaneShearRun>(std::move(saved->run));
      // What a run killed before (SIGKILL, a lost node) left half-written.
      for (const auto& path : {output, checkpoint}) {
        if (path != "-") kin::formats::remove_stale_temporaries(path);
      }
    } else {
      refuse_to_overwrite(checkpoint, output);
      try {
        prm.check();
      } catch (const kin::Error& e) {
        throw CLI::ValidationError(e.what());
      }
    }
    kin::tools::ShearOutput out(output, checkpoint);
    if (run) {
      out.replay(*saved, run->frames_done());
    } else {
      out.start();
      if (app.count("--steps-per-contact") > 0) prm.time_step_fraction = 1.0 / steps_per_contact;
      prm.law.friction_cap =
          friction_cap == "magnitude" ? kin::sim::FrictionCap::magnitude : kin::sim::FrictionCap::compressive;
      run = std::make_unique<kin::sim::PlaneShearRun>(prm);
    }
    const auto& p = run->parameters();
    if (threads == 0 && std::getenv("OMP_NUM_THREADS") == nullptr) {
      omp_set_num_threads(default_threads(p.grains));
    }
    kin::tools::info("I = " + kin::tools::readable(p.inertial) + ", " + std::to_string(p.grains) +
                     " grains, time step " + kin::tools::readable(run->simulation().time_step()) + " t_i, " +
                     std::to_string(run->steps_per_interval()) + " steps per frame");
    kin::tools::Progress progress(!verbosity.quiet && isatty(STDERR_FILENO));
    const auto start = std::chrono::steady_clock::now();
    const std::int64_t first_interval = run->intervals_done();
    double recording_seconds = 0.0;
    std::int64_t recorded_intervals = 0;
    kin::Frame frame;
    while (!run->done()) {
      const auto interval_start = std::chrono::steady_clock::now();
      const bool recorded = run->advance();
      if (recorded) {
        recording_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - interval_start).count();
        ++recorded_intervals;
        run->fill(frame);
        out.write(frame);
      }
      if (!checkpoint.empty()) out.checkpoint(*run);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double intervals = static_cast<double>(run->intervals_done() - first_interval);
      const double strain_done = static_cast<double>(run->intervals_done()) * p.every;
      const double strain_total = static_cast<double>(run->intervals_total()) * p.every;
      const double grain_steps =
          intervals * static_cast<double>(run->steps_per_interval()) * static_cast<double>(p.grains);
      const double left = wall / intervals * static_cast<double>(run->intervals_total() - run->intervals_done());
      char text[200];
      std::snprintf(text, sizeof text, "strain %.2f of %.2f%s, %.3g strain/h, %.3g grain-steps/s, %s left", strain_done,
                    strain_total, run->presheared() ? "" : " (preshear)", intervals * p.every / wall * 3600.0,
                    grain_steps / wall, duration_text(left).c_str());
      progress.update(text);
    }
    out.close();
    // Speed of the recording phase alone (the preshear starts from a loose packing, with
    // fewer contacts), for benchmarks.
    const double steps_per_interval = static_cast<double>(run->steps_per_interval()) * static_cast<double>(p.grains);
    char text[200];
    std::snprintf(text, sizeof text, "done: recording ran at %.4g grain-steps/s (%lld frames in %.3g s, %d threads)",
                  static_cast<double>(recorded_intervals) * steps_per_interval / recording_seconds,
                  static_cast<long long>(recorded_intervals), recording_seconds, omp_get_max_threads());
    if (recorded_intervals > 0) kin::tools::info(text);
    return 0;
  });
}
