// kin's statistics (kin/statistic.hpp) as one Python type, kin._Statistic: add, merge, reset,
// the table and the tool's table text. The package's classes (kin.Pdf, kin.Rev, ...) are
// Python subclasses that give it its settings by the tools' option names and defaults, and
// pickle it as its table (python/kin/__init__.py), so that any statistic the registry knows
// comes back from its table whatever its kind.
#include <cmath>
#include <memory>

#include "bindings.hpp"
#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/formats/table.hpp"
#include "kin/settings_text.hpp"
#include "kin/statistic.hpp"
#include "kin/statistics/correlation.hpp"
#include "kin/statistics/msd.hpp"
#include "kin/statistics/pdf.hpp"
#include "kin/statistics/rev.hpp"
#include "kin/statistics/vacf.hpp"
#include "kin/statistics/zones.hpp"

namespace kin::python {

namespace {

// An error about a frame, after where it is ("run.xyz: frame 3: "), as the tools say it.
template <class Fn>
void about_frame(const PyFrame& f, Fn&& fn) {
  if (f.where.empty()) return fn();
  try {
    fn();
  } catch (const UsageError& e) {
    throw UsageError(f.where + ": " + e.what());
  } catch (const FileError&) {
    throw;
  } catch (const Error& e) {
    throw Error(f.where + ": " + e.what());
  }
}

std::vector<std::string> columns_of(const std::string& setting, const std::vector<std::string>& columns) {
  try {
    return column_list(join(columns, ','));
  } catch (const UsageError& e) {
    throw UsageError(setting + ": " + e.what());
  }
}

std::vector<double> numbers_of(const std::string& setting, const std::string& text) {
  try {
    return parse_positive_numbers(text);
  } catch (const UsageError& e) {
    throw UsageError(setting + ": " + e.what());
  }
}

void require_positive(const char* setting, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) throw UsageError(std::string(setting) + " must be a positive number");
}

LagSettings lag_settings(std::int64_t max_lag, std::int64_t run_frames, int blocks, std::optional<double> dt,
                         std::pair<std::int64_t, std::int64_t> shard) {
  if (run_frames < 2) throw UsageError("run_frames: the run's frame count, at least 2");
  if (max_lag < 0) throw UsageError("max_lag: a number of frames (0: half the run)");
  max_lag = run_max_lag(max_lag, run_frames);
  if (blocks < 0) throw UsageError("blocks must be at least 1 (0: the default)");
  if (dt) require_positive("dt", *dt);
  if (shard.second < 1 || shard.first < 1 || shard.first > shard.second) {
    throw UsageError("shard: expected (K, N) with 1 <= K <= N");
  }
  return {.max_lag = max_lag,
          .run_frames = run_frames,
          .blocks = blocks,
          .shard_k = shard.first,
          .shard_n = shard.second,
          .dt = dt};
}

// A statistic and what the tools keep beside it: its tool (the table's "# tool="), the inputs
// its frames came from, and for kin-msd the shear rate option it resolves on each frame.
class PyStatistic {
 public:
  void set(std::unique_ptr<Statistic> s) {
    statistic_ = std::move(s);
    tool_.clear();
    for (const auto& kind : statistic_kinds()) {
      if (kind.name == statistic_->name()) tool_ = kind.tool;
    }
  }
  Statistic& get() const {
    if (!statistic_) throw UsageError("the statistic was not made: call its class's constructor");
    return *statistic_;
  }

  void add(PyFrame& f) {
    Statistic& s = get();
    about_frame(f, [&] {
      if (auto* msd = dynamic_cast<MsdStatistic*>(&s)) {
        resolve_shear_rate(f.frame, gdot_);
        return without_gil([&] { msd->add(f.frame); });
      }
      if (auto* vacf = dynamic_cast<VacfStatistic*>(&s)) return without_gil([&] { vacf->add(f.frame); });
      without_gil([&] { s.add(f.frame); });
      // The part record: which frames it holds, by what they hold (as the tool's table says),
      // whether the frame was read or made in Python.
      s.record_frame(f.frame);
    });
    empty_ = false;
    if (inputs_.empty()) {
      inputs_ = f.inputs;
    } else if (inputs_ != f.inputs) {
      inputs_ = "several reads";
    }
  }

