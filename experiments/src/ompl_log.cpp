#include "ompl_log.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rbso::experiment {
namespace {

using nlohmann::json;

// Values of the status enum are the indices of its descriptions.
constexpr const char* kStatusEnum = "status|found all|found some|found none";
constexpr int kFoundAll = 0;
constexpr int kFoundSome = 1;
constexpr int kFoundNone = 2;

// A run or progress value: the parser reads "nan" and "inf" as NULL but not "-inf", so any
// non-finite value is written empty (missing).
std::string finite(double v) { return std::isfinite(v) ? shortestText(v) : std::string(); }

// The parser keeps the last whitespace-separated word of these lines.
std::string oneWord(std::string s) {
  if (s.empty()) return "unknown";
  for (char& c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

// A setting value on one line: the parser counts common properties by lines.
std::string oneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

// The block is read line by line up to a line starting with "|>>>", so the text must end its line.
std::string block(const std::string& text) {
  std::string out = "<<<|\n" + text;
  if (!text.empty() && text.back() != '\n') out += '\n';
  return out + "|>>>\n";
}

// The node at a path of keys, or null when a key is missing.
const json& at(const json& results, std::initializer_list<const char*> path) {
  static const json kNull;
  const json* node = &results;
  for (const char* key : path) {
    if (!node->is_object()) return kNull;
    const auto it = node->find(key);
    if (it == node->end()) return kNull;
    node = &*it;
  }
  return *node;
}

std::string real(const json& v) { return v.is_number() ? finite(v.get<double>()) : std::string(); }
std::string integer(const json& v) {
  return v.is_number() ? std::to_string(v.get<std::int64_t>()) : std::string();
}

// -1 when the results do not say how many targets were found.
int status(const json& r) {
  const json& found = at(r, {"targets_found"});
  const json& total = at(r, {"targets_total"});
  if (!found.is_number() || !total.is_number()) return -1;
  if (found.get<std::int64_t>() >= total.get<std::int64_t>()) return kFoundAll;
  return found.get<std::int64_t>() > 0 ? kFoundSome : kFoundNone;
}

struct RunProperty {
  const char* nameAndType;
  std::string (*value)(const RunRecord&);
};

const RunProperty kRunProperties[] = {
    {"time REAL", [](const RunRecord& run) { return real(at(run.results, {"wall_time_s"})); }},
    {"status ENUM",
     [](const RunRecord& run) {
       const int s = status(run.results);
       return s < 0 ? std::string() : std::to_string(s);
     }},
    {"solved BOOLEAN",
     [](const RunRecord& run) {
       const int s = status(run.results);
       return s < 0 ? std::string() : std::string(s == kFoundAll ? "1" : "0");
     }},
    {"seed INTEGER", [](const RunRecord& run) { return std::to_string(run.seed); }},
    {"targets found INTEGER",
     [](const RunRecord& run) { return integer(at(run.results, {"targets_found"})); }},
    {"targets total INTEGER",
     [](const RunRecord& run) { return integer(at(run.results, {"targets_total"})); }},
    {"steps to first INTEGER",
     [](const RunRecord& run) { return integer(at(run.results, {"steps_to_first"})); }},
    {"steps to half INTEGER",
     [](const RunRecord& run) { return integer(at(run.results, {"steps_to_half"})); }},
    {"steps to all INTEGER", [](const RunRecord& run) { return integer(at(run.results, {"steps_to_all"})); }},
    {"steps INTEGER", [](const RunRecord& run) { return integer(at(run.results, {"steps"})); }},
    {"simulated time REAL", [](const RunRecord& run) { return real(at(run.results, {"simulated_time_s"})); }},
    {"total path length REAL",
     [](const RunRecord& run) { return real(at(run.results, {"path_length_total"})); }},
    {"planning time REAL",
     [](const RunRecord& run) {
       return real(at(run.results, {"planning", "time_s"}));
     }},
    {"planning queries INTEGER",
     [](const RunRecord& run) {
       return integer(at(run.results, {"planning", "queries"}));
     }},
    {"planning failures INTEGER",
     [](const RunRecord& run) {
       return integer(at(run.results, {"planning", "failures"}));
     }},
    {"collisions INTEGER",
     [](const RunRecord& run) {
       const json& obstacle = at(run.results, {"collisions", "robot_obstacle"});
       const json& robot = at(run.results, {"collisions", "robot_robot"});
       if (!obstacle.is_number() || !robot.is_number()) return std::string();
       return std::to_string(obstacle.get<std::int64_t>() + robot.get<std::int64_t>());
     }},
    {"stuck events INTEGER", [](const RunRecord& run) { return integer(at(run.results, {"stuck_events"})); }},
    {"iterations INTEGER", [](const RunRecord& run) { return integer(at(run.results, {"iterations"})); }},
};

// "t,found,;" per sample (see kOmplProgressSamples for the sampling rule).
std::string progressLine(const RunRecord& run) {
  const json& mission = run.results.at("config").at("mission");
  const double dt = mission.at("dt").get<double>();
  const double maxSteps = mission.at("max_steps").get<double>();
  const double end = run.results.at("simulated_time_s").get<double>();
  const double period = maxSteps * dt / kOmplProgressSamples;
  const std::vector<double> captures = captureTimes(run);
  std::string line;
  const auto sample = [&](double t) {
    line += finite(t) + ',' + std::to_string(targetsFoundBy(captures, t)) + ",;";
  };
  // (k max_steps) dt / samples rather than k period, so round times like 12 s come out exact. A grid
  // time within period / 1000 of the end is left to the end sample: the parser drops a second sample
  // of a run at the same time.
  if (period > 0) {
    for (int k = 0;; ++k) {
      const double t = static_cast<double>(k) * maxSteps * dt / kOmplProgressSamples;
      if (!(t < end - period / 1000)) break;
      sample(t);
    }
  }
  sample(end);
  return line;
}

}  // namespace

std::string omplBenchmarkLog(const OmplLogContext& context, const std::vector<ConfigInfo>& configs,
                             const std::vector<RunRecord>& runs) {
  std::map<std::string, std::size_t> configIndex;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (!configIndex.emplace(configs[i].name, i).second) {
      throw std::invalid_argument("OMPL benchmark log: config '" + configs[i].name + "' given twice");
    }
  }
  std::vector<std::vector<const RunRecord*>> runsOf(configs.size());
  for (const RunRecord& run : runs) {
    if (run.scenario != runs.front().scenario) {
      throw std::invalid_argument("OMPL benchmark log: runs of scenarios '" + runs.front().scenario +
                                  "' and '" + run.scenario + "' in one log");
    }
    const auto it = configIndex.find(run.config);
    if (it == configIndex.end()) {
      throw std::invalid_argument("OMPL benchmark log: run of unknown config '" + run.config +
                                  "' (scenario '" + run.scenario + "', seed " + std::to_string(run.seed) +
                                  ")");
    }
    runsOf[it->second].push_back(&run);
  }
  std::size_t runsPerPlanner = 0;
  const RunRecord* first = nullptr;
  for (auto& list : runsOf) {
    std::stable_sort(list.begin(), list.end(),
                     [](const RunRecord* a, const RunRecord* b) { return a->seed < b->seed; });
    runsPerPlanner = std::max(runsPerPlanner, list.size());
    if (!first && !list.empty()) first = list.front();
  }
  // Experiment property values must not be empty: the parser splits the line on " = ".
  const auto firstInteger = [&](std::initializer_list<const char*> path) {
    const std::string v = first ? integer(at(first->results, path)) : std::string();
    return v.empty() ? std::string("0") : v;
  };

  std::string out;
  out += "rbso version " + oneWord(context.rbsoVersion) + '\n';
  out += "Experiment " + oneWord(context.experimentName) + '\n';
  out += "2 experiment properties\n";
  out += "num_robots INTEGER = " + firstInteger({"config", "swarm", "robots"}) + '\n';
  out += "num_targets INTEGER = " + firstInteger({"targets_total"}) + '\n';
  out += "Running on " + oneWord(context.host) + '\n';
  out += "Starting at " + context.startedAt + '\n';
  out += block(context.setupText);
  out += block(context.cpuInfo);
  out += std::to_string(context.randomSeed) + " is the random seed\n";
  out += shortestText(context.maxSecondsPerRun) + " seconds per run\n";
  out += shortestText(context.maxMemoryMb) + " MB per run\n";
  out += std::to_string(runsPerPlanner) + " runs per planner\n";
  out += shortestText(context.secondsSpent) + " seconds spent to collect the data\n";
  out += "1 enum types\n";
  out += std::string(kStatusEnum) + '\n';
  out += std::to_string(configs.size()) + " planners\n";
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const ConfigInfo& config = configs[i];
    out += "rbso_" + config.name + '\n';
    out += std::to_string(config.settings.size() + 1) + " common properties\n";
    out += "config = " + config.name + '\n';
    for (const auto& [key, value] : config.settings) out += key + " = " + oneLine(value) + '\n';
    out += std::to_string(std::size(kRunProperties)) + " properties for each run\n";
    for (const RunProperty& p : kRunProperties) out += std::string(p.nameAndType) + '\n';
    out += std::to_string(runsOf[i].size()) + " runs\n";
    for (const RunRecord* run : runsOf[i]) {
      for (const RunProperty& p : kRunProperties) out += p.value(*run) + "; ";
      out += '\n';
    }
    out += "2 progress properties for each run\ntime REAL\ntargets found INTEGER\n";
    out += std::to_string(runsOf[i].size()) + " runs\n";
    for (const RunRecord* run : runsOf[i]) out += progressLine(*run) + '\n';
    out += ".\n";
  }
  return out;
}

}  // namespace rbso::experiment
