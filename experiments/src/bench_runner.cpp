#include "rbso/experiments/bench.hpp"

#include "bench_data.hpp"
#include "bench_report.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/parallel.hpp"
#include "rbso/engine/placement.hpp"
#include "rbso/formats/file_io.hpp"
#include "rbso/reports/run_output.hpp"
#include "rbso/formats/scenario.hpp"
#include "rbso/setup/mission_setup.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>
#include <tuple>

namespace rbso {
namespace {

namespace fs = std::filesystem;
using BenchRecord = experiment::RunRecord;  // not rbso::RunRecord, a mission's record
using Clock = std::chrono::steady_clock;
using Key = std::tuple<std::string, std::string, std::uint64_t>;  // scenario label, config, seed
constexpr int kMaxJobs = 1024;

struct PlannedRun {
  std::size_t scenario = 0;
  std::size_t config = 0;
  std::uint64_t seed = 0;
};

// FNV-1a, 64 bit: a hash that is the same in every build and on every machine (std::hash is not
// promised to be), to recognise a scenario's content in experiment.json.
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 14695981039346656037ull) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string shardText(int index, int count) { return std::to_string(index) + "/" + std::to_string(count); }

// `fingerprints`: per "scenario/config", a hash of the resolved scenario (map included) and
// component settings, so a folder is not resumed after a scenario file or its map changed.
nlohmann::json manifestOf(const Experiment& ex, int shardIndex, int shardCount,
                          const std::map<std::string, std::string>& fingerprints) {
  nlohmann::json m;
  m["fingerprints"] = fingerprints;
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
  if (!fs::exists(file))
    throw ConfigError({file.string(), 0}, "experiment", "not a bench folder (no experiment.json)");
  std::string why;
  const std::string text = readRegularFile(file.string(), kMaxTextFileBytes, why);
  if (!why.empty()) throw ConfigError({file.string(), 0}, "experiment", why);
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError({file.string(), 0}, "experiment", std::string("not valid JSON: ") + e.what());
  }
  const bool shaped = m.is_object() && m.contains("name") && m.contains("seeds") && m.contains("shard") &&
                      m.contains("fingerprints") && m["scenarios"].is_array() && m["configs"].is_array();
  if (!shaped) throw ConfigError({file.string(), 0}, "experiment", "not an rbso bench experiment.json");
  return m;
}

// What a record lacks of what the reports read ("" when complete).
std::string missingIn(const nlohmann::json& j) {
  if (!j.is_object()) return "a JSON object";
  if (!j.contains("scenario") || !j["scenario"].is_string()) return "scenario";
  if (!j.contains("config") || !j["config"].is_string()) return "config";
  if (!j.contains("seed") || !j["seed"].is_number_unsigned()) return "seed";
  if (j.contains("error") && !j.contains("results")) {  // a failed run
    return j["error"].is_string() && !j["error"].get<std::string>().empty() ? "" : "error (a message)";
  }
  if (!j.contains("results") || !j["results"].is_object()) return "results";
  const nlohmann::json& r = j["results"];
  const std::vector<std::vector<const char*>> numbers = {{"steps"},
                                                         {"targets_found"},
                                                         {"targets_total"},
                                                         {"path_length_total"},
                                                         {"wall_time_s"},
                                                         {"simulated_time_s"},
                                                         {"planning", "time_s"},
                                                         {"collisions", "robot_robot"},
                                                         {"collisions", "robot_obstacle"},
                                                         {"config", "mission", "max_steps"},
                                                         {"config", "mission", "dt"}};
  for (const auto& path : numbers) {
    const nlohmann::json* node = &r;
    std::string name = "results";
    for (const char* key : path) {
      name += std::string(".") + key;
      if (!node->is_object() || !node->contains(key)) return name;
      node = &(*node)[key];
    }
    if (!node->is_number()) return name + " (a number)";
  }
  if (!r.contains("steps_to_all") || !(r["steps_to_all"].is_null() || r["steps_to_all"].is_number()))
    return "results.steps_to_all";
  if (!r.contains("captures") || !r["captures"].is_array()) return "results.captures";
  for (const auto& c : r["captures"]) {
    if (!c.is_object() || !c.contains("step") || !c["step"].is_number()) return "results.captures[].step";
  }
  return "";
}

