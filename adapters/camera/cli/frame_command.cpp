// `rapteam frame`: one pan-tilt-zoom frame for many requests (seed 002). Reads a problem as JSON,
// prints the answer as JSON (format in docs/frame-selection.md), optionally draws it as SVG.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>

#include <rapteam/camera/frame_json.hpp>
#include <rapteam/camera/frame_selection.hpp>
#include <rapteam/camera/svg.hpp>
#include <rapteam/camera_cli/commands.hpp>
#include <rapteam/core/input_file.hpp>
#include <rapteam/core/process_heap.hpp>

namespace rapteam::cli {
namespace {

// Exit codes: the input is wrong (fix the file) or a file could not be read or written.
constexpr int kBadInput = 1;
constexpr int kIoError = 2;

struct FrameArgs {
  std::string input;
  std::string svg;
  unsigned threads = 0;
};

[[noreturn]] void fail(int code, const std::string& message) {
  std::fprintf(stderr, "rapteam frame: error: %s\n", message.c_str());
  throw CLI::RuntimeError(code);
}

void run_frame(const FrameArgs& args) {
  // A search allocates and frees a layer's buffers tens of times; with the process's pages kept
  // and huge, page faults no longer take a quarter of its CPU (docs/frame-selection.md, "Issue
  // 16, fourth round"). Outside elapsed_us, which times the search alone, either way.
  prepare_heap_for_large_working_set(std::size_t{30} << 20);
  const std::string name = args.input == "-" ? "<stdin>" : args.input;
  InputFile input = read_input_file(args.input, camera::kMaxQueryBytes);
  if (!input.ok()) {
    fail(input.status == InputFile::Status::too_large ? kBadInput : kIoError, input.error);
  }
  const std::string text = std::move(input.text);
  auto query = camera::parse_frame_query(text);
  if (!query) {
    fail(kBadInput, name + ": " + query.error());
  }
  camera::SearchOptions options = query.value().options;
  options.threads = args.threads;

  camera::SearchResult result;
  std::chrono::steady_clock::duration elapsed{};
  try {
    camera::FrameSelector selector(options);
    const auto start = std::chrono::steady_clock::now();
    result = selector.select(query.value().problem);
    elapsed = std::chrono::steady_clock::now() - start;
  } catch (const camera::InputError& e) {
    fail(kBadInput, name + ": " + e.what());
  } catch (const std::system_error& e) {
    // The pool has joined whatever threads it did start.
    fail(kIoError, "cannot start " + std::to_string(options.threads) +
                       " search threads: " + e.what() + "; use a smaller --threads");
  }
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count();
  std::printf("%s\n", camera::format_frame_answer(result, static_cast<std::uint64_t>(us)).c_str());
  std::fflush(stdout);

  if (!args.svg.empty()) {
    std::ofstream out(args.svg, std::ios::binary);
    out << camera::render_svg(query.value().problem, result.frame);
    out.close();
    if (!out) {
      fail(kIoError, "cannot write " + args.svg);
    }
  }
}

}  // namespace

void add_frame_command(CLI::App& app) {
  auto args = std::make_shared<FrameArgs>();
  auto* cmd = app.add_subcommand(
      "frame",
      "Choose one pan-tilt-zoom camera frame that best satisfies many requests (seed 002). "
      "Reads the problem as JSON and prints the answer as JSON; see docs/frame-selection.md.");
  cmd->add_option("--input", args->input, "problem JSON file, or - for standard input")->required();
  cmd->add_option("--svg", args->svg,
                  "also draw the panorama, the requests and the chosen frame to this SVG file");
  cmd->add_option("--threads", args->threads, "threads to search with (0: one per core)")
      ->check(CLI::Range(0U, camera::kMaxSearchThreads))
      ->capture_default_str();
  cmd->callback([args] { run_frame(*args); });
}

}  // namespace rapteam::cli
