#include "rbso/formats/scenario.hpp"

#include "map_io_detail.hpp"
#include "rbso/formats/file_io.hpp"
#include "rbso/formats/map_io.hpp"
#include "yaml_util.hpp"

#include <filesystem>
#include <sstream>
#include <tuple>

namespace rbso {
namespace {

using E = ConfigError;
namespace fs = std::filesystem;

const std::vector<std::string> kTopKeys = {"name",    "map",    "seed",     "swarm",   "targets",   "signal",
                                           "mission", "faults", "strategy", "planner", "allocation"};

// The typed sections' parameters, declared once: used to bind, to describe and to write back.
ParamSet swarmParams(SwarmConfig& s) {
  ParamSet p("swarm");
  p.add("robots", s.robots, Interval::closed(1, 100000), "number of robots N")
      .add("radius", s.radius, Interval{0.0, kMaxCoordinate, true, false}, "robot disc radius, units")
      .add("speed", s.speed, Interval{0.0, kMaxCoordinate, true, false}, "maximum speed, units/s")
      .add("start.random", s.start.random, "start uniformly in free space")
      .add("start.around", s.start.around, "deployment point [x, y] the robots start around")
      .add("start.spread", s.start.spread, Interval::positive(), "radius around the deployment point, units")
      .add("start.positions", s.start.positions, "listed start positions, one per robot");
  return p;
}

ParamSet targetParams(TargetsConfig& t) {
  ParamSet p("targets");
  p.add("random", t.random, Interval::closed(0, 100000), "number of targets placed in free space")
      .add("listed", t.listed, "listed target positions (used instead of random ones)");
  return p;
}

std::string combineName(SignalCombine c) { return c == SignalCombine::Max ? "max" : "sum"; }

ParamSet signalParams(SignalParams& s, std::string& combine) {
  ParamSet p("signal");
  p.add("a", s.a, Interval::positive(), "attenuation coefficient a (paper eq. 1)")
      .add("influence_radius", s.influenceRadius, Interval::positive(),
           "R: a target is silent beyond it, units")
      .add("capture_distance", s.captureDistance, Interval::positive(), "epsilon: capture distance, units")
      .add("combine", combine, {"max", "sum"}, "how several targets' signals combine");
  return p;
}

ParamSet missionParams(MissionConfig& m) {
  ParamSet p("mission");
  p.add("dt", m.dt, Interval::positive(), "time step, s")
      .add("max_steps", m.maxSteps, Interval::closed(1, 1e9), "T_g: the mission's step budget")
      .add("max_steps_per_iteration", m.maxStepsPerIteration, Interval::closed(1, 1e9),
           "m_s: steps per iteration at most");
  return p;
}

ParamSet faultParams(FaultsConfig& f) {
  ParamSet p("faults");
  p.add("failure_rate", f.failureRate, Interval::unit(),
        "probability that a live robot fails at a step, per robot per step, [0, 1]")
      .add("sensor_noise", f.sensorNoise, Interval{0.0, kMaxCoordinate, false, false},
           "standard deviation of the Gaussian noise added to every reading, >= 0");
  return p;
}

// `faults.failures`: a list of {robot: i, step: s}, as written in the file or in --set.
std::vector<ScheduledFailure> parseFailures(const ParamEntry& e, int robots, int maxSteps) {
  const std::string key = "faults.failures";
  YAML::Node list;
  try {
    list = YAML::Load(e.value);
  } catch (const YAML::Exception&) {
    throw ConfigError(e.where, key, "expected a list of {robot: i, step: s}, got '" + e.value + "'");
  }
  if (!list.IsSequence()) throw ConfigError(e.where, key, "expected a list of {robot: i, step: s}");
  std::vector<ScheduledFailure> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string at = key + "[" + std::to_string(k) + "]";
    const YAML::Node item = list[k];
    if (!item.IsMap() || item.size() != 2 || !item["robot"] || !item["step"]) {
      throw ConfigError(e.where, at, "expected {robot: i, step: s}");
    }
    auto integer = [&](const char* name, long long lo, long long hi) {
      const std::string text = item[name].IsScalar() ? item[name].Scalar() : "";
      char* end = nullptr;
      errno = 0;
      const long long v = std::strtoll(text.c_str(), &end, 10);
      if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || v < lo || v > hi) {
        throw ConfigError(e.where, at + "." + name,
                          "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                              "], got '" + text + "'");
      }
      return static_cast<int>(v);
    };
    ScheduledFailure f{integer("robot", 0, robots - 1), integer("step", 0, maxSteps)};
    for (const ScheduledFailure& earlier : out) {
      if (earlier.robot == f.robot)
        throw ConfigError(e.where, at + ".robot", "robot " + std::to_string(f.robot) + " is listed twice");
    }
    out.push_back(f);
  }
  return out;
}

