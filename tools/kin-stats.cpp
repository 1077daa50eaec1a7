// kin-stats: several statistics of the same frames in one read, each to its own table, the
// whole run and per block of consecutive frames in the same pass.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistic_options.hpp"
#include "common/statistics.hpp"
#include "kin/defaults.hpp"
#include "kin/formats/output_check.hpp"
#include "kin/formats/output_stage.hpp"
#include "kin/pairs.hpp"
#include "kin/partition.hpp"

namespace {

constexpr std::string_view kBlock = "{block}";

// The pair-velocity PDF's own options beside kin-pdf's: how pairs are found (kin-pairs').
struct PairOptions {
  std::optional<double> cutoff;
  kin::tools::ShearRateOption gdot;
};

// One statistic asked for: where its table goes and what it needs of a frame.
struct Request {
  std::string option;  // --pdf, ...
  std::string tool;    // whose table it is (kin-pdf, ...)
  std::string output;  // with {block} when per block
  bool per_block = false;
  std::vector<std::string> columns;  // what it reads of a frame
  bool pairs = false;                // it takes the frames' neighbour pairs
  std::optional<double> cutoff, diameter;
  std::shared_ptr<PairOptions> pair_options;
  std::function<std::unique_ptr<kin::Statistic>()> make;  // an empty statistic of these settings
  // The whole run's statistic, or one per block; their tables, made before any frame is read.
  std::vector<std::unique_ptr<kin::Statistic>> statistics;
  std::vector<std::unique_ptr<kin::formats::TableWriter>> tables;
  std::vector<kin::PartRecord> parts;  // per block
};

// "OUTPUT OPTIONS..." of one statistic: the output, and its options parsed as its tool parses
// them (errors said after the option that gave them).
std::pair<std::string, std::string> split_request(const std::string& option, const std::string& text) {
  const auto start = text.find_first_not_of(' ');
  if (start == std::string::npos) throw CLI::ValidationError(option, "give OUTPUT OPTIONS, e.g. 'pdf.tsv -c dvy'");
  const auto end = text.find(' ', start);
  return {text.substr(start, end - start), end == std::string::npos ? std::string() : text.substr(end + 1)};
}

void parse_options(CLI::App& sub, const std::string& option, const std::string& text) {
  try {
    sub.parse(text, false);
  } catch (const CLI::ParseError& e) {
    throw CLI::ValidationError(option, "'" + text + "': " + e.what());
  }
}

// A statistic's settings from its options, as its own tool takes them.
Request make_request(const std::string& option, const std::string& text, bool blocks, bool sharded) {
  auto [output, options_text] = split_request(option, text);
  Request r;
  r.option = option;
  r.output = output;
  r.per_block = output.find(kBlock) != std::string::npos;
  if (r.per_block && !blocks) throw CLI::ValidationError(option, "'" + output + "' holds {block}: give --blocks B");
  CLI::App sub{"", option.substr(2)};
  // A block or a shard is a part of the run: its defaults are not cut to its own box.
  const bool split = r.per_block || sharded;
  auto& make = r.make;
  if (option == "--pdf" || option == "--pairs-pdf") {
    auto o = std::make_shared<kin::tools::PdfOptions>();
    kin::tools::add_pdf_options(sub, *o);
    if (option == "--pairs-pdf") {
      r.pair_options = std::make_shared<PairOptions>();
      sub.add_option("--cutoff", r.pair_options->cutoff, "Neighbour distance (default: 2 d)")
          ->check(kin::tools::positive());
      kin::tools::add_shear_rate_option(sub, r.pair_options->gdot);
    }
    parse_options(sub, option, options_text);
    const auto settings = kin::tools::pdf_settings(*o);
    r.tool = "kin-pdf";
    r.pairs = option == "--pairs-pdf";
    r.columns = settings.columns;
    if (r.pairs) {
      r.columns = {"vx", "vy", "vz", "id"};
      r.cutoff = r.pair_options->cutoff;
      r.diameter = o->units.diameter;
    }
    make = [settings] { return std::make_unique<kin::PdfStatistic>(settings); };
  } else if (option == "--rev") {
    kin::tools::RevOptions o;
    kin::tools::add_rev_options(sub, o);
    parse_options(sub, option, options_text);
    const auto settings = kin::tools::rev_settings(sub, o, split);
    r.tool = "kin-rev";
    r.columns = settings.columns;
    make = [settings] { return std::make_unique<kin::RevStatistic>(settings); };
  } else if (option == "--corr") {
    kin::tools::CorrelationOptions o;
    kin::tools::add_correlation_options(sub, o);
    parse_options(sub, option, options_text);
    const auto settings = kin::tools::correlation_settings(sub, o, split);
    r.tool = "kin-corr";
    r.columns = {settings.column};
    make = [settings] { return std::make_unique<kin::CorrelationStatistic>(settings); };
  } else {
    kin::tools::ZonesOptions o;
    kin::tools::add_zones_options(sub, o);
    parse_options(sub, option, options_text);
    const auto settings = kin::tools::zones_settings(o);
    r.tool = "kin-zones";
    r.columns = settings.columns;
    make = [settings] { return std::make_unique<kin::ZonesStatistic>(settings); };
  }
  return r;
}

std::string block_output(const std::string& pattern, std::int64_t block) {
  std::string out = pattern;
  for (auto at = out.find(kBlock); at != std::string::npos; at = out.find(kBlock)) {
    out.replace(at, kBlock.size(), std::to_string(block));
  }
  return out;
}

// The pairs of a frame for a request (its cutoff, its shear rate), the frame's own box kept.
kin::Frame pairs_of(kin::Frame& frame, Request& r) {
  const kin::Box box = frame.box;
  kin::tools::resolve_shear_rate(frame, r.pair_options->gdot, false, kin::ShearRateUse::Images);
  const double cut = kin::resolve_cutoff(frame, r.cutoff, r.diameter).value;
  kin::Frame pairs = kin::pair_frame(frame, cut, r.diameter);
  frame.box = box;
  return pairs;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Several statistics of the same frames in one read, each to its own table: the same tables kin-pdf, "
      "kin-rev, kin-corr and kin-zones --report write (but for '# inputs=' when the tool read a pipe), and "
      "the pair-velocity PDF (kin-pairs | kin-pdf in one, reading the frames' neighbour pairs in process: its "
      "table says frames=N where the pipe's says 1). Each statistic is OUTPUT OPTIONS in one argument, the "
      "options its tool takes: --pdf 'pdf.tsv -c dvy,eps_s --fits --bins 80'. An OUTPUT holding {block} is "
      "that statistic on each of --blocks B blocks of consecutive frames, in the same pass, with its own "
      "options (--pdf 'blocks/pdf.{block}.tsv -c dvy --bins 1'): the table --shard K/B --shard-by block gives "
      "its tool (a first pass skips through the inputs to count their frames).",
      "kin-stats"};
  kin::tools::FrameInput input;
  kin::tools::Verbosity verbosity;
  std::vector<std::string> pdf, pairs_pdf, rev, corr, zones;
  int blocks = 0;
  kin::tools::add_frame_input(app, input);
  app.add_option("--pdf", pdf, "A PDF and moments: OUTPUT and kin-pdf's options (repeatable)")->type_name("'OUT OPTS'");
  app.add_option("--pairs-pdf", pairs_pdf,
                 "The PDF of neighbour pairs' quantities (dvx, dvy, r, ...): OUTPUT, kin-pdf's options, and "
                 "kin-pairs' --cutoff and --gdot (repeatable)")
      ->type_name("'OUT OPTS'");
  app.add_option("--rev", rev, "REV curves: OUTPUT and kin-rev's options (repeatable)")->type_name("'OUT OPTS'");
  app.add_option("--corr", corr, "A correlation: OUTPUT and kin-corr's options (repeatable)")->type_name("'OUT OPTS'");
  app.add_option("--zones", zones, "Hot and cold zones' report: OUTPUT and kin-zones' -c, -k (repeatable)")
      ->type_name("'OUT OPTS'");
  app.add_option("--blocks", blocks, "Blocks of consecutive frames for the outputs that hold {block}")
      ->check(kin::tools::integer_range(1, 1000000));
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    std::vector<Request> requests;
    for (const auto& [option, list] : std::vector<std::pair<std::string, const std::vector<std::string>*>>{
             {"--pdf", &pdf}, {"--pairs-pdf", &pairs_pdf}, {"--rev", &rev}, {"--corr", &corr}, {"--zones", &zones}}) {
      for (const auto& text : *list) requests.push_back(make_request(option, text, blocks > 0, !input.shard.whole()));
    }
    if (requests.empty()) throw CLI::ValidationError("--pdf", "give at least one statistic (--pdf, --rev, ...)");
    bool any_block = false;
    for (const auto& r : requests) any_block = any_block || r.per_block;
    if (blocks > 0 && !any_block) throw CLI::ValidationError("--blocks", "no OUTPUT holds {block}");
    if (any_block && !input.shard.whole()) {
      throw CLI::ValidationError("--shard", "with --blocks: the blocks are of the whole selection");
    }
    // Every output checked, and its file made, before any frame is read.
    std::vector<kin::formats::Output> outputs;
    for (auto& r : requests) {
      const std::int64_t n = r.per_block ? blocks : 1;
      for (std::int64_t k = 1; k <= n; ++k) {
        const std::string path = r.per_block ? block_output(r.output, k) : r.output;
        outputs.push_back({path, r.option});
      }
    }
    kin::formats::check_outputs(outputs, input.paths, false);
    // The tables are put in place together, once all are made: a statistic that has nothing to
    // histogram leaves the tables of the others, and of an earlier run, as they were.
    kin::formats::OutputStage stage;
    for (auto& r : requests) {
      const std::int64_t n = r.per_block ? blocks : 1;
      for (std::int64_t k = 1; k <= n; ++k) {
        const std::string path = r.per_block ? block_output(r.output, k) : r.output;
        r.tables.push_back(std::make_unique<kin::formats::TableWriter>(r.tool, path));
        r.statistics.push_back(r.make());
      }
      if (r.per_block) r.parts.resize(static_cast<std::size_t>(blocks));
    }
    input.columns = {"radius"};
    for (const auto& r : requests) input.columns.insert(input.columns.end(), r.columns.begin(), r.columns.end());
    kin::tools::FrameSource source = kin::tools::open_frames(app, input);
    const std::int64_t total = any_block ? source.count_selected() : 0;
    if (any_block && total < blocks) {
      throw kin::Error(kin::tools::inputs_text(input.paths) + ": " + std::to_string(total) + " frames for " +
                       std::to_string(blocks) + " blocks");
    }
    std::int64_t selected = 0;
    kin::Frame frame;
    bool first = true;
    while (source.next(frame)) {
      // The block of the selection's frame `selected`: as --shard K/B --shard-by block parts it.
      const std::int64_t block = any_block ? kin::block_of(selected, total, blocks) : 0;
      kin::tools::in_context_of(source.where(), [&] {
        for (auto& r : requests) {
          const std::size_t k = r.per_block ? static_cast<std::size_t>(block) : 0;
          kin::Statistic& s = *r.statistics[k];
          if (r.pairs) {
            s.add(pairs_of(frame, r));
          } else {
            s.add(frame);
          }
          if (r.per_block) r.parts[k].add(frame);
          if (!first) continue;
          if (const auto* rev_statistic = dynamic_cast<const kin::RevStatistic*>(&s);
              rev_statistic && !rev_statistic->widths_cut().empty()) {
            kin::tools::info(r.output + ": widths: " + rev_statistic->widths_cut());
          }
          if (const auto* c = dynamic_cast<const kin::CorrelationStatistic*>(&s); c && !c->max_cut().empty()) {
            kin::tools::info(r.output + ": --max: " + c->max_cut());
          }
        }
      });
      first = false;
      ++selected;
    }
    const std::string inputs = kin::tools::inputs_text(input.paths);
    for (auto& r : requests) {
      for (std::size_t k = 0; k < r.statistics.size(); ++k) {
        r.statistics[k]->set_part(r.per_block ? r.parts[k] : source.part());
        kin::tools::write_statistic(*r.statistics[k], *r.tables[k], inputs);
      }
    }
    stage.commit();
    return 0;
  });
}
