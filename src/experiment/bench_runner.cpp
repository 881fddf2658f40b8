#include "rbso/bench.hpp"

#include "experiment/bench_data.hpp"
#include "experiment/bench_report.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/file_io.hpp"
#include "rbso/core/run_output.hpp"
#include "rbso/core/scenario.hpp"
#include "rbso/mission_setup.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

namespace rbso {
namespace {

namespace fs = std::filesystem;
using BenchRecord = experiment::RunRecord;  // not rbso::RunRecord, a mission's record
using Clock = std::chrono::steady_clock;
using Key = std::tuple<std::string, std::string, std::int64_t>;  // scenario label, config, seed

struct PlannedRun {
  std::size_t scenario = 0;
  std::size_t config = 0;
  std::int64_t seed = 0;
};

std::string shardText(int index, int count) { return std::to_string(index) + "/" + std::to_string(count); }

nlohmann::json manifestOf(const Experiment& ex, int shardIndex, int shardCount) {
  nlohmann::json m;
  m["name"] = ex.name;
  m["scenarios"] = nlohmann::json::array();
  for (const ExperimentScenario& s : ex.scenarios)
    m["scenarios"].push_back({{"label", s.label}, {"path", s.path}});
  m["configs"] = nlohmann::json::array();
  for (const ExperimentConfig& c : ex.configs) {
    nlohmann::json overrides = nlohmann::json::object();
    for (const ParamEntry& e : c.overrides) overrides[e.key] = e.value;
    m["configs"].push_back({{"name", c.name}, {"overrides", overrides}});
  }
  m["seeds"] = ex.seeds;
  m["shard"] = shardText(shardIndex, shardCount);
  m["experiment_file"] = ex.file;
  return m;
}

// What must agree for two folders to hold the same experiment (paths may differ between machines).
nlohmann::json identity(nlohmann::json manifest, bool withShard) {
  for (auto& s : manifest["scenarios"]) s.erase("path");
  manifest.erase("experiment_file");
  if (!withShard) manifest.erase("shard");
  return manifest;
}

nlohmann::json readManifest(const fs::path& dir) {
  const fs::path file = dir / "experiment.json";
  std::ifstream in(file);
  if (!in) throw ConfigError({file.string(), 0}, "experiment", "not a bench folder (no experiment.json)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError({file.string(), 0}, "experiment", std::string("not valid JSON: ") + e.what());
  }
}

BenchRecord recordFromJson(const nlohmann::json& j) {
  BenchRecord r;
  r.scenario = j.at("scenario").get<std::string>();
  r.config = j.at("config").get<std::string>();
  r.seed = j.at("seed").get<std::int64_t>();
  r.results = j.at("results");
  return r;
}

// Reads DIR/runs.jsonl. A last line without its newline or not parsing is a run killed while it was
// written: with `repair` the file is cut back to the last whole line. Any other bad line is an error.
std::vector<BenchRecord> readRuns(const fs::path& dir, bool repair) {
  const fs::path file = dir / "runs.jsonl";
  std::vector<BenchRecord> runs;
  std::ifstream in(file, std::ios::binary);
  if (!in) return runs;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t pos = 0, good = 0;
  int line = 0;
  while (pos < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', pos);
    const bool whole = end != std::string::npos;
    const std::string content = text.substr(pos, whole ? end - pos : std::string::npos);
    BenchRecord record;
    bool parsed = false;
    try {
      record = recordFromJson(nlohmann::json::parse(content));
      parsed = true;
    } catch (const std::exception&) {
    }
    const bool last = !whole || end + 1 == text.size();
    if (!parsed || !whole) {
      if (!last) throw ConfigError({file.string(), line}, "runs", "not a run record (the file is damaged)");
      break;  // torn tail: dropped
    }
    runs.push_back(std::move(record));
    pos = end + 1;
    good = pos;
  }
  if (repair && good < text.size()) {
    std::error_code ec;
    fs::resize_file(file, good, ec);
    if (ec) throw Error("cannot repair " + file.string() + ": " + ec.message());
  }
  return runs;
}

// Appends whole lines to runs.jsonl, each with one write() and on disk before append() returns.
class RunsAppender {
 public:
  explicit RunsAppender(const fs::path& file) : path_(file.string()) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error("cannot open " + path_ + ": " + std::strerror(errno));
  }
  ~RunsAppender() {
    if (fd_ >= 0) ::close(fd_);
  }
  RunsAppender(const RunsAppender&) = delete;
  RunsAppender& operator=(const RunsAppender&) = delete;

  void append(const std::string& line) {
    std::size_t written = 0;
    while (written < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw Error("cannot write " + path_ + ": " + std::strerror(errno));
      written += static_cast<std::size_t>(n);
    }
    if (::fdatasync(fd_) != 0) throw Error("cannot flush " + path_ + ": " + std::strerror(errno));
  }

 private:
  std::string path_;
  int fd_ = -1;
};

ParamEntries overridesFor(const ExperimentConfig& config, std::int64_t seed) {
  ParamEntries entries = config.overrides;
  entries.push_back({"seed", std::to_string(seed), config.where});
  return entries;
}

std::string runLine(const std::string& scenario, const std::string& config, std::int64_t seed,
                    const std::string& resultsJsonText) {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["config"] = config;
  j["seed"] = seed;
  j["results"] = nlohmann::json::parse(resultsJsonText);
  return j.dump() + "\n";
}

std::string hostName() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

std::string cpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      return (colon == std::string::npos ? line : line.substr(colon + 2)) + ", " +
             std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
    }
  }
  return std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

}  // namespace

