// rbso bench EXPERIMENT.yaml [-j N] [--out DIR] [--shard K/N]   and   rbso bench merge DIR... --out DIR
#include "commands.hpp"

#include "rbso/experiments/bench.hpp"
#include "rbso/core/error.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace rbso::cli {
namespace {

struct BenchArgs {
  std::string experiment;
  std::string out;  // default: out/bench/<experiment name>
  int jobs = 0;
  std::string shard = "1/1";
};

struct MergeArgs {
  std::vector<std::string> folders;
  std::string out;
};

void parseShard(const std::string& text, int& index, int& count) {
  const std::size_t slash = text.find('/');
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    index = std::stoi(text.substr(0, slash), &a);
    count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw ConfigError({"--shard", 0}, "--shard", "expected K/N (e.g. 2/8), got '" + text + "'");
  }
  if (count < 1 || index < 1 || index > count) {
    throw ConfigError({"--shard", 0}, "--shard", "expected 1 <= K <= N in K/N, got '" + text + "'");
  }
}

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  std::ostringstream o;
  if (s >= 3600) o << s / 3600 << "h";
  if (s >= 60) o << (s / 60) % 60 << "m";
  o << s % 60 << "s";
  return o.str();
}

// A bar on a terminal (redrawn in place), a plain line every 10 s or 10% otherwise.
class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(::isatty(STDERR_FILENO) == 1) {}

  void operator()(const BenchProgress& p) {
    const double rate = p.elapsedSeconds > 0 ? p.done / p.elapsedSeconds : 0.0;
    const double eta = rate > 0 ? (p.pending - p.done) / rate : 0.0;
    std::ostringstream line;
    line.setf(std::ios::fixed);
    line.precision(2);
    line << p.done << "/" << p.pending << " runs";
    if (p.failed > 0) line << " (" << p.failed << " failed)";
    if (p.skipped > 0) line << " (+" << p.skipped << " done before)";
    line << "  " << rate << " runs/s  ETA " << (p.done > 0 ? duration(eta) : std::string("-"));
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = p.pending > 0 ? static_cast<int>(kWidth * p.done / p.pending) : kWidth;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '-') << "] "
                << line.str() << "\033[K" << (p.done == p.pending ? "\n" : "")
                << std::flush;  // clear the rest of the line
      return;
    }
    const bool tenth = p.pending > 0 && (10 * p.done / p.pending) != (10 * lastDone_ / p.pending);
    if (p.done == 0 || p.done == p.pending || tenth || p.elapsedSeconds - lastPrint_ >= 10.0) {
      std::cerr << "bench: " << line.str() << "\n";
      lastPrint_ = p.elapsedSeconds;
    }
    lastDone_ = p.done;
  }

 private:
  bool tty_;
  std::size_t lastDone_ = 0;
  double lastPrint_ = 0.0;
};

// The summary as a table on the terminal (summary.csv has every column).
void printSummary(const std::vector<BenchSummaryRow>& rows) {
  std::size_t width = 6;
  for (const BenchSummaryRow& r : rows) width = std::max(width, r.scenario.size() + 1 + r.config.size());
  std::printf("  %-*s %6s %9s %22s %12s %8s\n", static_cast<int>(width), "config", "runs", "found all",
              "steps to all [q1, q3]", "path length", "wall s");
  for (const BenchSummaryRow& r : rows) {
    const std::string name = r.scenario + "/" + r.config;
    char steps[64];
    std::snprintf(steps, sizeof steps, "%.0f [%.0f, %.0f]", r.stepsMedian, r.stepsQ1, r.stepsQ3);
    std::printf("  %-*s %6d %8.0f%% %22s %12.0f %8.2f\n", static_cast<int>(width), name.c_str(), r.runs,
                100.0 * r.foundAllRate, steps, r.pathLengthMean, r.wallTimeMean);
  }
  std::fflush(stdout);
}

void printOutputs(const std::string& out) {
  std::cout << "  wrote          " << out << "/{runs.jsonl,summary.csv,report.md,*.log,plots/}\n";
}

int bench(const BenchArgs& args) {
  const Experiment ex = loadExperiment(args.experiment);
  BenchOptions options;
  options.outDir = args.out.empty() ? "out/bench/" + ex.name : args.out;
  options.jobs = args.jobs;
  parseShard(args.shard, options.shardIndex, options.shardCount);
  ProgressPrinter printer;
  options.onProgress = [&](const BenchProgress& p) { printer(p); };
  const BenchOutcome o = runExperiment(ex, options);
  std::cout.setf(std::ios::fixed);
  std::cout.precision(2);
  std::cout << "rbso bench " << args.experiment << "  (" << ex.name << ", " << ex.scenarios.size()
            << " scenarios x " << ex.configs.size() << " configs x " << ex.seeds.size()
            << " seeds = " << o.total << " runs; shard " << args.shard << ": " << o.inShard << ")\n";
  std::cout << "  ran            " << o.ran << " runs in " << o.seconds << " s ("
            << (o.seconds > 0 ? o.ran / o.seconds : 0.0) << " runs/s), " << o.skipped << " already done\n"
            << std::flush;
  printSummary(o.summary);
  printOutputs(options.outDir);
  // Failed runs are recorded and the others ran; the experiment is incomplete until they succeed.
  if (!o.failures.empty()) {
    const BenchFailure& f = o.failures.front();
    std::cerr << "rbso bench: " << o.failures.size() << " of " << o.inShard << " runs failed (" << f.scenario
              << "/" << f.config << " seed " << f.seed << ": " << f.error
              << (o.failures.size() > 1 ? "; and others" : "") << "); see " << options.outDir
              << "/report.md\n";
    return 1;
  }
  return 0;
}

int merge(const MergeArgs& args) {
  const std::size_t runs = mergeBenchFolders(args.folders, args.out);
  std::cout << "rbso bench merge: " << args.folders.size() << " folders, " << runs << " runs\n";
  printOutputs(args.out);
  return 0;
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Run an experiment (scenarios x configs x seeds): resumable, parallel; OMPL logs, CSV, plots");
  cmd->add_option("EXPERIMENT", args->experiment, "experiment file (YAML)");
  cmd->add_option("-j,--jobs", args->jobs, "runs at a time (0: one per core)")->capture_default_str();
  cmd->add_option("--out", args->out, "output folder (default out/bench/<name>); rerun to resume");
  cmd->add_option("--shard", args->shard, "run only every N-th run from the K-th (K/N, 1 <= K <= N)")
      ->capture_default_str();
  auto margs = std::make_shared<MergeArgs>();
  CLI::App* m = cmd->add_subcommand("merge", "Combine the output folders of shards into one");
  m->add_option("FOLDERS", margs->folders, "bench output folders")->required();
  m->add_option("--out", margs->out, "merged output folder")->required();
  m->callback([args, cmd, margs] {
    // `rbso bench EXP merge ...` would silently drop EXP, -j or --shard.
    if (!args->experiment.empty() || cmd->count("--jobs") || cmd->count("--shard") || cmd->count("--out")) {
      throw CLI::ValidationError("bench merge",
                                 "takes only FOLDERS and --out (an experiment file named merge: ./merge)");
    }
    select([margs] { return merge(*margs); });
  });
  cmd->callback([args, cmd] {
    if (cmd->got_subcommand("merge")) return;
    if (args->experiment.empty()) throw CLI::RequiredError("EXPERIMENT");
    select([args] { return bench(*args); });
  });
}

}  // namespace rbso::cli
