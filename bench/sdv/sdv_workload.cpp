// rapteam_sdv_workload N [--revotes]: prints bench/sdv's crowd of N votes as `rapteam sdv` input,
// so that the command's elapsed_us can be set beside BM_AnalyzeRequest/N (docs/sdv.md, "Speed").
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "crowd_workload.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: rapteam_sdv_workload N [--revotes]\n");
    return 2;
  }
  const auto n = static_cast<std::size_t>(std::strtoull(argv[1], nullptr, 10));
  const bool revotes = argc > 2 && std::strcmp(argv[2], "--revotes") == 0;
  const std::string text = rapteam::sdv::bench::crowd_json(n, revotes);
  std::fwrite(text.data(), 1, text.size(), stdout);
  return 0;
}
