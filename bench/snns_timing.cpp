// snns-train and snns-batch against SNNS 4.3's batchman on the programs of
// golden/train-ff/TIMINGS.md (their .bat files are in its timing/ folder)
// and golden/batchman/TIMINGS.md: each run must end as SNNS's did (the last
// SSE, or the whole output), then the median of RUNS whole-process runs
// (wall and CPU time, from wait4) is set against SNNS's wall time, with
// connection updates per second (connections × patterns × cycles / time).
// Run on demand, not by ctest.
//
// Usage: snns_timing BUILD_DIR [RUNS]     e.g. build/bench/snns_timing build 5
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string shared_dir() {
  const std::string here = __FILE__;  // .../bench/snns_timing.cpp
  return here.substr(0, here.rfind('/')) + "/../../shared";
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Timing {
  double wall = 0, cpu = 0;  // seconds
};

// Runs `argv` in `dir` with stdout to `out`; the process's wall and CPU time.
Timing run(const std::vector<std::string>& argv, const fs::path& dir, const fs::path& out) {
  timespec t0{}, t1{};
  clock_gettime(CLOCK_MONOTONIC, &t0);
  std::fflush(stdout);  // else the child inherits the unwritten table and writes it again
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0 || !std::freopen(out.c_str(), "w", stdout)) _exit(127);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "snns_timing: %s failed\n", argv[0].c_str());
    std::exit(1);
  }
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return {static_cast<double>(t1.tv_sec - t0.tv_sec) + 1e-9 * static_cast<double>(t1.tv_nsec - t0.tv_nsec),
          seconds(usage.ru_utime) + seconds(usage.ru_stime)};
}

Timing median(std::vector<Timing> runs) {
  auto mid = [&](auto key) {
    std::sort(runs.begin(), runs.end(), [&](const Timing& a, const Timing& b) { return key(a) < key(b); });
    return key(runs[runs.size() / 2]);
  };
  return {mid([](const Timing& t) { return t.wall; }), mid([](const Timing& t) { return t.cpu; })};
}

// The cells of TIMINGS.md's row for `name` ("| `timing/font.bat` | ... |").
std::vector<std::string> timings_row(const std::string& table, const std::string& name) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    if (line.find("`timing/" + name + "`") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, '|');) {
      cell.erase(0, cell.find_first_not_of(' '));
      cell.erase(cell.find_last_not_of(' ') + 1);
      cells.push_back(cell);
    }
    return cells;  // "", program, net, patterns, work, SNNS wall time, last SSE
  }
  std::fprintf(stderr, "snns_timing: no row for %s in TIMINGS.md\n", name.c_str());
  std::exit(1);
}

std::string last_word(const std::string& text) {
  std::istringstream in(text);
  std::string word, last;
  while (in >> word) last = word;
  return last;
}

