#include "rbso/reports/run_output.hpp"

#include "rbso/core/format.hpp"

#include "rbso/formats/file_io.hpp"

#include "rbso/reports/json.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>

namespace rbso {
namespace {

using nlohmann::json;

// A YAML value text as JSON: numbers, booleans and flow lists of numbers keep their type.
json valueJson(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  // Integers exactly (a seed of 2^53 + 1 must not become a double), up to 2^64 - 1.
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && text.find_first_not_of("0123456789", text[0] == '-' ? 1 : 0) == std::string::npos &&
      text != "-") {
    long long i = 0;
    if (const auto r = std::from_chars(first, last, i); r.ec == std::errc() && r.ptr == last) return i;
    unsigned long long u = 0;
    if (const auto r = std::from_chars(first, last, u); r.ec == std::errc() && r.ptr == last) return u;
  }
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec == std::errc() && end == text.data() + text.size() && std::isfinite(v)) {
    if (text.find_first_of(".eE") == std::string::npos && std::abs(v) < 9e15)
      return static_cast<long long>(v);
    return v;
  }
  if (!text.empty() && text.front() == '[') {
    json parsed = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!parsed.is_discarded()) return parsed;
  }
  return toValidUtf8(text);  // a file path from the command line need not be UTF-8
}

json nested(const Settings& settings) {
  json out = json::object();
  for (const auto& [key, value] : settings) {
    json* node = &out;
    std::size_t begin = 0;
    for (std::size_t dot; (dot = key.find('.', begin)) != std::string::npos; begin = dot + 1) {
      node = &(*node)[key.substr(begin, dot - begin)];
    }
    (*node)[key.substr(begin)] = valueJson(value);
  }
  return out;
}

json optionalStep(const std::optional<int>& step) { return step ? json(*step) : json(nullptr); }

void appendNumber(std::string& out, double v) { out += shortestText(v); }

}  // namespace

std::string resultsJson(const Scenario& scenario, const RunRecord& record, const RunInfo& info) {
  const int total = static_cast<int>(record.targets.size());
  json j;
  j["rbso_version"] = info.version;
  j["seed"] = scenario.seed;
  j["config"] = nested(info.config);
  j["world"] = {{"name", scenario.world.name},
                {"bounds", scenario.world.bounds},
                {"obstacles", json(scenario.world.obstacles)},
                {"targets", json(record.targets)},
                {"robot_starts", json(record.robotStarts)}};
  j["robot_radius"] = scenario.swarm.radius;
  j["targets_total"] = total;
  j["targets_found"] = record.targetsFound();
  j["steps"] = record.steps;
  j["simulated_time_s"] = record.steps * scenario.mission.dt;
  j["steps_to_first"] = optionalStep(record.stepOfCapture(1));
  j["steps_to_half"] = optionalStep(record.stepOfCapture((total + 1) / 2));
  j["steps_to_all"] = optionalStep(total > 0 ? record.stepOfCapture(total) : std::optional<int>(0));
  j["iterations"] = record.iterations;
  j["path_length_total"] = record.pathLengthTotal;
  j["collisions"] = {{"robot_robot", record.robotRobotCollisions},
                     {"robot_obstacle", record.robotObstacleCollisions}};
  j["planning"] = {{"queries", record.planningQueries},
                   {"failures", record.planningFailures},
                   {"time_s", record.planningTime}};
  json queries = json::array(), rounds = json::array(), bounds = json::array();
  double assignmentTime = 0.0, boundTime = 0.0;
  for (const AllocationStats& a : record.allocations) {
    queries.push_back(a.queries);
    rounds.push_back(a.rounds);
    bounds.push_back(a.bounds);
    assignmentTime += a.assignmentTime;
    boundTime += a.boundTime;
  }
  j["allocation"] = {{"assignment_time_s", assignmentTime},
                     {"bound_time_s", boundTime},
                     {"queries_per_iteration", queries},
                     {"rounds_per_iteration", rounds},
                     {"bounds_per_iteration", bounds}};
  j["stuck_events"] = record.stuckEvents;
  j["wall_time_s"] = info.wallTime;
  json captures = json::array();
  for (const CaptureEvent& c : record.captures) {
    captures.push_back(
        {{"step", c.step}, {"target", c.target}, {"robot", c.robot}, {"position", c.position}});
  }
  j["captures"] = captures;
  if (scenario.faults.given) {
    json failures = json::array();
    for (const FailureEvent& f : record.failures) {
      failures.push_back({{"step", f.step},
                          {"robot", f.robot},
                          {"position", f.position},
                          {"cause", f.scheduled ? "scheduled" : "random"}});
    }
    j["failures"] = failures;
  }
  return j.dump(2) + "\n";
}

std::string trajectoryCsvHeader() { return "step,robot,x,y\n"; }

void appendTrajectoryCsvRows(std::string& out, int step, const std::vector<Vec2>& positions) {
  for (std::size_t r = 0; r < positions.size(); ++r) {
    out += std::to_string(step);
    out += ',';
    out += std::to_string(r);
    out += ',';
    appendNumber(out, positions[r].x());
    out += ',';
    appendNumber(out, positions[r].y());
    out += '\n';
  }
}

std::string trajectoryCsv(const RunRecord& record, int robots) {
  std::string out = trajectoryCsvHeader();
  out.reserve(record.trajectory.size() * 40 + 16);
  const std::size_t n = static_cast<std::size_t>(robots);
  std::vector<Vec2> step;
  for (std::size_t k = 0; k + n <= record.trajectory.size(); k += n) {
    step.assign(record.trajectory.begin() + static_cast<std::ptrdiff_t>(k),
                record.trajectory.begin() + static_cast<std::ptrdiff_t>(k + n));
    appendTrajectoryCsvRows(out, static_cast<int>(k / n), step);
  }
  return out;
}

void writeRunFiles(const std::string& dir, const Scenario& scenario, const RunRecord& record,
                   const RunInfo& info, bool writeTrajectory) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output folder: " + ec.message());
  const std::filesystem::path base(dir);
  if (writeTrajectory && !record.trajectory.empty()) {
    writeFileAtomically((base / "trajectory.csv").string(), trajectoryCsv(record, scenario.swarm.robots));
  }
  writeFileAtomically((base / "results.json").string(), resultsJson(scenario, record, info));
}

}  // namespace rbso
