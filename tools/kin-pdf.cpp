// kin-pdf: PDFs and moments of columns of frame streams or TSV tables.
#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistic_options.hpp"
#include "common/statistics.hpp"
#include "kin/statistics/pdf.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Histogram PDFs of columns, with their count, NaN count, mean, standard deviation (ddof 0), "
      "skewness and Pearson kurtosis (normal = 3) in the '#' header as <column>.<stat>=value. Reads "
      "frame streams and TSV tables (kin-pairs ... | kin-pdf -c dvy). Output: one row per bin, "
      "columns: column, x (bin centre), pdf, count, and with --fits the normal and Laplace "
      "(exponential) densities of the same mean and standard deviation, as in the paper's Fig. 2. "
      "Without --range, the range is each column's [min, max] and the values are held in memory. The header "
      "holds the exact state (<column>.m2, .m3, .m4, .lo, .hi, .below, .above): kin-merge adds tables of "
      "parts of the frames (made with the same --range) into the table of all of them.",
      "kin-pdf"};
  kin::tools::FrameInput input;
  kin::tools::PdfOptions options;
  kin::tools::Verbosity verbosity;
  kin::tools::add_frame_input(app, input);
  kin::tools::add_pdf_options(app, options);
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    const kin::PdfSettings settings = kin::tools::pdf_settings(options);
    input.columns = settings.columns;
    input.columns.push_back("radius");  // --units inertial may take d from it
    kin::PdfStatistic pdf(settings);
    pdf.set_part(kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) { pdf.add(frame); }));
    kin::tools::write_statistic(pdf, "kin-pdf", kin::tools::inputs_text(input.paths));
    return 0;
  });
}