// As JSON (also YAML flow), so that results.json's config holds a list, not a string.
std::string failuresText(const std::vector<ScheduledFailure>& failures) {
  std::string out = "[";
  for (const ScheduledFailure& f : failures) {
    if (out.size() > 1) out += ", ";
    out += "{\"robot\": " + std::to_string(f.robot) + ", \"step\": " + std::to_string(f.step) + "}";
  }
  return out + "]";
}

std::uint64_t parseSeed(const ParamEntry& e) { return parseSeedText(e.value, e.where, "seed"); }

// The component's entries: the file's, then the overrides (--set, a bench config). An override
// that names another component replaces the section: the file's keys were the old component's,
// and only the overrides' keys apply to the new one (whatever their order).
void bindComponent(ComponentConfig& c, const ParamEntries& fromFile, const ParamEntries& overrides,
                   const std::string& nameKey) {
  auto bind = [&](const ParamEntries& entries) {
    for (const ParamEntry& e : entries) {
      if (e.key == nameKey) {
        c.name = e.value;
        c.nameWhere = e.where;
        continue;
      }
      // A later entry for the same key (an override) replaces the earlier one.
      auto it =
          std::find_if(c.params.begin(), c.params.end(), [&](const ParamEntry& p) { return p.key == e.key; });
      if (it != c.params.end())
        *it = e;
      else
        c.params.push_back(e);
    }
  };
  bind(fromFile);
  const std::string fileName = c.name;
  std::string overrideName = fileName;
  for (const ParamEntry& e : overrides) {
    if (e.key == nameKey) overrideName = e.value;
  }
  if (overrideName != fileName) c.params.clear();
  bind(overrides);
}

}  // namespace

std::uint64_t parseSeedText(const std::string& text, const SourceLocation& where, const std::string& key) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(begin, &end, 10);
  if (text.empty() || text[0] < '0' || text[0] > '9' || end != begin + text.size() || errno == ERANGE) {
    throw ConfigError(where, key, "expected an integer in [0, 2^64 - 1], got '" + text + "'");
  }
  return v;
}