// Adds `record` unless its run is there already: a finished record is kept over any later one, a
// failed record gives way to a later one (the run was tried again).
void addRecord(std::vector<BenchRecord>& runs, std::map<Key, std::size_t>& seen, BenchRecord record) {
  const Key key{record.scenario, record.config, record.seed};
  const auto earlier = seen.find(key);
  if (earlier == seen.end()) {
    seen.emplace(key, runs.size());
    runs.push_back(std::move(record));
  } else if (runs[earlier->second].failed()) {
    runs[earlier->second] = std::move(record);
  }
}

BenchRecord recordFromJson(const nlohmann::json& j) {
  BenchRecord r;
  r.scenario = j.at("scenario").get<std::string>();
  r.config = j.at("config").get<std::string>();
  r.seed = j.at("seed").get<std::uint64_t>();
  if (j.contains("error") && !j.contains("results"))
    r.error = j.at("error").get<std::string>();
  else
    r.results = j.at("results");
  return r;
}

// Reads DIR/runs.jsonl. Only a last line without its newline can be a run killed while it was
// written: with `repair` the file is cut back to the last whole line. Any whole line that is not a
// complete record of the experiment in `manifest` (its scenarios, configs and seeds) is damage,
// reported with its line number. A repeated run keeps its first finished record; a failed record
// gives way to a later one (a failed run is tried again when the experiment is run again).
std::vector<BenchRecord> readRuns(const fs::path& dir, bool repair, const nlohmann::json& manifest) {
  std::set<std::string> scenarios, configs;
  std::set<std::uint64_t> seeds;
  for (const auto& sc : manifest["scenarios"]) scenarios.insert(sc["label"].get<std::string>());
  for (const auto& c : manifest["configs"]) configs.insert(c["name"].get<std::string>());
  if (manifest.contains("seeds") && manifest["seeds"].is_array()) {
    for (const auto& sd : manifest["seeds"]) {
      if (sd.is_number_unsigned()) seeds.insert(sd.get<std::uint64_t>());
    }
  }
  auto listed = [](const std::set<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  const fs::path file = dir / "runs.jsonl";
  std::vector<BenchRecord> runs;
  if (!fs::exists(file)) return runs;
  std::string why;
  // Runs files grow with the experiment: the image limit, not the text one.
  const std::string text = readRegularFile(file.string(), kMaxImageFileBytes, why);
  if (!why.empty()) throw ConfigError({file.string(), 0}, "runs", why);
  std::map<Key, std::size_t> seen;  // index into runs
  std::size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // torn tail
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text.substr(pos, end - pos));
    } catch (const nlohmann::json::exception& e) {
      throw ConfigError({file.string(), line}, "runs",
                        std::string("not JSON (the file is damaged): ") + e.what());
    }
    const std::string missing = missingIn(j);
    if (!missing.empty()) {
      throw ConfigError({file.string(), line}, "runs", "not a complete run record (no " + missing + ")");
    }
    BenchRecord record = recordFromJson(j);
    if (!scenarios.count(record.scenario)) {
      throw ConfigError(
          {file.string(), line}, "runs",
          "scenario '" + record.scenario + "' is not in the experiment (" + listed(scenarios) + ")");
    }
    if (!configs.count(record.config)) {
      throw ConfigError({file.string(), line}, "runs",
                        "config '" + record.config + "' is not in the experiment (" + listed(configs) + ")");
    }
    if (!seeds.empty() && !seeds.count(record.seed)) {
      throw ConfigError({file.string(), line}, "runs",
                        "seed " + std::to_string(record.seed) + " is not among the experiment's seeds");
    }
    addRecord(runs, seen, std::move(record));
    pos = end + 1;
  }
  if (repair && pos < text.size()) {
    std::error_code ec;
    fs::resize_file(file, pos, ec);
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

  /// Writes the line and flushes it; on failure cuts the file back to its size before, so that no
  /// torn line stays in the middle of the file, and refuses every later append.
  void append(const std::string& line) {
    if (broken_) throw Error("cannot write " + path_ + ": an earlier write failed");
    const off_t before = ::lseek(fd_, 0, SEEK_END);
    std::size_t written = 0;
    while (written < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail("cannot write", before);
      written += static_cast<std::size_t>(n);
    }
    if (::fdatasync(fd_) != 0) fail("cannot flush", before);
  }

 private:
  [[noreturn]] void fail(const char* what, off_t before) {
    const std::string reason = std::strerror(errno);
    broken_ = true;
    if (before >= 0 && ::ftruncate(fd_, before) == 0) ::fdatasync(fd_);
    throw Error(std::string(what) + " " + path_ + ": " + reason);
  }

  std::string path_;
  int fd_ = -1;
  bool broken_ = false;
};

