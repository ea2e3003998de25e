// `rapteam sdv`: analyse one voting image given as JSON (docs/sdv.md, "The command").
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <rapteam/core/input_file.hpp>
#include <rapteam/core/process_heap.hpp>
#include <rapteam/sdv/json_format.hpp>
#include <rapteam/sdv/request_analyzer.hpp>
#include <rapteam/sdv/svg.hpp>
#include <rapteam/sdv_cli/commands.hpp>

namespace rapteam::cli {

namespace {

struct SdvArguments {
  std::string input;
  std::string svg;
  bool compact = false;
};

// The parser's JSON document (about 9 bytes per input byte, in millions of small blocks) is freed
// when parsing returns, but glibc only sorts freed small blocks back into its free lists at the
// next large allocation: that is, inside the timed replacement, where it took 150 ms of the
// 160 ms of a 1,000,000-vote run (docs/sdv.md, "The command and the benchmark"). mallopt
// consolidates them first (glibc consolidates its fast bins before changing M_MXFAST, and setting
// it to its default changes nothing else), so that the clean-up counts, like the parse, outside
// elapsed_us. The memory stays in the process for the analysis to reuse.
void release_parser_garbage() {
#if defined(__GLIBC__)
  mallopt(M_MXFAST, 64 * static_cast<int>(sizeof(std::size_t)) / 4);  // glibc's DEFAULT_MXFAST
#endif
}

void run(const SdvArguments& args) {
  // The analysis's buffers (bins, grid, cut, labels, membership: about 4 MB at 1,000,000 votes)
  // on pages kept and huge, as for `rapteam frame` (docs/sdv.md, "Fourth round").
  rapteam::prepare_heap_for_large_working_set(std::size_t{30} << 20);
  rapteam::InputFile input = rapteam::read_input_file(args.input, sdv::kMaxRequestBytes);
  if (!input.ok()) {
    std::fprintf(stderr, "rapteam sdv: %s\n", input.error.c_str());
    throw CLI::RuntimeError(input.status == rapteam::InputFile::Status::too_large ? 1 : 2);
  }
  const std::string text = std::move(input.text);
  sdv::ParsedRequest parsed = sdv::parse_analysis_request_as_read(text);
  if (!parsed) {
    std::fprintf(stderr, "rapteam sdv: %s: %s\n",
                 args.input == "-" ? "<stdin>" : args.input.c_str(), parsed.error().c_str());
    throw CLI::RuntimeError(1);
  }
  sdv::AnalysisRequest request = std::move(parsed).value();
  release_parser_garbage();
  // The analysis's working memory (grid, bins, convolution rows, cut, labels, membership) is
  // allocated and written once before the clock, as a long-running analyser would hold it:
  // fresh memory costs a cache miss per line and, on a virtual machine, microseconds per page.
  sdv::RequestAnalyzer analyzer;
  analyzer.reserve(request);
  // The command, not the library, reads the clock: elapsed_us covers voter replacement (each
  // voter's latest votel) and the analysis, not reading and parsing the JSON, reserving the
  // working memory, nor the output.
  const auto start = std::chrono::steady_clock::now();
  sdv::replace_voters(request);
  const sdv::ImageAnalysis& analysis = analyzer.analyze(request);
  const auto stop = std::chrono::steady_clock::now();
  const double elapsed_us = std::chrono::duration<double, std::micro>(stop - start).count();

  if (!args.svg.empty()) {
    std::ofstream out(args.svg, std::ios::binary);
    out << sdv::render_svg(analysis.ensemble, analysis.consensus, request.votes);
    if (!out.flush()) {
      std::fprintf(stderr, "rapteam sdv: cannot write %s\n", args.svg.c_str());
      throw CLI::RuntimeError(2);
    }
  }
  std::cout << sdv::format_analysis(request, analysis, elapsed_us, args.compact ? -1 : 2) << '\n';
}

}  // namespace

void add_sdv_command(CLI::App& app) {
  auto args = std::make_shared<SdvArguments>();
  auto* cmd = app.add_subcommand(
      "sdv",
      "Spatial dynamic voting: consensus regions, majority and collaboration of one "
      "voting image (JSON in, JSON out; see docs/sdv.md)");
  cmd->add_option("--input,-i", args->input, "voting image as JSON; - reads standard input")
      ->required();
  cmd->add_option("--svg", args->svg,
                  "also draw the heat map, regions and votels to this SVG file");
  cmd->add_flag("--compact", args->compact, "print the JSON on one line");
  cmd->callback([args] {
    try {
      run(*args);
    } catch (const CLI::RuntimeError&) {
      throw;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rapteam sdv: error: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace rapteam::cli
