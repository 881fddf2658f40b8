#include "rbso/formats/experiment.hpp"
#include "rbso/formats/scenario.hpp"

#include "rbso/formats/file_io.hpp"
#include "yaml_util.hpp"

#include <filesystem>
#include <limits>
#include <set>

namespace rbso {
namespace {

using E = ConfigError;

bool plainName(const std::string& s) {
  if (s.empty() || s.find_first_not_of('.') == std::string::npos) return false;  // not "", ".", ".."
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

std::string nameValue(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) detail::raise<E>(file, node, key, "expected a name");
  const std::string s = node.Scalar();
  if (!plainName(s)) {
    detail::raise<E>(file, node, key, "'" + s + "' is not a plain name (letters, digits, _ - . ; no spaces)");
  }
  return s;
}

// The same seeds `rbso run --seed` takes: digits only, [0, 2^64 - 1].
std::uint64_t seedValue(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) detail::raise<E>(file, node, key, "expected an integer in [0, 2^64 - 1]");
  return parseSeedText(node.Scalar(), {file, detail::lineOf(node)}, key);
}

std::vector<std::uint64_t> parseSeeds(const YAML::Node& n, const std::string& file) {
  std::vector<std::uint64_t> seeds;
  if (n.IsMap()) {
    detail::checkKeys<E>(n, file, "seeds", {"from", "to"});
    if (!n["from"] || !n["to"]) detail::raise<E>(file, n, "seeds", "expected {from: A, to: B}");
    const std::uint64_t from = seedValue(n["from"], file, "seeds.from");
    const std::uint64_t to = seedValue(n["to"], file, "seeds.to");
    if (to < from) detail::raise<E>(file, n["to"], "seeds.to", "is smaller than seeds.from");
    if (to - from >= kMaxExperimentRuns) {
      detail::raise<E>(file, n["to"], "seeds.to",
                       "more than 100,000 seeds (an experiment has at most 100,000 runs)");
    }
    for (std::uint64_t s = from;; ++s) {  // not `s <= to`: ++s would wrap at 2^64 - 1
      seeds.push_back(s);
      if (s == to) break;
    }
  } else if (n.IsSequence()) {
    if (n.size() > static_cast<std::size_t>(kMaxExperimentRuns)) {
      detail::raise<E>(file, n, "seeds", "more than 100,000 seeds (an experiment has at most 100,000 runs)");
    }
    std::set<std::uint64_t> seen;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string key = "seeds[" + std::to_string(i) + "]";
      const std::uint64_t s = seedValue(n[i], file, key);
      if (!seen.insert(s).second)
        detail::raise<E>(file, n[i], key, "seed " + std::to_string(s) + " is listed twice");
      seeds.push_back(s);
    }
    std::sort(seeds.begin(), seeds.end());
  } else {
    detail::raise<E>(file, n, "seeds", "expected {from: A, to: B} or a list of seeds");
  }
  if (seeds.empty()) detail::raise<E>(file, n, "seeds", "no seeds");
  return seeds;
}

}  // namespace

Experiment parseExperiment(const std::string& yamlText, const std::string& file) {
  const YAML::Node root = detail::parseDocument<E>(yamlText, file);
  detail::checkKeys<E>(root, file, "", {"name", "scenarios", "seeds", "configs"});
  for (const char* key : {"name", "scenarios", "seeds", "configs"}) {
    if (!root[key])
      throw E(SourceLocation{file, 1}, key, "missing (an experiment needs name, scenarios, seeds, configs)");
  }
  Experiment ex;
  ex.file = file;
  ex.text = yamlText;
  ex.name = nameValue(root["name"], file, "name");

  const YAML::Node scenarios = root["scenarios"];
  if (!scenarios.IsSequence() || scenarios.size() == 0) {
    detail::raise<E>(file, scenarios, "scenarios", "expected a non-empty list of scenario or map files");
  }
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  std::set<std::string> labels;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string key = "scenarios[" + std::to_string(i) + "]";
    const YAML::Node s = scenarios[i];
    if (!s.IsScalar() || s.Scalar().empty()) detail::raise<E>(file, s, key, "expected a file name");
    std::filesystem::path p(s.Scalar());
    if (p.is_relative()) p = folder / p;
    ExperimentScenario sc{
        toValidUtf8(p.stem().string()), p.lexically_normal().string(), key, {file, detail::lineOf(s)}};
    if (!plainName(sc.label))
      detail::raise<E>(file, s, key, "the file name '" + sc.label + "' is not a plain name");
    if (!labels.insert(sc.label).second) {
      detail::raise<E>(file, s, key, "two scenarios are called '" + sc.label + "' (file names must differ)");
    }
    ex.scenarios.push_back(std::move(sc));
  }

  ex.seeds = parseSeeds(root["seeds"], file);

  const YAML::Node configs = root["configs"];
  if (!configs.IsSequence() || configs.size() == 0) {
    detail::raise<E>(file, configs, "configs", "expected a non-empty list of {name: ..., <section>: {...}}");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const std::string key = "configs[" + std::to_string(i) + "]";
    const YAML::Node c = configs[i];
    if (!c.IsMap()) detail::raise<E>(file, c, key, "expected a mapping {name: ..., <section>: {...}}");
    detail::checkKeys<E>(
        c, file, key,
        {"name", "swarm", "targets", "signal", "mission", "faults", "strategy", "planner", "allocation"});
    if (!c["name"]) detail::raise<E>(file, c, key + ".name", "missing");
    ExperimentConfig config;
    config.name = nameValue(c["name"], file, key + ".name");
    config.where = {file, detail::lineOf(c)};
    if (!names.insert(config.name).second) {
      detail::raise<E>(file, c["name"], key + ".name", "config '" + config.name + "' is defined twice");
    }
    for (const auto& kv : c) {
      const std::string section = kv.first.Scalar();
      if (section == "name") continue;
      if (section == "targets" && kv.second.IsSequence()) {
        config.overrides.push_back(
            {"targets.listed", detail::flowText(kv.second), {file, detail::lineOf(kv.second)}});
        continue;
      }
      detail::requireMap<E>(kv.second, file, key + "." + section);
      detail::flatten<E>(kv.second, file, section, config.overrides);
    }
    ex.configs.push_back(std::move(config));
  }
  const double runs = static_cast<double>(ex.scenarios.size()) * static_cast<double>(ex.configs.size()) *
                      static_cast<double>(ex.seeds.size());
  if (runs > static_cast<double>(kMaxExperimentRuns)) {
    detail::raise<E>(file, root["seeds"], "seeds",
                     std::to_string(ex.scenarios.size()) + " scenarios x " +
                         std::to_string(ex.configs.size()) + " configs x " + std::to_string(ex.seeds.size()) +
                         " seeds is more than 100,000 runs, the most an experiment has (split it into "
                         "several experiments)");
  }
  return ex;
}

Experiment loadExperiment(const std::string& path) {
  return parseExperiment(readTextFile(path, "experiment", false), path);
}

}  // namespace rbso