BenchOutcome runExperiment(const Experiment& ex, const BenchOptions& options) {
  if (options.shardCount < 1 || options.shardIndex < 1 || options.shardIndex > options.shardCount) {
    throw ConfigError(
        {"--shard", 0}, "--shard",
        "expected K/N with 1 <= K <= N, got " + shardText(options.shardIndex, options.shardCount));
  }
  registerBuiltins();
  // Every (scenario, config) is built once before anything runs: bad keys, names and values fail now.
  for (const ExperimentScenario& sc : ex.scenarios) {
    for (const ExperimentConfig& c : ex.configs) {
      MissionSetup check(loadScenarioOrMap(sc.path, overridesFor(c, ex.seeds.front())));
    }
  }

  const fs::path dir(options.outDir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError({options.outDir, 0}, "--out", "cannot create the output folder: " + ec.message());
  const nlohmann::json manifest = manifestOf(ex, options.shardIndex, options.shardCount);
  if (fs::exists(dir / "experiment.json")) {
    if (identity(readManifest(dir), true) != identity(manifest, true)) {
      throw ConfigError({(dir / "experiment.json").string(), 0}, "--out",
                        "the folder holds another experiment (or shard); use a new --out");
    }
  } else {
    writeFileAtomically((dir / "experiment.json").string(), manifest.dump(2) + "\n");
  }

  std::set<Key> finished;
  for (const BenchRecord& r : readRuns(dir, true)) finished.insert({r.scenario, r.config, r.seed});

  BenchOutcome outcome;
  std::vector<PlannedRun> pending;
  std::size_t index = 0;
  for (std::size_t s = 0; s < ex.scenarios.size(); ++s) {
    for (std::size_t c = 0; c < ex.configs.size(); ++c) {
      for (std::int64_t seed : ex.seeds) {
        const bool mine = static_cast<int>(index++ % options.shardCount) == options.shardIndex - 1;
        if (!mine) continue;
        ++outcome.inShard;
        if (finished.count({ex.scenarios[s].label, ex.configs[c].name, seed})) {
          ++outcome.skipped;
        } else {
          pending.push_back({s, c, seed});
        }
      }
    }
  }
  outcome.total = index;

  const auto t0 = Clock::now();
  BenchProgress progress;
  progress.pending = pending.size();
  progress.skipped = outcome.skipped;
  std::mutex mutex;  // guards the appender, progress and the callback
  if (options.onProgress) options.onProgress(progress);
  if (!pending.empty()) {
    RunsAppender appender(dir / "runs.jsonl");
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::exception_ptr failure;
    auto work = [&] {
      while (!stop) {
        const std::size_t i = next++;
        if (i >= pending.size()) return;
        const PlannedRun& run = pending[i];
        const ExperimentScenario& sc = ex.scenarios[run.scenario];
        const ExperimentConfig& config = ex.configs[run.config];
        try {
          const auto start = Clock::now();
          MissionSetup setup(loadScenarioOrMap(sc.path, overridesFor(config, run.seed)));
          MissionOptions mission;
          mission.recordTrajectory = false;
          const rbso::RunRecord record = setup.run(mission);
          const double wall = std::chrono::duration<double>(Clock::now() - start).count();
          const std::string line = runLine(
              sc.label, config.name, run.seed,
              resultsJson(setup.scenario(), record, RunInfo{RBSO_VERSION, wall, setup.resolvedConfig()}));
          std::lock_guard<std::mutex> lock(mutex);
          appender.append(line);
          ++progress.done;
          progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
          if (options.onProgress) options.onProgress(progress);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
          stop = true;
        }
      }
    };
    const std::size_t jobs = options.jobs > 0 ? static_cast<std::size_t>(options.jobs)
                                              : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> threads;
    for (std::size_t t = 1; t < std::min(jobs, pending.size()); ++t) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
  }
  outcome.ran = progress.done;
  outcome.seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  experiment::ReportContext report;
  report.manifest = manifest;
  report.experimentText = ex.text;
  report.host = hostName();
  report.cpuInfo = cpuInfo();
  report.version = RBSO_VERSION;
  experiment::writeReports(dir, readRuns(dir, false), report);
  return outcome;
}

std::size_t mergeBenchFolders(const std::vector<std::string>& folders, const std::string& outDir) {
  if (folders.empty()) throw ConfigError({"bench merge", 0}, "folders", "no folders to merge");
  nlohmann::json manifest;
  std::vector<BenchRecord> runs;
  std::set<Key> seen;
  for (const std::string& folder : folders) {
    const nlohmann::json m = readManifest(folder);
    if (manifest.is_null()) {
      manifest = m;
    } else if (identity(m, false) != identity(manifest, false)) {
      throw ConfigError({(fs::path(folder) / "experiment.json").string(), 0}, "experiment",
                        "holds another experiment than " + folders.front());
    }
    for (BenchRecord& r : readRuns(folder, false)) {
      if (seen.insert({r.scenario, r.config, r.seed}).second) runs.push_back(std::move(r));
    }
  }
  manifest["shard"] = shardText(1, 1);
  const fs::path dir(outDir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError({outDir, 0}, "--out", "cannot create the output folder: " + ec.message());
  std::string lines;
  for (const BenchRecord& r : runs) {
    nlohmann::json j{
        {"scenario", r.scenario}, {"config", r.config}, {"seed", r.seed}, {"results", r.results}};
    lines += j.dump() + "\n";
  }
  writeFileAtomically((dir / "runs.jsonl").string(), lines);
  writeFileAtomically((dir / "experiment.json").string(), manifest.dump(2) + "\n");
  experiment::ReportContext report;
  report.manifest = manifest;
  report.host = hostName();
  report.cpuInfo = cpuInfo();
  report.version = RBSO_VERSION;
  experiment::writeReports(dir, runs, report);
  return runs.size();
}

}  // namespace rbso
