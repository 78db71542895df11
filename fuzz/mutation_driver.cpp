// An in-process mutation fuzzer for libFuzzer-style targets: built with every compiler, so that
// the `unit` suite runs each target on a few thousand mutated inputs with a fixed seed, and a long
// run needs no clang. It is linked with one target's
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
// which must return normally for every input: a crash, an uncaught exception (std::terminate) or
// a failed sanitizer check aborts the process, and an input that runs longer than the time limit
// is a hang. In every case the offending input is written to a file first (see below), and the
// process exits non-zero.
//
// Mutations (1 to 4 per input, each chosen uniformly): flip a bit, set a byte to a random or an
// interesting value (0, 0x7f, 0xff, a quote, a bracket, a newline), insert a random byte, insert a
// dictionary token, delete a range, duplicate a range, overwrite a number with an interesting one
// (0, -1, 1e308, 5e-324, nan, inf, 2^63, ...), splice with another corpus input. Inputs start from
// the corpus; a mutant that finishes becomes a parent with probability 1/8, so that mutations
// stack (no coverage feedback: this is a blind fuzzer, libFuzzer is the guided one).
//
// Usage: mutation_driver [--runs N] [--seed S] [--timeout-ms T] [--max-len L] [--dict FILE]
//                        [--artifacts DIR] [--quiet] CORPUS_DIR_OR_FILE...
//   --runs N        executions (default 10000)
//   --seed S        seed of the mutation stream (default 1): a run is repeatable
//   --timeout-ms T  per-input limit (default 2000): a longer input is reported as a hang
//   --max-len L     longest mutant in bytes (default 65536)
//   --dict FILE     libFuzzer dictionary (lines `"token"` or `name="token"`, # comments)
//   --artifacts DIR where the offending input goes: DIR/crash-<run> or DIR/hang-<run> (default .)
// It prints a summary line: executions, seconds, executions per second, the largest time of one
// input, and the input sizes seen.
//
// The signal handler and the watchdog need the input being run: it lives in one static slot, the
// only mutable global state of this program (the library under test has none).
#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

struct Current {
  std::atomic<const std::uint8_t*> data{nullptr};
  std::atomic<std::size_t> size{0};
  std::atomic<std::int64_t> started_ns{0};  // 0: no input running
  std::atomic<std::uint64_t> run{0};
  char crash_path[4096] = {};
  char hang_path[4096] = {};
};
Current g_current;  // see the header comment

// Async-signal-safe: writes the running input to `path` with open/write only.
void dump_input(const char* path) {
  const int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  const std::uint8_t* d = g_current.data.load();
  std::size_t left = g_current.size.load();
  while (d != nullptr && left > 0) {
    const ssize_t n = ::write(fd, d, left);
    if (n <= 0) break;
    d += n;
    left -= static_cast<std::size_t>(n);
  }
  ::close(fd);
  const char msg[] = "mutation_driver: offending input written to ";
  (void)!::write(2, msg, sizeof msg - 1);
  (void)!::write(2, path, std::strlen(path));
  (void)!::write(2, "\n", 1);
}

void on_fatal_signal(int sig) {
  dump_input(g_current.crash_path);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

using Bytes = std::vector<std::uint8_t>;

std::vector<Bytes> load_inputs(const std::vector<std::string>& paths) {
  std::vector<Bytes> out;
  auto load = [&](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    out.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  for (const auto& p : paths) {
    if (!std::filesystem::exists(p)) {
      std::fprintf(stderr, "mutation_driver: corpus %s does not exist\n", p.c_str());
      std::exit(2);
    }
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());  // a fixed order: the run is repeatable
      for (const auto& f : files) load(f);
    } else {
      load(p);
    }
  }
  return out;
}

// libFuzzer's dictionary format: one token per line in double quotes, \xNN and \\ \" escapes.
std::vector<Bytes> load_dictionary(const std::string& path) {
  std::vector<Bytes> out;
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "mutation_driver: cannot open dictionary %s\n", path.c_str());
    std::exit(2);
  }
  std::string line;
  while (std::getline(in, line)) {
    const auto q0 = line.find('"'), q1 = line.rfind('"');
    if (line.empty() || line[0] == '#' || q0 == std::string::npos || q1 <= q0) continue;
    Bytes tok;
    for (std::size_t i = q0 + 1; i < q1; ++i) {
      if (line[i] == '\\' && i + 1 < q1) {
        if (line[i + 1] == 'x' && i + 3 < q1) {
          tok.push_back(static_cast<std::uint8_t>(std::stoi(line.substr(i + 2, 2), nullptr, 16)));
          i += 3;
        } else {
          tok.push_back(static_cast<std::uint8_t>(line[++i]));
        }
      } else {
        tok.push_back(static_cast<std::uint8_t>(line[i]));
      }
    }
    if (!tok.empty()) out.push_back(tok);
  }
  return out;
}