namespace {

// The scenario under `root`; `presetWorld` (a map file given instead of a scenario) replaces `map:`.
Scenario parseScenarioNode(const YAML::Node& root, const std::string& file,
                           const std::vector<ParamEntry>& overrides, const World* presetWorld) {
  detail::checkKeys<E>(root, file, "", kTopKeys);
  Scenario sc;
  sc.file = file;
  for (ComponentConfig* c : {&sc.strategy, &sc.planner, &sc.allocation}) c->nameWhere = {file, 0};

  // Map: a file relative to the scenario's folder, or embedded.
  bool mapListsTargets = false;
  if (const YAML::Node m = root["map"]) {
    if (m.IsScalar()) {
      sc.mapFile = m.Scalar();
      const fs::path mapPath = fs::path(file).parent_path() / sc.mapFile;
      try {
        sc.world = loadMap(mapPath.string());
      } catch (const MapFormatError& ex) {
        if (ex.where().line != 0) throw;  // an error inside the map file names that file
        throw ConfigError({file, detail::lineOf(m)}, "map", mapPath.string() + ": " + ex.what_only());
      }
    } else if (m.IsMap()) {
      sc.world = detail::parseMapNode(m, file, "map", toValidUtf8(fs::path(file).stem().string()));
    } else {
      detail::raise<E>(file, m, "map", "expected a map file name or an embedded map");
    }
    mapListsTargets = !sc.world.targets.empty();
  }
  if (presetWorld) {
    sc.world = *presetWorld;
    sc.mapFile = file;
    mapListsTargets = !sc.world.targets.empty();
  }

  // Everything else as entries, so file values and --set overrides go through one binder.
  ParamEntries entries;
  for (const char* section : {"swarm", "signal", "mission", "faults", "strategy", "planner", "allocation"}) {
    if (const YAML::Node n = root[section]) {
      detail::requireMap<E>(n, file, section);
      detail::flatten<E>(n, file, section, entries);
    }
  }
  if (const YAML::Node n = root["targets"]) {
    if (n.IsSequence())
      entries.push_back({"targets.listed", detail::flowText(n), {file, detail::lineOf(n)}});
    else if (n.IsMap())
      detail::flatten<E>(n, file, "targets", entries);
    else
      detail::raise<E>(file, n, "targets", "expected {random: N} or a list of points");
  }
  if (const YAML::Node n = root["seed"]) {
    if (!n.IsScalar()) detail::raise<E>(file, n, "seed", "expected an integer in [0, 2^64 - 1]");
    entries.push_back({"seed", n.Scalar(), {file, detail::lineOf(n)}});
  }
  if (const YAML::Node n = root["name"]) {
    if (!n.IsScalar()) detail::raise<E>(file, n, "name", "expected a string");
  }
  const std::size_t fromFile = entries.size();  // entries[fromFile..] are the overrides
  for (const ParamEntry& o : overrides) {
    const std::string section = o.key.substr(0, o.key.find('.'));
    if (section == "map" || section == "name" ||
        std::find(kTopKeys.begin(), kTopKeys.end(), section) == kTopKeys.end()) {
      throw ConfigError(o.where, o.key,
                        "cannot be set (settable: seed, swarm.*, targets.*, signal.*, "
                        "mission.*, faults.*, strategy.*, planner.*, allocation.*)");
    }
    if (o.key == section && section != "seed") {  // a section given a value: it would be ignored
      throw ConfigError(o.where, o.key,
                        "is a section, not a key: set one of its keys, e.g. " +
                            std::string(section == "targets"      ? "targets.random=20"
                                        : section == "allocation" ? "allocation.solver=greedy"
                                        : section == "faults"     ? "faults.failure_rate=0.001"
                                        : section == "swarm" || section == "signal" || section == "mission"
                                            ? section + ".<key>=<value>"
                                            : section + ".name=<name>"));
    }
    entries.push_back(o);
  }

  std::string combine = combineName(sc.signal.combine);
  swarmParams(sc.swarm).bind(entriesUnder(entries, "swarm"));
  if (mapListsTargets) sc.targets.listed = sc.world.targets;
  const bool randomTargetsSet = std::any_of(entries.begin(), entries.end(),
                                            [](const ParamEntry& e) { return e.key == "targets.random"; });
  if (randomTargetsSet) sc.targets.listed.clear();  // an explicit count replaces the map's targets
  targetParams(sc.targets).bind(entriesUnder(entries, "targets"));
  signalParams(sc.signal, combine).bind(entriesUnder(entries, "signal"));
  sc.signal.combine = combine == "max" ? SignalCombine::Max : SignalCombine::Sum;
  missionParams(sc.mission).bind(entriesUnder(entries, "mission"));
  ParamEntries faultEntries;
  for (const ParamEntry& e : entriesUnder(entries, "faults")) {
    if (e.key == "failures")
      sc.faults.failures =
          parseFailures({"faults.failures", e.value, e.where}, sc.swarm.robots, sc.mission.maxSteps);
    else if (e.key == "failure_rate" || e.key == "sensor_noise")
      faultEntries.push_back(e);
    else
      throw ConfigError(e.where, "faults." + e.key,
                        "unknown key (known: failures, failure_rate, sensor_noise)");
  }
  faultParams(sc.faults).bind(faultEntries);
  sc.faults.given = std::any_of(entries.begin(), entries.end(),
                                [](const ParamEntry& e) { return e.key.rfind("faults.", 0) == 0; });
  const ParamEntries fileEntries(entries.begin(), entries.begin() + static_cast<std::ptrdiff_t>(fromFile));
  const ParamEntries overrideEntries(entries.begin() + static_cast<std::ptrdiff_t>(fromFile), entries.end());
  for (auto [config, section, nameKey] :
       {std::tuple{&sc.strategy, "strategy", "name"}, {&sc.planner, "planner", "name"}}) {
    bindComponent(*config, entriesUnder(fileEntries, section), entriesUnder(overrideEntries, section),
                  nameKey);
  }
  // The allocation's keys (cost, evaluation, ...) are not the solver's own: a solver override keeps them.
  bindComponent(sc.allocation, entriesUnder(entries, "allocation"), {}, "solver");
  for (const ParamEntry& e : entries) {
    if (e.key == "seed") sc.seed = parseSeed(e);
    sc.sources[e.key] = e.where;
  }

  // Cross-key checks, located at the entry that set the later key.
  auto locate = [&](const std::string& key) {
    SourceLocation where{file, 0};
    for (const ParamEntry& e : entries) {
      if (e.key == key) where = e.where;
    }
    return where;
  };
  if (sc.signal.captureDistance > sc.signal.influenceRadius) {
    throw ConfigError(locate("signal.capture_distance"), "signal.capture_distance",
                      "must not exceed signal.influence_radius");
  }
  sc.swarm.start.aroundSet = std::any_of(entries.begin(), entries.end(),
                                         [](const ParamEntry& e) { return e.key == "swarm.start.around"; });
  if (!sc.swarm.start.positions.empty() &&
      static_cast<int>(sc.swarm.start.positions.size()) != sc.swarm.robots) {
    throw ConfigError(locate("swarm.start.positions"), "swarm.start.positions",
                      "lists " + std::to_string(sc.swarm.start.positions.size()) + " positions for " +
                          std::to_string(sc.swarm.robots) + " robots");
  }
  auto checkPoints = [&](const std::vector<Vec2>& pts, const std::string& key) {
    const SourceLocation where = locate(key);
    const YAML::Node none;
    detail::checkPlacement(sc.world, pts, none, where.file, key, false);
  };
  try {
    checkPoints(sc.targets.listed, "targets.listed");
    checkPoints(sc.swarm.start.positions, "swarm.start.positions");
    if (sc.swarm.start.aroundSet) checkPoints({sc.swarm.start.around}, "swarm.start.around");
  } catch (const ConfigError& ex) {
    // checkPlacement has no node to take a line from here: use the entry's own line.
    const std::string base = ex.key().substr(0, ex.key().find('['));
    throw ConfigError(locate(base), ex.key(), ex.what_only());
  }
  return sc;
}

}  // namespace