struct Workload {
  std::string name, net, patterns, learn, params, cycles, seed;  // seed empty: no shuffle
  double connections, pattern_count;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: snns_timing BUILD_DIR [RUNS]\n");
    return 1;
  }
  const fs::path build = fs::absolute(argv[1]);
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const fs::path shared = shared_dir(), corpus = shared / "snns-corpus";
  const std::string ff_timings = read(shared / "golden/train-ff/TIMINGS.md");
  const fs::path work = fs::temp_directory_path() / ("snns_timing." + std::to_string(getpid()));
  fs::create_directories(work);
  const fs::path out = work / "out.txt";
  int status = 0;

  // The three training programs (their nets' connections and patterns as TIMINGS.md lists them).
  const Workload workloads[] = {
      {"font.bat", "font_untrained.net", "font.pat", "BackpropMomentum", "0.1 0.9 0.1 0.0", "1000", "8", 4752, 150},
      {"nettalk.bat", "nettalk.net", "nettalk.pat", "Std_Backpropagation", "0.1 0.1", "100", "4", 27480, 200},
      {"letters.bat", "letters_untrained.net", "letters.pat", "Rprop", "0.1 50 4", "20000", "", 610, 26},
  };
  std::printf("%-22s %8s %9s %9s %8s %8s %11s %11s\n", "program", "SNNS s", "ours s", "ours CPU", "ratio",
              "CPU x", "SNNS CUPS", "our CUPS");
  for (const Workload& w : workloads) {
    const std::vector<std::string> row = timings_row(ff_timings, w.name);
    const double snns = std::atof(row[5].c_str());
    const double updates = w.connections * w.pattern_count * std::atof(w.cycles.c_str());
    std::vector<std::string> train = {(build / "tools/snns-train").string(), "--quiet", "--net",
                                      (corpus / w.net).string(), "--patterns", (corpus / w.patterns).string(),
                                      "--learn-func", w.learn, "--learn-params"};
    std::istringstream params(w.params);
    for (std::string v; params >> v;) train.push_back(v);
    train.insert(train.end(), {"--cycles", w.cycles});
    if (!w.seed.empty()) train.insert(train.end(), {"--shuffle", "--seed", w.seed});
    train.insert(train.end(), {"--log", (work / "log.tsv").string(), "-o", "/dev/null"});
    const std::vector<std::string> batch = {(build / "tools/snns-batch").string(), "-q", "-f",
                                            (shared / "golden/train-ff/timing" / w.name).string()};
    for (const auto& [tool, args] : {std::make_pair(std::string("snns-train"), train),
                                     std::make_pair(std::string("snns-batch"), batch)}) {
      // snns-batch runs the program where the files it names are.
      for (const std::string& f : {w.net, w.patterns}) fs::copy_file(corpus / f, work / f, fs::copy_options::overwrite_existing);
      std::vector<Timing> times;
      for (int r = 0; r <= runs; ++r) {
        const Timing t = run(args, work, out);
        if (r > 0) times.push_back(t);  // the first run warms the caches
      }
      const Timing m = median(times);
      // The last SSE printed: the log's last row (its second cell, %.9g), or batchman's "CYCLES SSE" line.
      std::string sse = tool == "snns-train" ? read(work / "log.tsv") : read(out);
      if (tool == "snns-train") {
        sse = sse.substr(0, sse.find_last_not_of('\n') + 1);
        std::istringstream last(sse.substr(sse.rfind('\n') + 1));
        std::string cycle, value;
        last >> cycle >> value;
        char g[32];
        std::snprintf(g, sizeof g, "%g", std::atof(value.c_str()));
        sse = g;
      } else {
        sse = last_word(sse);
      }
      const bool same = sse == row[6];
      if (!same) status = 1;
      std::printf("%-22s %8.2f %9.3f %9.3f %7.1fx %7.1fx %11.3g %11.3g  SSE %s%s\n",
                  (w.name + " " + tool).c_str(), snns, m.wall, m.cpu, snns / m.wall, snns / m.cpu, updates / snns,
                  updates / m.wall, sse.c_str(), same ? "" : (" DIFFERENT from SNNS's " + row[6]).c_str());
    }
  }

  // The golden paper program: its whole -q output must be batchman's (0.208 s in golden/batchman/TIMINGS.md).
  const fs::path paper = shared / "golden/batchman/paper";
  for (const char* f : {"paper.net", "learn.pat", "gen.pat"})
    fs::copy_file(paper / f, work / f, fs::copy_options::overwrite_existing);
  std::vector<Timing> times;
  for (int r = 0; r <= runs; ++r) {
    const Timing t = run({(build / "tools/snns-batch").string(), "-q", "-f", (paper / "run.bat").string()}, work, out);
    if (r > 0) times.push_back(t);
  }
  Timing m = median(times);
  const bool paper_same = read(out) == read(paper / "expected/stdout-q.txt");
  if (!paper_same) status = 1;
  std::printf("%-22s %8.3f %9.3f %9.3f %7.1fx %7.1fx %11s %11s  %s\n", "paper snns-batch", 0.208, m.wall, m.cpu,
              0.208 / m.wall, 0.208 / m.cpu, "", "", paper_same ? "stdout as SNNS's" : "stdout DIFFERENT");

  // Start-up: a program that only prints (batchman: about 1.2 ms).
  std::ofstream(work / "hello.bat") << "print(\"hello\")\n";
  times.clear();
  for (int r = 0; r <= 20 * runs; ++r) {
    const Timing t = run({(build / "tools/snns-batch").string(), "-q", "-f", "hello.bat"}, work, out);
    if (r > 0) times.push_back(t);
  }
  m = median(times);
  const bool hello = read(out) == "hello\n";
  if (!hello) status = 1;
  std::printf("%-22s %8.4f %9.4f %9.4f %7.1fx %7.1fx %11s %11s  %s\n", "start-up snns-batch", 0.0012, m.wall, m.cpu,
              0.0012 / m.wall, 0.0012 / m.cpu, "", "", hello ? "prints hello" : "output DIFFERENT");
  fs::remove_all(work);
  return status;
}