// An exclusive lock on DIR/.lock for the invocation's lifetime: two rbso bench processes writing one
// folder would run every run twice.

ParamEntries overridesFor(const ExperimentConfig& config, std::uint64_t seed) {
  ParamEntries entries = config.overrides;
  entries.push_back({"seed", std::to_string(seed), config.where});
  return entries;
}

// A line of runs.jsonl: the run's `results` (its results.json), or the `error` of a failed run.
std::string recordLine(const std::string& scenario, const std::string& config, std::uint64_t seed,
                       const char* what, nlohmann::json value) {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["config"] = config;
  j["seed"] = seed;
  j[what] = std::move(value);
  return j.dump() + "\n";
}

std::string runLine(const std::string& scenario, const std::string& config, std::uint64_t seed,
                    const std::string& resultsJsonText) {
  return recordLine(scenario, config, seed, "results", nlohmann::json::parse(resultsJsonText));
}

std::string failedRunLine(const std::string& scenario, const std::string& config, std::uint64_t seed,
                          const std::string& error) {
  return recordLine(scenario, config, seed, "error", toValidUtf8(error.empty() ? "unknown error" : error));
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
  if (options.jobs < 0 || options.jobs > kMaxJobs) {
    throw ConfigError({"-j", 0}, "-j",
                      "expected 0 <= N <= " + std::to_string(kMaxJobs) + " (0: one per core)");
  }
  registerBuiltins();
  // Every (scenario, config) is built and placed once (first seed) before anything runs: bad keys,
  // names and values, and swarms or targets that do not fit, fail now, not after some runs.
  std::map<std::string, std::string> fingerprints;
  for (const ExperimentScenario& sc : ex.scenarios) {
    std::error_code missing;
    if (!fs::is_regular_file(sc.path, missing))
      throw ConfigError(sc.where, sc.key, "no such file: " + sc.path);
    for (const ExperimentConfig& c : ex.configs) {
      MissionSetup check(loadScenarioOrMap(sc.path, overridesFor(c, ex.seeds.front())));
      (void)placeEntities(check.scenario());
      std::uint64_t h = fnv1a(scenarioToYaml(check.scenario()));
      for (const auto& [key, value] : check.resolvedConfig()) h = fnv1a(key + "=" + value + "\n", h);
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
      fingerprints[sc.label + "/" + c.name] = hex;
    }
  }

  const fs::path dir(options.outDir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError({options.outDir, 0}, "--out", "cannot create the output folder: " + ec.message());
  const FolderLock lock(dir.string(), "--out");
  const nlohmann::json manifest = manifestOf(ex, options.shardIndex, options.shardCount, fingerprints);
  if (fs::exists(dir / "experiment.json")) {
    if (identity(readManifest(dir), true) != identity(manifest, true)) {
      throw ConfigError({(dir / "experiment.json").string(), 0}, "--out",
                        "the folder holds another experiment, shard or scenario content; use a new --out");
    }
  } else {
    writeFileAtomically((dir / "experiment.json").string(), manifest.dump(2) + "\n");
  }

  std::set<Key> finished;
  for (const BenchRecord& r : readRuns(dir, true, manifest)) {
    if (!r.failed()) finished.insert({r.scenario, r.config, r.seed});
  }

  BenchOutcome outcome;
  std::vector<PlannedRun> pending;
  std::size_t index = 0;
  for (std::size_t s = 0; s < ex.scenarios.size(); ++s) {
    for (std::size_t c = 0; c < ex.configs.size(); ++c) {
      for (std::uint64_t seed : ex.seeds) {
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
    syncDirectory(dir.string());  // the new file's entry, before any run is counted
    std::atomic<bool> stop{false};
    std::exception_ptr failure;
    // One job per run on rbso's parallel loop: the jobs share the thread budget, so the planner
    // threads inside each job get an equal share of it (rbso/core/parallel.hpp).
    // A run that throws (its scenario, its components or its mission) is recorded as failed with
    // the error, and the others go on; only a failure to write runs.jsonl stops the experiment.
    auto work = [&](std::size_t i) {
      if (stop) return;
      const PlannedRun& run = pending[i];
      const ExperimentScenario& sc = ex.scenarios[run.scenario];
      const ExperimentConfig& config = ex.configs[run.config];
      std::string line;
      bool failed = false;
      try {
        const auto start = Clock::now();
        MissionSetup setup(loadScenarioOrMap(sc.path, overridesFor(config, run.seed)));
        MissionOptions mission;
        mission.recordTrajectory = false;
        const rbso::RunRecord record = setup.run(mission);
        const double wall = std::chrono::duration<double>(Clock::now() - start).count();
        line = runLine(
            sc.label, config.name, run.seed,
            resultsJson(setup.scenario(), record, RunInfo{RBSO_VERSION, wall, setup.resolvedConfig()}));
      } catch (const std::exception& e) {
        line = failedRunLine(sc.label, config.name, run.seed, e.what());
        failed = true;
      } catch (...) {
        line = failedRunLine(sc.label, config.name, run.seed, "unknown error");
        failed = true;
      }
      std::lock_guard<std::mutex> guard(mutex);
      if (stop) return;  // the runs file could not be written: write nothing more
      try {
        appender.append(line);
      } catch (...) {
        failure = std::current_exception();
        stop = true;
        return;
      }
      ++progress.done;
      if (failed) ++progress.failed;
      progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
      if (options.onProgress) options.onProgress(progress);
    };
    const std::size_t jobs = options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : threadBudget();
    {
      // -j asks for that many jobs even above the hardware threads (runs are often I/O- or
      // time-limit-bound); the planners inside then get one thread each.
      const std::size_t budget = threadBudget();
      setThreadBudget(std::max(budget, jobs));
      parallelFor(pending.size(), jobs, work);
      setThreadBudget(budget);
    }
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
  const std::vector<BenchRecord> runs = readRuns(dir, false, manifest);
  outcome.summary = experiment::writeReports(dir, runs, report);
  for (const BenchRecord& r : runs) {
    if (r.failed()) outcome.failures.push_back({r.scenario, r.config, r.seed, r.error});
  }
  return outcome;
}

std::size_t mergeBenchFolders(const std::vector<std::string>& folders, const std::string& outDir) {
  if (folders.empty()) throw ConfigError({"bench merge", 0}, "folders", "no folders to merge");
  nlohmann::json manifest;
  std::vector<BenchRecord> runs;
  std::map<Key, std::size_t> seen;
  for (const std::string& folder : folders) {
    const nlohmann::json m = readManifest(folder);
    if (manifest.is_null()) {
      manifest = m;
    } else if (identity(m, false) != identity(manifest, false)) {
      throw ConfigError({(fs::path(folder) / "experiment.json").string(), 0}, "experiment",
                        "holds another experiment than " + folders.front());
    }
    for (BenchRecord& r : readRuns(folder, false, m)) addRecord(runs, seen, std::move(r));
  }
  manifest["shard"] = shardText(1, 1);
  const fs::path dir(outDir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError({outDir, 0}, "--out", "cannot create the output folder: " + ec.message());
  const FolderLock lock(dir.string(), "--out");
  std::string lines;
  for (const BenchRecord& r : runs) {
    lines += r.failed() ? failedRunLine(r.scenario, r.config, r.seed, r.error)
                        : recordLine(r.scenario, r.config, r.seed, "results", r.results);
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