  void merge(const PyStatistic& other) {
    get().merge(other.get());
    empty_ = empty_ && other.empty_;
    if (inputs_.empty()) inputs_ = other.inputs_;
  }
  void reset() {
    get().reset();
    get().set_part(std::nullopt);
    empty_ = true;
    inputs_.clear();
  }
  Table table() const {
    const Statistic& s = get();
    s.require_result();
    return s.table();
  }
  // The tool's table, byte for byte: "# tool=", "# version=", "# inputs=", then the table.
  std::string text(const std::optional<std::string>& inputs) const {
    const Table t = table();
    const std::string in = inputs.value_or(inputs_.empty() ? "python" : inputs_);
    if (in.find_first_of("\t\n\r") != std::string::npos) throw UsageError("inputs: no tabs or newlines");
    return "# tool=" + tool_ + "\n# version=" KIN_VERSION "\n# inputs=" + in + "\n" + formats::table_text(t);
  }
  // What pickles it: its table (without require_result: an empty statistic goes to a worker).
  std::string state() const {
    return "# tool=" + tool_ + "\n" + (inputs_.empty() ? "" : "# inputs=" + inputs_ + "\n") +
           formats::table_text(get().table());
  }
  void load(const std::string& text) {
    const Table t = formats::read_table_from_memory(text, "a pickled statistic");
    set(read_statistic(t));
    empty_ = false;
    const std::string* inputs = t.meta.find("inputs");
    inputs_ = inputs != nullptr ? *inputs : "";
  }
  std::vector<std::string> warnings() const { return get().warnings(); }
  std::string name() const { return std::string(get().name()); }
  std::string tool() const { return tool_; }
  std::string inputs() const { return inputs_; }
  bool empty() const { return empty_; }
  void set_gdot(ShearRateChoice gdot) { gdot_ = gdot; }

 private:
  std::unique_ptr<Statistic> statistic_;
  std::string tool_, inputs_;
  bool empty_ = true;  // nothing added or merged since it was made or reset
  ShearRateChoice gdot_;
};

}  // namespace

