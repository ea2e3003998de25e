// frame_workload N EPS [SEED]: prints seed 002's section V workload as `rapteam frame` input, the
// instance BM_Search uses (w = h = 500, zmin = 40, zmax = 80, 4:3, std::mt19937_64(1000 + SEED)),
// so that the command's elapsed_us can be set beside the library benchmark on the same problem.
// Coordinates are printed with 17 significant digits: the parsed problem is exactly the bench's.
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <rapteam/camera/workload.hpp>

int main(int argc, char** argv) {
  using namespace rapteam::camera;
  if (argc < 3) {
    std::fprintf(stderr, "usage: frame_workload N EPS [SEED]\n");
    return 2;
  }
  const auto n = static_cast<std::size_t>(std::strtoull(argv[1], nullptr, 10));
  const double eps = std::strtod(argv[2], nullptr);
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 0;
  const Camera camera{500, 500, 40, 80, 4, 3};
  std::mt19937_64 random(1000 + seed);
  const std::vector<Request> requests = seed_workload(camera, n, random);
  std::printf(R"({"w": 500, "h": 500, "zmin": 40, "zmax": 80, "kx": 4, "ky": 3, "eps": %.17g, )"
              R"("algorithm": "bnb", "requests": [)",
              eps);
  for (std::size_t i = 0; i < requests.size(); ++i) {
    std::printf("%s{\"polygon\": [", i == 0 ? "" : ",\n ");
    const auto& points = requests[i].region.vertices();
    for (std::size_t k = 0; k < points.size(); ++k) {
      std::printf("%s[%.17g, %.17g]", k == 0 ? "" : ", ", points[k].x, points[k].y);
    }
    std::printf("], \"z\": %.17g}", requests[i].z);
  }
  std::printf("]}\n");
  return 0;
}
