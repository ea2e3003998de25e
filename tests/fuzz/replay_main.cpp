// A main() for fuzz targets built without libFuzzer: it feeds every file named on the command line
// (or found in a named directory) to LLVMFuzzerTestOneInput once, so that each target's corpus runs
// as an ordinary regression test in every build. With clang and -DRAPTEAM_FUZZ=ON the same target
// links against libFuzzer instead and explores.
//
// Where libFuzzer is not available, `-max_total_time=S [-seed=N]` (libFuzzer's spelling) makes it
// explore a little too: after the replay it mutates corpus inputs at random (flip, insert, erase,
// duplicate a span, splice two inputs) for S seconds and prints how many it ran. A crash ends the
// process, as under libFuzzer; the seed printed first makes the same inputs again.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {(std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()};
}

// The input being run, for the crash handler: the one piece of global state, in a test driver.
const std::string* g_current = nullptr;

// On a crash (or a SIGTERM from a timeout), the input that caused it goes to ./crash-input
// (write() only: a signal handler),
// then the signal does what it would have.
void save_crash(int sig) {
  if (g_current != nullptr) {
    const int fd = ::open("crash-input", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      static_cast<void>(::write(fd, g_current->data(), g_current->size()));
      ::close(fd);
    }
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void run_bytes(const std::string& bytes) {
  g_current = &bytes;
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

// One random change to `input` (which may come out empty), bounded to 64 KiB.
void mutate(std::string& input, const std::vector<std::string>& corpus, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  const std::size_t at = pick(input.size() + 1);
  switch (rng() % 5) {
    case 0:
      if (!input.empty()) {
        input[pick(input.size())] = static_cast<char>(rng());
      }
      break;
    case 1:
      input.insert(at, 1 + pick(8), static_cast<char>(rng()));
      break;
    case 2:
      input.erase(at, pick(16) + 1);
      break;
    case 3:
      if (!input.empty()) {
        const std::size_t from = pick(input.size());
        const std::string span = input.substr(from, 1 + pick(64));
        input.insert(at, span);
      }
      break;
    default: {
      const std::string& other = corpus[pick(corpus.size())];
      const std::size_t from = pick(other.size() + 1);
      input = input.substr(0, at) + other.substr(from);
      break;
    }
  }
  if (input.size() > 65536) {
    input.resize(65536);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t count = 0;
  double seconds = 0;
  std::uint64_t seed = std::random_device{}();
  std::vector<std::string> corpus;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg.rfind("-max_total_time=", 0) == 0) {
      seconds = std::stod(std::string(arg.substr(16)));
      continue;
    }
    if (arg.rfind("-seed=", 0) == 0) {
      seed = std::stoull(std::string(arg.substr(6)));
      continue;
    }
    if (arg.rfind("-", 0) == 0) {
      continue;  // another libFuzzer flag: nothing to do here
    }
    const std::filesystem::path path(argv[i]);
    if (std::filesystem::is_directory(path)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(path)) {
        if (entry.is_regular_file()) {
          files.push_back(entry.path());
        }
      }
      std::sort(files.begin(), files.end());
      for (const auto& file : files) {
        corpus.push_back(read_file(file));
        run_bytes(corpus.back());
        ++count;
      }
    } else {
      corpus.push_back(read_file(path));
      run_bytes(corpus.back());
      ++count;
    }
  }
  std::printf("replayed %zu inputs\n", count);
  if (seconds <= 0) {
    return count == 0 ? 1 : 0;
  }
  if (corpus.empty()) {
    corpus.emplace_back();
  }
  std::printf("mutating with seed %llu for %g s\n", static_cast<unsigned long long>(seed), seconds);
  std::fflush(stdout);
  for (int sig : {SIGILL, SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGTERM}) {
    std::signal(sig, save_crash);
  }
  std::mt19937_64 rng(seed);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::uint64_t executions = 0;
  while (std::chrono::steady_clock::now() < end) {
    std::string input = corpus[static_cast<std::size_t>(rng() % corpus.size())];
    for (int k = 1 + static_cast<int>(rng() % 4); k > 0; --k) {
      mutate(input, corpus, rng);
    }
    run_bytes(input);
    ++executions;
  }
  std::printf("stat::number_of_executed_units: %llu\n",
              static_cast<unsigned long long>(executions + count));
  return 0;
}