Scenario parseScenario(const std::string& yamlText, const std::string& file,
                       const std::vector<ParamEntry>& overrides) {
  return parseScenarioNode(detail::parseDocument<E>(yamlText, file), file, overrides, nullptr);
}

Scenario loadScenario(const std::string& path, const std::vector<ParamEntry>& overrides) {
  return parseScenario(readTextFile(path, "scenario", false), path, overrides);
}

Scenario loadScenarioOrMap(const std::string& path, const std::vector<ParamEntry>& overrides) {
  if (looksLikeScenario(path)) return loadScenario(path, overrides);
  const World world = loadMap(path);  // names the map file in its errors
  return parseScenarioNode(YAML::Node(YAML::NodeType::Map), path, overrides, &world);
}

std::vector<std::pair<std::string, std::string>> resolvedSettings(const Scenario& scenario) {
  Scenario s = scenario;  // ParamSets bind by reference; describe a copy
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("seed", std::to_string(s.seed));
  std::string combine = combineName(s.signal.combine);
  for (const ParamSet& p : {swarmParams(s.swarm), targetParams(s.targets), signalParams(s.signal, combine),
                            missionParams(s.mission)}) {
    for (const ParamInfo& info : p.describe()) out.emplace_back(p.section() + "." + info.key, info.value);
  }
  if (s.faults.given) {
    out.emplace_back("faults.failures", failuresText(s.faults.failures));
    for (const ParamInfo& info : faultParams(s.faults).describe())
      out.emplace_back("faults." + info.key, info.value);
  }
  auto component = [&](const std::string& section, const std::string& nameKey, const ComponentConfig& c) {
    out.emplace_back(section + "." + nameKey, c.name);
    for (const ParamEntry& e : c.params) out.emplace_back(section + "." + e.key, e.value);
  };
  component("strategy", "name", s.strategy);
  component("planner", "name", s.planner);
  component("allocation", "solver", s.allocation);
  return out;
}

std::string scenarioToYaml(const Scenario& scenario) {
  YAML::Node root;
  root["map"] = YAML::Load(mapToYaml(scenario.world));
  for (const auto& [key, value] : resolvedSettings(scenario)) {
    // Listed starts/targets that are empty are the default; write nothing for them.
    if (value == "[]") continue;
    if (key == "swarm.start.around" && !scenario.swarm.start.aroundSet) continue;
    YAML::Node node = root;
    std::size_t begin = 0;
    std::vector<std::string> parts;
    for (std::size_t dot; (dot = key.find('.', begin)) != std::string::npos; begin = dot + 1) {
      parts.push_back(key.substr(begin, dot - begin));
    }
    parts.push_back(key.substr(begin));
    YAML::Node cursor = root;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) cursor.reset(cursor[parts[i]]);
    cursor[parts.back()] = YAML::Load(value);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

bool looksLikeScenario(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;  // the map reader reports what is wrong
  if (fs::file_size(path, ec) > detail::kMaxYamlBytes || ec) return false;  // the reader refuses it
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) return false;
    for (const char* key :
         {"map", "swarm", "mission", "seed", "signal", "strategy", "planner", "allocation"}) {
      if (root[key]) return true;
    }
  } catch (const std::exception&) {  // not YAML, unreadable: not a scenario; the map reader explains
  }
  return false;
}

}  // namespace rbso