void bind_statistics(py::module_& m) {
  py::class_<PyStatistic>(m, "_Statistic", "A kin statistic (kin/statistic.hpp); see kin.Statistic.")
      .def(py::init<>())
      .def("_pdf",
           [](PyStatistic& self, const std::vector<std::string>& columns, int bins,
              std::optional<std::pair<double, double>> range, bool fits, const std::string& units,
              std::optional<double> diameter, std::optional<double> density, std::optional<double> pressure) {
             if (bins < 1 || bins > (1 << 24)) throw UsageError("bins must be from 1 to 16777216");
             if (range &&
                 !(std::isfinite(range->first) && std::isfinite(range->second) && range->first < range->second)) {
               throw UsageError("range: expected (lo, hi), finite numbers with lo < hi");
             }
             if (units != "raw" && units != "inertial") throw UsageError("units: raw or inertial");
             for (const auto& v : {diameter, density, pressure}) {
               if (v) require_positive("diameter, density and pressure", *v);
             }
             self.set(std::make_unique<PdfStatistic>(PdfSettings{.columns = columns_of("columns", columns),
                                                                 .bins = bins,
                                                                 .range = range,
                                                                 .fits = fits,
                                                                 .units = {units, diameter, density, pressure}}));
           })
      .def("_rev",
           [](PyStatistic& self, const std::vector<std::string>& columns, std::optional<std::string> widths,
              const std::string& thresholds, int ddof, const std::string& cells, bool partial,
              std::optional<double> diameter, bool split_run) {
             const std::string width_text = widths.value_or(kRevDefaultWidths);
             const auto t = numbers_of("threshold", thresholds);
             for (const double v : t) {
               if (!(v > 0.0 && v <= 1.0)) throw UsageError("threshold: thresholds must be in (0, 1]");
             }
             if (ddof != 0 && ddof != 1) throw UsageError("ddof: 0 or 1");
             if (cells != "exact" && cells != "tiled") throw UsageError("cells: exact or tiled");
             if (partial && cells != "exact") throw UsageError("partial: needs cells='exact'");
             if (diameter) require_positive("diameter", *diameter);
             self.set(std::make_unique<RevStatistic>(
                 RevSettings{.columns = columns_of("columns", columns),
                             .widths = numbers_of("widths", width_text),
                             .default_widths = !widths,
                             .width_text = width_text,
                             .part_of_split_run = split_run,
                             .options = {.ddof = ddof,
                                         .cells = cells == "exact" ? RevCells::Exact : RevCells::Tiled,
                                         .keep_partial = partial},
                             .thresholds = t,
                             .threshold_text = thresholds,
                             .diameter = diameter}));
           })
      .def("_correlation",
           [](PyStatistic& self, const std::string& column, double width, std::optional<double> max, double step,
              bool map, double grid, const std::vector<int>& grid_cells, std::optional<double> diameter,
              bool split_run) {
             require_positive("width", width);
             require_positive("step", step);
             require_positive("grid", grid);
             if (max) require_positive("max", *max);
             const CorrelationSettings defaults;
             const double largest = max.value_or(defaults.max);
             if (largest / step > 1e5) throw UsageError("step: max in steps of step is over 100000 separations");
             if (!grid_cells.empty() && !map) throw UsageError("grid_cells: is for map=True");
             if (grid_cells.size() > 3) throw UsageError("grid_cells: gives more than 3 counts");
             CorrelationSettings s{.column = column,
                                   .width = width,
                                   .max = largest,
                                   .default_max = !max,
                                   .part_of_split_run = split_run,
                                   .step = step,
                                   .map = map,
                                   .spacing = grid,
                                   .grid_cells = {},
                                   .diameter = diameter};
             for (std::size_t a = 0; a < grid_cells.size(); ++a) {
               if (grid_cells[a] < 4 || grid_cells[a] > (1 << 16)) {
                 throw UsageError("grid_cells: " + std::to_string(grid_cells[a]) +
                                  " is not a cell count from 4 to 65536");
               }
               s.grid_cells[a] = grid_cells[a];
             }
             if (diameter) require_positive("diameter", *diameter);
             self.set(std::make_unique<CorrelationStatistic>(s));
           })
      .def("_zones",
           [](PyStatistic& self, const std::vector<std::string>& columns, double k) {
             require_positive("k", k);
             self.set(
                 std::make_unique<ZonesStatistic>(ZonesSettings{.columns = columns_of("columns", columns), .k = k}));
           })
      .def("_msd",
           [](PyStatistic& self, std::int64_t max_lag, std::int64_t run_frames, int blocks, const std::string& origin,
              double fit_from, const std::string& drift, std::optional<double> dt,
              std::pair<std::int64_t, std::int64_t> shard, const py::object& gdot) {
             if (origin != "all" && origin != "first") throw UsageError("origin: all or first");
             if (drift != "remove" && drift != "keep") throw UsageError("drift: remove or keep");
             if (!(fit_from >= 0.0 && fit_from <= 0.99)) throw UsageError("fit_from must be in [0, 0.99]");
             MsdSettings s;
             static_cast<LagSettings&>(s) = lag_settings(max_lag, run_frames, blocks, dt, shard);
             s.first_origin_only = origin == "first";
             s.fit_from = fit_from;
             s.remove_drift = drift == "remove";
             self.set(std::make_unique<MsdStatistic>(s));
             self.set_gdot(shear_rate_choice(gdot, false));
           })
      .def("_vacf",
           [](PyStatistic& self, const std::vector<std::string>& columns, std::int64_t max_lag, std::int64_t run_frames,
              int blocks, std::optional<double> dt, std::pair<std::int64_t, std::int64_t> shard) {
             VacfSettings s;
             static_cast<LagSettings&>(s) = lag_settings(max_lag, run_frames, blocks, dt, shard);
             s.columns = columns_of("columns", columns);
             self.set(std::make_unique<VacfStatistic>(s));
           })
      .def("_load", &PyStatistic::load)
      .def("add", &PyStatistic::add, py::arg("frame"),
           "Adds a frame (its columns as they are; the frame is not changed but for Msd, which sets its box's "
           "shear rate as gdot says). Which frame of which input it is goes into the part record, so that a "
           "merge refuses a frame it holds already.")
      .def("merge", &PyStatistic::merge, py::arg("other"),
           "Adds another part of the run (the same statistic, the same settings, other frames): counts and "
           "histograms exactly, sums to round-off. Raises kin.Error naming a setting that differs or a frame "
           "both hold.")
      .def("reset", &PyStatistic::reset, "Empties it; the settings are kept.")
      .def("_table", [](const PyStatistic& self) { return table_to_python(without_gil([&] { return self.table(); })); })
      .def("table_text", &PyStatistic::text, py::arg("inputs") = py::none(),
           "The tool's table as text, byte for byte: # tool=, # version=, # inputs= (default: the read its "
           "frames came from, named as the tool names its inputs; 'python' for frames made in Python), then "
           "the settings, the exact sums, the results and the rows. Raises kin.Error when what was added makes "
           "no result (a column all NaN).")
      .def("_state", &PyStatistic::state)
      .def_property_readonly("warnings", &PyStatistic::warnings,
                             "What a reader of the result should be told (a W0 its curve never reaches)")
      .def_property_readonly("name", &PyStatistic::name)
      .def_property_readonly("tool", &PyStatistic::tool)
      .def_property_readonly("inputs", &PyStatistic::inputs)
      .def_property_readonly("_empty", &PyStatistic::empty);

  m.def("_write_text", [](const std::string& path, const std::string& text) {
    without_gil([&] { formats::write_file_atomically(path, text); });
  });
  m.attr("REV_DEFAULT_WIDTHS") = kRevDefaultWidths;
  m.attr("REV_DEFAULT_THRESHOLDS") = kRevDefaultThresholds;
}

}  // namespace kin::python
