// kin-fit: power-law fit y = a x^n of two table columns, weighted by a third's errors if given.
#include <cmath>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/table.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/power_law.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Fit y = a x^n to two columns of a kin table (or TSV, or frames) by least squares on log y against "
      "log x, and print a one-row table: prefactor a, exponent n, their standard errors, R^2 of the log-log "
      "fit and the number of points. Unweighted, the errors come from the residuals. With --y-error COLUMN "
      "(each y's standard error, e.g. from block averages) the fit is weighted, point k by (y_k / e_k)^2 (its "
      "log error's inverse square); the errors of a and n then come from the weights, scaled by "
      "S = sqrt(chi^2 / (N - 2)) when S > 1 (the points scatter beyond their errors), and the table adds "
      "chi_squared and error_scale (S, or 1). Rows with NaN in a column used are left out.",
      "kin-fit"};
  kin::tools::FrameInput input;
  kin::tools::Verbosity verbosity;
  std::string xname, yname, error_name;
  kin::tools::add_frame_input(app, input);
  app.add_option("-x", xname, "Column of x")->required();
  app.add_option("-y", yname, "Column of y")->required();
  app.add_option("-e,--y-error", error_name, "Column of y's standard errors: a weighted fit");
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    const bool weighted = !error_name.empty();
    std::vector<double> x, y, e;
    kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) {
      for (const auto& n : {xname, yname, error_name}) {
        if (!n.empty() && !frame.has(n)) throw kin::Error("no column '" + n + "' in the input");
      }
      // Real or integer columns (a table's counts), as numbers.
      std::vector<double> x_buffer, y_buffer, e_buffer(weighted ? 0 : frame.size(), 0.0);
      const auto xs = frame.numbers(xname, x_buffer), ys = frame.numbers(yname, y_buffer);
      const auto es = weighted ? frame.numbers(error_name, e_buffer) : std::span<const double>(e_buffer);
      for (std::size_t i = 0; i < frame.size(); ++i) {
        if (std::isnan(xs[i]) || std::isnan(ys[i]) || std::isnan(es[i])) continue;
        // Named by the row, which the fit's own count of points (NaN rows left out) is not.
        if (!(xs[i] > 0.0) || !(ys[i] > 0.0) || !std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
          throw kin::Error("row " + std::to_string(i + 1) + ": (" + xname + ", " + yname + ") = (" +
                           kin::format_number(xs[i]) + ", " + kin::format_number(ys[i]) +
                           "): a power law needs positive, finite x and y");
        }
        x.push_back(xs[i]);
        y.push_back(ys[i]);
        e.push_back(es[i]);
      }
    });
    const kin::PowerLawFit fit = weighted ? kin::fit_power_law(x, y, e) : kin::fit_power_law(x, y);
    kin::tools::TableWriter table("kin-fit");
    table.meta("model", "y=a*x^n");
    table.meta("x", xname);
    table.meta("y", yname);
    if (weighted) table.meta("y_error", error_name);
    std::vector<std::pair<std::string, kin::ColumnType>> columns{
        {"prefactor", kin::ColumnType::Real},       {"exponent", kin::ColumnType::Real},
        {"prefactor_error", kin::ColumnType::Real}, {"exponent_error", kin::ColumnType::Real},
        {"r_squared", kin::ColumnType::Real},       {"points", kin::ColumnType::Integer}};
    if (weighted) {
      columns.push_back({"chi_squared", kin::ColumnType::Real});
      columns.push_back({"error_scale", kin::ColumnType::Real});
    }
    table.columns(columns);
    table.cell(fit.prefactor).cell(fit.exponent).cell(fit.prefactor_error).cell(fit.exponent_error).cell(fit.r_squared);
    table.cell(static_cast<std::int64_t>(fit.points));
    if (weighted) table.cell(fit.chi_squared).cell(fit.error_scale);
    table.end_row();
    table.close();
    return 0;
  });
}
