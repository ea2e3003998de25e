// `rapteam vote --image PICTURE --question TEXT`: people vote on a picture in their browsers
// (issue 15): the voting page's server for one or more voting periods, then the results.
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include <rapteam/core/input_file.hpp>
#include <rapteam/sdv/store.hpp>
#include <rapteam/sdv_cli/commands.hpp>
#include <rapteam/sdv_cli/vote_server.hpp>

namespace rapteam::cli {

namespace {

struct VoteArguments {
  std::string image;
  std::string question;
  double period_s = 30.0;
  int periods = 1;
  double width = 320.0;
  double height = 240.0;
  int grid = 160;
  std::string crowd = "web";
  std::string db = "rapteam-votes.db";
  bool no_db = false;
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;
  std::string token;
  double linger_s = 0.0;
};

std::string image_type(const std::string& path) {
  auto ends = [&](std::string_view suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends(".svg")) {
    return "image/svg+xml";
  }
  if (ends(".jpg") || ends(".jpeg")) {
    return "image/jpeg";
  }
  if (ends(".gif")) {
    return "image/gif";
  }
  if (ends(".webp")) {
    return "image/webp";
  }
  return "image/png";
}

void run(const VoteArguments& args) {
  constexpr std::size_t kMaxImageBytes = 16u << 20;
  rapteam::InputFile input = rapteam::read_input_file(args.image, kMaxImageBytes);
  if (!input.ok()) {
    std::fprintf(stderr, "rapteam vote: %s\n", input.error.c_str());
    throw CLI::RuntimeError(input.status == rapteam::InputFile::Status::too_large ? 1 : 2);
  }
  sdv_cli::VoteOptions options;
  options.server.address = args.address;
  options.server.port = args.port;
  options.server.token = args.token;
  options.question = args.question;
  options.image = std::move(input.text);
  options.image_type = image_type(args.image);
  options.period_s = args.period_s;
  options.periods = args.periods;
  options.crowd_name = args.crowd;
  auto& grid = options.crowd.session.grid;
  grid.width = args.width;
  grid.height = args.height;
  grid.cols = args.grid;
  grid.rows = args.grid;
  // As the crowd RAP's default (adapters/sdv/adapter/src/roster_options.cpp): a click's worth.
  options.crowd.session.covariance =
      sdv::Covariance::isotropic(std::max(args.width, args.height) / 32.0);
  if (!args.no_db) {
    options.db = args.db;
  }
  std::unique_ptr<sdv_cli::VoteServer> server;
  try {
    server = std::make_unique<sdv_cli::VoteServer>(std::move(options));
  } catch (const sdv::StoreError& e) {
    std::fprintf(stderr, "rapteam vote: %s\n", e.what());
    throw CLI::RuntimeError(1);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rapteam vote: %s\n", e.what());
    throw CLI::RuntimeError(1);
  }
  std::fprintf(stderr, "voting page: %s\n", server->server().url("vote.html").c_str());
  std::fflush(stderr);
  const auto total = std::chrono::duration<double>(args.period_s * args.periods + 60.0);
  if (!server->wait_done(std::chrono::duration_cast<std::chrono::milliseconds>(total))) {
    std::fprintf(stderr, "rapteam vote: the voting periods did not close in time\n");
    throw CLI::RuntimeError(1);
  }
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : server->results()) {
    const auto& c = r.outcome.consensus;
    out.push_back({{"period", r.period},
                   {"voters", r.outcome.voters.size()},
                   {"votels", r.outcome.votels.size()},
                   {"regions", c.regions.size()},
                   {"majority", c.majority ? nlohmann::json(*c.majority) : nlohmann::json()},
                   {"collaboration", c.collaboration}});
  }
  std::printf("%s\n",
              nlohmann::json{{"periods", out},
                             {"accepted", server->accepted()},
                             {"refused", server->refused()},
                             {"db", args.no_db ? nlohmann::json() : nlohmann::json(args.db)}}
                  .dump()
                  .c_str());
  std::fflush(stdout);
  // The pages keep showing the results for a while (--linger).
  std::this_thread::sleep_for(std::chrono::duration<double>(args.linger_s));
}

}  // namespace

void add_vote_command(CLI::App& app) {
  auto args = std::make_shared<VoteArguments>();
  auto* cmd = app.add_subcommand(
      "vote",
      "Spatial dynamic voting in the browser: serves the voting page (the picture, the question, "
      "a countdown, every votel live, the consensus and majority regions, the voters ranked by "
      "leadership score) for --periods voting periods, stores them, prints the results as JSON");
  cmd->add_option("--image", args->image, "The picture to vote on (PNG, JPEG, GIF, WebP, SVG)")
      ->required();
  cmd->add_option("--question", args->question, "The question the voters answer")->required();
  cmd->add_option("--duration", args->period_s, "Seconds each voting period lasts")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--periods", args->periods, "Voting periods, one after the other")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--width", args->width, "The image's width in voting units")
      ->check(CLI::Range(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--height", args->height, "Its height")
      ->check(CLI::Range(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--grid", args->grid, "Cells per side of the analysis grid")
      ->check(CLI::Range(8, 1024))
      ->capture_default_str();
  cmd->add_option("--crowd", args->crowd, "The crowd's name in the store")->capture_default_str();
  cmd->add_option("--db", args->db, "SQLite file the periods, votels and scores go to")
      ->capture_default_str();
  cmd->add_flag("--no-db", args->no_db, "Store nothing");
  cmd->add_option("--web-address", args->address, "Where the page is served (loopback unless told)")
      ->capture_default_str();
  cmd->add_option("--web-port", args->port, "Its port (0: any free port)")->capture_default_str();
  cmd->add_option("--web-token", args->token,
                  "The sign-in token (default: a new one, printed in the address)");
  cmd->add_option("--linger", args->linger_s,
                  "Seconds to keep serving the results after the last period")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cmd->footer(
      "Exit status: 0 on success, 1 if the store or the server failed, 2 for bad usage (a "
      "missing image, a value out of range). See docs/sdv.md and interfaces/web-api.md.");
  cmd->callback([args] {
    try {
      run(*args);
    } catch (const CLI::RuntimeError&) {
      throw;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rapteam vote: error: %s\n", e.what());
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace rapteam::cli