class Mutator {
 public:
  Mutator(std::uint64_t seed, std::size_t max_len, const std::vector<Bytes>& corpus, const std::vector<Bytes>& dict)
      : rng_(seed), max_len_(max_len), corpus_(corpus), dict_(dict) {}

  void mutate(Bytes& b) {
    const int n = 1 + static_cast<int>(below(4));
    for (int k = 0; k < n; ++k) once(b);
    if (b.size() > max_len_) b.resize(max_len_);
  }
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }

 private:
  void once(Bytes& b) {
    static constexpr std::uint8_t kBytes[] = {0, 0x7f, 0xff, '"', '\'', '[', ']', '{', '}', '=', '.', ',', '\n',
                                              '#', '\\', '-', '+', 'e', '0', '9'};
    static constexpr const char* kNumbers[] = {"0", "-1", "1e308", "-1e308", "5e-324", "1e-10", "nan", "inf",
                                               "-inf", "9223372036854775807", "-9223372036854775808",
                                               "18446744073709551616", "9007199254740993", "1e200", "1e300",
                                               "0.0", "2", "1e9", "100000", "4294967296", "0x7fffffff"};
    switch (below(9)) {
      case 0:  // flip a bit
        if (!b.empty()) b[below(b.size())] ^= static_cast<std::uint8_t>(1u << below(8));
        break;
      case 1:  // set a byte
        if (!b.empty())
          b[below(b.size())] = below(2) ? static_cast<std::uint8_t>(below(256)) : kBytes[below(std::size(kBytes))];
        break;
      case 2:  // insert a byte
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(below(b.size() + 1)),
                 below(2) ? static_cast<std::uint8_t>(below(256)) : kBytes[below(std::size(kBytes))]);
        break;
      case 3:  // insert a dictionary token
        if (!dict_.empty()) {
          const Bytes& t = dict_[below(dict_.size())];
          b.insert(b.begin() + static_cast<std::ptrdiff_t>(below(b.size() + 1)), t.begin(), t.end());
        }
        break;
      case 4: {  // delete a range
        if (b.empty()) break;
        const std::size_t at = below(b.size()), len = 1 + below(std::min<std::size_t>(b.size() - at, 64));
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + len));
        break;
      }
      case 5: {  // duplicate a range
        if (b.empty()) break;
        const std::size_t at = below(b.size()), len = 1 + below(std::min<std::size_t>(b.size() - at, 256));
        const Bytes piece(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + len));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(below(b.size() + 1)), piece.begin(), piece.end());
        break;
      }
      case 6: {  // overwrite a number (a run of digits, signs, dots, e) with an interesting one
        std::vector<std::size_t> starts;
        for (std::size_t i = 0; i < b.size(); ++i)
          if (std::isdigit(b[i]) && (i == 0 || !std::isalnum(b[i - 1]))) starts.push_back(i);
        if (starts.empty()) break;
        std::size_t s = starts[below(starts.size())], e = s;
        while (e < b.size() && (std::isdigit(b[e]) || b[e] == '.' || b[e] == 'e' || b[e] == '-' || b[e] == '+')) ++e;
        if (s > 0 && b[s - 1] == '-') --s;
        const std::string num = kNumbers[below(std::size(kNumbers))];
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(s), b.begin() + static_cast<std::ptrdiff_t>(e));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(s), num.begin(), num.end());
        break;
      }
      case 7: {  // splice: a piece of another corpus input
        if (corpus_.empty()) break;
        const Bytes& o = corpus_[below(corpus_.size())];
        if (o.empty()) break;
        const std::size_t at = below(o.size()), len = 1 + below(std::min<std::size_t>(o.size() - at, 512));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(below(b.size() + 1)), o.begin() + static_cast<std::ptrdiff_t>(at),
                 o.begin() + static_cast<std::ptrdiff_t>(at + len));
        break;
      }
      default: {  // cross over: the head of this input, the tail of another
        if (corpus_.empty()) break;
        const Bytes& o = corpus_[below(corpus_.size())];
        const std::size_t cut = below(b.size() + 1), from = below(o.size() + 1);
        b.resize(cut);
        b.insert(b.end(), o.begin() + static_cast<std::ptrdiff_t>(from), o.end());
        break;
      }
    }
  }

  std::mt19937_64 rng_;
  std::size_t max_len_;
  const std::vector<Bytes>& corpus_;
  const std::vector<Bytes>& dict_;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "mutation_driver: %s\nusage: mutation_driver [--runs N] [--seed S] [--timeout-ms T] [--max-len L] "
               "[--dict FILE] [--artifacts DIR] [--quiet] CORPUS...\n",
               why);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t runs = 10000, seed = 1;
  std::int64_t timeout_ms = 2000;
  std::size_t max_len = 65536;
  std::string dict_file, artifacts = ".";
  bool quiet = false;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value after " + a).c_str());
      return argv[++i];
    };
    try {
      if (a == "--runs") runs = std::stoull(value());
      else if (a == "--seed") seed = std::stoull(value());
      else if (a == "--timeout-ms") timeout_ms = std::stoll(value());
      else if (a == "--max-len") max_len = std::stoull(value());
      else if (a == "--dict") dict_file = value();
      else if (a == "--artifacts") artifacts = value();
      else if (a == "--quiet") quiet = true;
      else if (a.rfind("--", 0) == 0) usage(("unknown option " + a).c_str());
      else inputs.push_back(a);
    } catch (const std::logic_error&) {
      usage(("bad number after " + a).c_str());
    }
  }
  if (inputs.empty()) usage("no corpus given");
  std::vector<Bytes> corpus = load_inputs(inputs);
  if (corpus.empty()) corpus.emplace_back();  // empty folders: start from the empty input
  const std::vector<Bytes> dict = dict_file.empty() ? std::vector<Bytes>{} : load_dictionary(dict_file);
  std::filesystem::create_directories(artifacts);

  for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGILL, SIGBUS}) std::signal(sig, on_fatal_signal);
  std::atomic<bool> done{false};
  std::thread watchdog([&] {
    while (!done.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const std::int64_t t0 = g_current.started_ns.load();
      if (t0 != 0 && now_ns() - t0 > timeout_ms * 1000000) {
        std::fprintf(stderr, "mutation_driver: run %llu exceeded the %lld ms limit (hang)\n",
                     static_cast<unsigned long long>(g_current.run.load()), static_cast<long long>(timeout_ms));
        dump_input(g_current.hang_path);
        std::_Exit(1);
      }
    }
  });

  Mutator mut(seed, max_len, corpus, dict);
  std::vector<Bytes> parents = corpus;
  std::int64_t slowest_ns = 0;
  std::size_t largest = 0;
  const std::int64_t start = now_ns();
  for (std::uint64_t run = 0; run < runs; ++run) {
    // The corpus inputs themselves first, then mutants.
    Bytes input = run < corpus.size() ? corpus[run] : parents[mut.below(parents.size())];
    if (run >= corpus.size()) mut.mutate(input);
    std::snprintf(g_current.crash_path, sizeof g_current.crash_path, "%s/crash-%llu", artifacts.c_str(),
                  static_cast<unsigned long long>(run));
    std::snprintf(g_current.hang_path, sizeof g_current.hang_path, "%s/hang-%llu", artifacts.c_str(),
                  static_cast<unsigned long long>(run));
    g_current.data = input.data();
    g_current.size = input.size();
    g_current.run = run;
    const std::int64_t t0 = now_ns();
    g_current.started_ns = t0;
    LLVMFuzzerTestOneInput(input.data(), input.size());
    g_current.started_ns = 0;
    const std::int64_t dt = now_ns() - t0;
    slowest_ns = std::max(slowest_ns, dt);
    largest = std::max(largest, input.size());
    if (run >= corpus.size() && mut.below(8) == 0) {
      if (parents.size() < 4096) parents.push_back(std::move(input));
      else parents[corpus.size() + mut.below(parents.size() - corpus.size())] = std::move(input);
    }
    if (!quiet && (run + 1) % 100000 == 0)
      std::fprintf(stderr, "mutation_driver: %llu runs, %.0f s\n", static_cast<unsigned long long>(run + 1),
                   static_cast<double>(now_ns() - start) * 1e-9);
  }
  done = true;
  watchdog.join();
  const double sec = static_cast<double>(now_ns() - start) * 1e-9;
  std::printf("mutation_driver: %llu runs in %.2f s (%.0f/s), seed %llu, %zu corpus inputs, slowest input %.1f ms, "
              "largest %zu bytes: no crash, no hang\n",
              static_cast<unsigned long long>(runs), sec, sec > 0 ? static_cast<double>(runs) / sec : 0.0,
              static_cast<unsigned long long>(seed), corpus.size(), static_cast<double>(slowest_ns) * 1e-6, largest);
  return 0;
}
