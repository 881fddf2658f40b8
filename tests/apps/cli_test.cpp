// Runs the rbso executable as a user would and checks exit codes and messages.

#include "cli_helpers.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

using rbso::test::lineCount;
using rbso::test::runRbso;
using rbso::test::slurp;
using Outcome = rbso::test::CliOutcome;

fs::path scratch() { return rbso::test::processScratch(); }

// `rbso ARGS` is bad input: exit 2 and one line that contains `message`.
void expectRefused(const std::string& args, const std::string& message) {
  const Outcome o = runRbso(args);
  EXPECT_EQ(o.code, 2) << args;
  EXPECT_EQ(lineCount(o.err), 1) << o.err;
  EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
}

const fs::path kSource = RBSO_SOURCE_DIR;

// Every malformed file names its expected "<line>: <key>: <what>" in its first line
// ("# expect: ..."); the CLI must exit 2 with exactly one line "<file>:" + that, and write nothing.
int checkCorpus(const fs::path& folder, const std::string& verb) {
  int checked = 0;
  const fs::path out = scratch() / "corpus-out";
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string path = entry.path().string();
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    if (first.rfind(tag, 0) != 0) continue;  // the special files are checked below
    const std::string expected = first.substr(tag.size());
    fs::remove_all(out);
    const Outcome o = runRbso(verb + " '" + path + "' --out '" + out.string() + "'");
    EXPECT_EQ(o.code, 2) << path << "\n" << o.err;
    EXPECT_EQ(lineCount(o.err), 1) << path << "\n" << o.err;
    // "<line>: <key>: " must match exactly; the rest is a part of the message.
    const auto keyEnd = expected.find(": ", expected.find(": ") + 2) + 2;
    const std::string prefix = path + ":" + expected.substr(0, keyEnd);
    EXPECT_EQ(o.err.rfind(prefix, 0), 0u) << "expected: " << prefix << "\n   got: " << o.err;
    EXPECT_NE(o.err.find(expected.substr(keyEnd)), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out / "results.json")) << path;
    ++checked;
  }
  return checked;
}

TEST(CliBadInput, EveryMalformedMapExitsTwoWithItsMessage) {
  EXPECT_GE(checkCorpus(kSource / "tests/data/bad", "map render"), 20);
}

TEST(CliBadInput, EveryMalformedMapOrScenarioFailsRunToo) {
  EXPECT_GE(checkCorpus(kSource / "tests/data/bad", "run"), 20);
}

TEST(CliBadInput, EveryBadRunScenarioExitsTwoWithItsMessage) {
  EXPECT_GE(checkCorpus(kSource / "tests/data/bad-run", "run"), 15);
}

TEST(CliBadInput, BadSetOverridesExitTwo) {
  const std::string paper = (kSource / "maps/paper.yaml").string();
  for (const char* set :
       {"strategy.p_one=2", "swarm.speed=fast", "nosuch.key=1", "planner.name=nope", "p_one"}) {
    const Outcome o =
        runRbso("run '" + paper + "' --set " + set + " --out '" + (scratch() / "x").string() + "'");
    EXPECT_EQ(o.code, 2) << set;
    EXPECT_EQ(lineCount(o.err), 1) << o.err;
  }
}

// Seeds are integers in [0, 2^64 - 1], given as digits: no wrap-around, no silent default, and
// results.json keeps them exact (2^53 + 1 used to become a double).
TEST(CliBadInput, SeedsAreExactIntegersAndEmptyNamesAreRefused) {
  const std::string paper = (kSource / "maps/paper.yaml").string();
  const std::string out = (scratch() / "seed").string();
  for (const char* bad : {"--seed -1", "--seed ''", "--seed 1x", "--seed 18446744073709551616",
                          "--planner ''", "--set planner=rrtstar"}) {
    const Outcome o = runRbso("run '" + paper + "' " + bad + " --out '" + out + "'");
    EXPECT_EQ(o.code, 2) << bad;
    EXPECT_EQ(lineCount(o.err), 1) << o.err;
  }
  const Outcome plan = runRbso("plan --map '" + paper + "' --start 50,50 --goal 900,900 --seed -1");
  EXPECT_EQ(plan.code, 2) << plan.err;
  const Outcome o =
      runRbso("run '" + paper +
              "' --seed 9007199254740993 --set mission.max_steps=10 --no-trajectory --out '" + out + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json results = nlohmann::json::parse(slurp(fs::path(out) / "results.json"));
  for (const nlohmann::json& seed : {results["seed"], results["config"]["seed"]}) {
    ASSERT_TRUE(seed.is_number_integer()) << seed;
    EXPECT_EQ(seed.get<std::uint64_t>(), 9007199254740993ULL);
  }
}

// Only regular files are read, and only up to a size limit: a FIFO used to block forever and
// /dev/zero to be read without end (as a map, a scenario or a ROS image).
TEST(CliBadInput, FifosDevicesAndHugeFilesAreRefusedBeforeReading) {
  const fs::path dir = rbso::test::scratchDir("special-files");
  const fs::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path huge = dir / "huge.yaml";
  { std::ofstream(huge) << "bounds: {min: [0, 0], max: [10, 10]}\n"; }
  fs::resize_file(huge, std::uintmax_t{300} << 20);  // sparse: takes no disk
  auto rosYaml = [&](const std::string& name, const std::string& image) {
    const fs::path p = dir / name;
    std::ofstream(p) << "image: " << image << "\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                     << "occupied_thresh: 0.65\nfree_thresh: 0.2\n";
    return p;
  };
  const std::vector<std::pair<std::string, std::string>> cases{
      {"map validate '" + fifo.string() + "'", "is a FIFO, not a regular file"},
      {"run '" + fifo.string() + "' --out '" + (dir / "o").string() + "'", "is a FIFO, not a regular file"},
      {"map validate /dev/zero", "is a device, not a regular file"},
      {"map validate '" + rosYaml("zero.yaml", "/dev/zero").string() + "'",
       "is a device, not a regular file"},
      {"map validate '" + rosYaml("fifo-image.yaml", fifo.string()).string() + "'",
       "is a FIFO, not a regular file"},
      {"map validate '" + huge.string() + "'", "is larger than 256 MiB"}};
  for (const auto& [args, message] : cases) expectRefused(args, message);
}

// Aliases that expand a small file to 10^9 nodes ("billion laughs") under planner: or in a bench
// config, and YAML too large to parse, are refused before any reader walks them.
TEST(CliBadInput, YamlBombsAndOversizedDocumentsAreRefused) {
  const fs::path dir = rbso::test::scratchDir("yaml-bombs");
  auto laughs = [](const std::string& indent) {
    std::string out = indent + "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i <= 8; ++i) {
      out += indent + "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
      for (int k = 0; k < 10; ++k) out += (k ? ", *l" : "*l") + std::to_string(i - 1);
      out += "]\n";
    }
    return out;
  };
  const fs::path scenario = dir / "scenario.yaml", bench = dir / "bench.yaml", big = dir / "big.yaml";
  std::ofstream(scenario) << "map: {bounds: {min: [0, 0], max: [100, 100]}}\nplanner:\n  name: bug\n"
                          << laughs("  ");
  std::ofstream(bench) << "name: b\nscenarios: ['" << (kSource / "maps/paper.yaml").string()
                       << "']\nseeds: [1]\nconfigs:\n  - name: a\n    planner:\n      name: bug\n"
                       << laughs("      ");
  {
    std::ofstream out(big);
    out << "bounds: {min: [0, 0], max: [100, 100]}\n";
    const std::string comment = "# padding " + std::string(90, '.') + "\n";
    for (std::size_t written = 0; written <= (std::size_t{17} << 20); written += comment.size())
      out << comment;
  }
  const std::vector<std::pair<std::string, std::string>> cases{
      {"run '" + scenario.string() + "' --out '" + (dir / "o").string() + "'",
       "more than 2,000,000 YAML nodes"},
      {"bench '" + bench.string() + "' --out '" + (dir / "b").string() + "'",
       "more than 2,000,000 YAML nodes"},
      {"map validate '" + big.string() + "'", "larger than 16 MiB"},
      {"run '" + big.string() + "' --out '" + (dir / "o").string() + "'", "larger than 16 MiB"}};
  for (const auto& [args, message] : cases) expectRefused(args, message);
}

// Text is checked as UTF-8 where it is read: a YAML string or a --set value that is not is a
// located exit 2; a name taken from a file name (which need not be UTF-8) has U+FFFD for the bad
// bytes, so results.json and pictures stay well-formed (they used to fail late, or be ill-formed).
TEST(CliBadInput, TextThatIsNotUtf8IsRefusedOrRepairedWhereItIsRead) {
  const fs::path dir = rbso::test::scratchDir("utf8");
  const fs::path badName = dir / "bad-name.yaml";
  std::ofstream(badName) << "name: \"bad\xff name\"\nbounds: {min: [0, 0], max: [100, 100]}\n";
  const Outcome yaml = runRbso("map validate '" + badName.string() + "'");
  EXPECT_EQ(yaml.code, 2);
  EXPECT_NE(yaml.err.find("bad-name.yaml:1: yaml: text is not valid UTF-8"), std::string::npos) << yaml.err;
  const Outcome set = runRbso("run '" + (kSource / "maps/paper.yaml").string() +
                              "' --set 'strategy.name=\xff' --out '" + (dir / "o").string() + "'");
  EXPECT_EQ(set.code, 2);
  EXPECT_EQ(lineCount(set.err), 1) << set.err;

  const fs::path oddFile = dir / "ro\xffom.map";  // a MovingAI map: its name is its file's stem
  fs::copy_file(kSource / "maps/real/movingai/room-64-64-8.map", oddFile);
  const fs::path out = dir / "run";
  const Outcome run = runRbso("run '" + oddFile.string() +
                              "' --set swarm.radius=0.3 --set swarm.speed=1 "
                              "--set signal.capture_distance=1 --set targets.random=3 --set "
                              "mission.max_steps=20 --render --render-steps 1 --out '" +
                              out.string() + "'");
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json results = nlohmann::json::parse(slurp(out / "results.json"));
  EXPECT_EQ(results["world"]["name"].get<std::string>(), "ro\xEF\xBF\xBDom");
  const std::string svg = slurp(out / "snapshot-1.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(svg.find('\xff'), std::string::npos);
}

// A snapshot asked for at the last step (which is always drawn) is drawn and listed once.
TEST(CliRender, TheLastStepIsDrawnOnce) {
  const fs::path out = rbso::test::scratchDir("render-last");
  const Outcome run =
      runRbso("run '" + (kSource / "maps/paper.yaml").string() +
              "' --set mission.max_steps=20 --render --render-steps 20 1 --no-trajectory --out '" +
              out.string() + "'");
  ASSERT_EQ(run.code, 0) << run.err;
  std::size_t listed = 0;
  for (std::size_t at = run.out.find("snapshot-20.svg"); at != std::string::npos;
       at = run.out.find("snapshot-20.svg", at + 1)) {
    ++listed;
  }
  EXPECT_EQ(listed, 1u) << run.out;
  EXPECT_TRUE(fs::exists(out / "snapshot-20.svg"));
  EXPECT_TRUE(fs::exists(out / "snapshot-1.svg"));
}

// An output folder holds the files of one complete run: a second writer is refused while the
// first holds the folder, a later run replaces every file of the earlier one (no trajectory.csv of
// seed 1 beside the results.json of seed 2), and leftovers of killed runs are removed.
TEST(CliOutputFolder, OneRunAtATimeNothingMixedNoLeftovers) {
  const std::string paper = (kSource / "maps/paper.yaml").string();
  const fs::path out = rbso::test::scratchDir("run-folder");
  const std::string quick = " --set mission.max_steps=300 --out '" + out.string() + "'";
  ASSERT_EQ(runRbso("run '" + paper + "' --seed 1 --render --render-steps 1" + quick).code, 0);
  ASSERT_TRUE(fs::exists(out / "trajectory.csv"));
  ASSERT_TRUE(fs::exists(out / "snapshot-1.svg"));
  std::ofstream(out / ".trajectory.csv.tmp.12345") << "torn";
  fs::create_directories(out / ".staging.12345");
  std::ofstream(out / ".staging.12345" / "results.json") << "{}";
  std::ofstream(out / "notes.txt") << "the user's own file";

  {  // Another process holds the folder.
    const int fd = ::open((out / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    const Outcome busy = runRbso("run '" + paper + "' --seed 2" + quick);
    EXPECT_EQ(busy.code, 2);
    EXPECT_NE(busy.err.find("another rbso process is writing to this folder"), std::string::npos) << busy.err;
    ::close(fd);
  }
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "results.json"))["seed"], 1);  // untouched

  ASSERT_EQ(runRbso("run '" + paper + "' --seed 2 --no-trajectory" + quick).code, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "results.json"))["seed"], 2);
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));  // seed 1's, gone with its run
  EXPECT_FALSE(fs::exists(out / "snapshot-1.svg"));
  EXPECT_FALSE(fs::exists(out / ".trajectory.csv.tmp.12345"));
  EXPECT_FALSE(fs::exists(out / ".staging.12345"));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));  // not a run's file: kept
  for (const fs::directory_entry& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "results.json" || name == "notes.txt" || name == ".lock") << name;
  }
}

// trajectory.csv is streamed to disk as the mission runs (no memory per step); with --render the
// trajectory is kept in memory to draw and written from there: both give the same bytes.
TEST(CliOutputFolder, StreamedTrajectoryEqualsTheOneKeptInMemory) {
  const std::string paper = (kSource / "maps/paper.yaml").string();
  const fs::path streamed = rbso::test::scratchDir("traj-streamed"),
                 kept = rbso::test::scratchDir("traj-kept");
  ASSERT_EQ(
      runRbso("run '" + paper + "' --seed 3 --set mission.max_steps=2000 --out '" + streamed.string() + "'")
          .code,
      0);
  ASSERT_EQ(
      runRbso("run '" + paper + "' --seed 3 --set mission.max_steps=2000 --render --render-steps 1 --out '" +
              kept.string() + "'")
          .code,
      0);
  const std::string a = slurp(streamed / "trajectory.csv"), b = slurp(kept / "trajectory.csv");
  EXPECT_GT(lineCount(a), 20 * 1000);  // header + 20 robots x (steps + 1)
  EXPECT_EQ(a, b);
}

// Faults from the command line: results.json lists the failures, and trajectory.csv shows each
// failed robot still from its failure step on; the config records the faults section.
TEST(CliFaults, FailedRobotsAreListedAndNeverMoveAgainInTheTrajectory) {
  const std::string paper = (kSource / "maps/paper.yaml").string();
  const fs::path out = rbso::test::scratchDir("faults-run");
  const Outcome o = runRbso("run '" + paper + "' --seed 9 --set 'faults.failures=[{robot: 4, step: 300}]' " +
                            "--set faults.failure_rate=0.0002 --out '" + out.string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json r = nlohmann::json::parse(slurp(out / "results.json"));
  ASSERT_TRUE(r.contains("failures"));
  ASSERT_GE(r["failures"].size(), 2u);
  int scheduled = 0;
  for (const auto& f : r["failures"]) {
    if (f["cause"] == "random") continue;
    ++scheduled;
    EXPECT_EQ(f["cause"], "scheduled");
    EXPECT_EQ(f["robot"], 4);
    EXPECT_EQ(f["step"], 300);
  }
  EXPECT_EQ(scheduled, 1);
  EXPECT_EQ(r["config"]["faults"]["failures"][0]["robot"], 4);
  EXPECT_EQ(r["config"]["faults"]["failure_rate"], 0.0002);
  // step -> robot -> (x, y) text, from trajectory.csv
  std::map<int, std::map<int, std::string>> at;
  std::istringstream csv(slurp(out / "trajectory.csv"));
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
    at[std::stoi(line.substr(0, c1))][std::stoi(line.substr(c1 + 1, c2 - c1 - 1))] = line.substr(c2 + 1);
  }
  const int last = at.rbegin()->first;
  EXPECT_EQ(last, r["steps"].get<int>());
  for (const auto& f : r["failures"]) {
    const int robot = f["robot"], step = f["step"];
    ASSERT_LE(step, last);
    for (int s = step - 1; s <= last; ++s)
      EXPECT_EQ(at[s][robot], at[step - 1][robot]) << "robot " << robot << " step " << s;
  }
  // Without a faults section results.json has no failures key (outputs as before faults existed).
  const fs::path plain = rbso::test::scratchDir("faults-none");
  ASSERT_EQ(
      runRbso("run '" + paper + "' --seed 9 --set mission.max_steps=100 --out '" + plain.string() + "'").code,
      0);
  EXPECT_FALSE(nlohmann::json::parse(slurp(plain / "results.json")).contains("failures"));
}

// Maps the planners cannot handle are refused when they are read, by validate as by run: more
// than 20,000 obstacles (a checkerboard grid merges into one rectangle per blocked cell).
TEST(CliBadInput, MapsWithMoreObstaclesThanTheLimitAreRefused) {
  const fs::path dir = rbso::test::scratchDir("too-many-obstacles");
  {
    std::ofstream pgm(dir / "checker.pgm", std::ios::binary);
    pgm << "P5\n300 300\n255\n";
    for (int j = 0; j < 300; ++j)
      for (int i = 0; i < 300; ++i) pgm.put(static_cast<char>((i + j) % 2 ? 0 : 255));
  }
  std::ofstream(dir / "checker.yaml") << "image: checker.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                                         "occupied_thresh: 0.65\nfree_thresh: 0.2\n";
  {
    std::ofstream native(dir / "many.yaml");
    native << "bounds: {min: [0, 0], max: [100000, 100000]}\nobstacles:\n";
    for (int k = 0; k < 20001; ++k) {
      const int x = (k % 200) * 500, y = (k / 200) * 500;
      native << "  - {rect: {min: [" << x << ", " << y << "], max: [" << x + 10 << ", " << y + 10 << "]}}\n";
    }
  }
  for (const std::string& map : {(dir / "checker.yaml").string(), (dir / "many.yaml").string()}) {
    for (const std::string& command :
         {"map validate '" + map + "'", "run '" + map + "' --out '" + (dir / "o").string() + "'"}) {
      expectRefused(command, "more than 20,000, the most rbso plans among");
    }
  }
}

TEST(CliBadInput, EmptyBinaryMissingAndDirectoryAreRefusedAtLineZero) {
  const fs::path bad = kSource / "tests/data/bad";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(bad / "empty.yaml").string(), "map: the file is empty"},
      {(bad / "binary.yaml").string(), "map: not a text file"},
      {(bad / "no-such-file.yaml").string(), "map: file not found"},
      {bad.string(), "map: is a directory"},
  };
  for (const auto& [path, what] : cases) {
    for (const char* verb : {"validate", "info", "info --json"}) {
      const Outcome o = runRbso(std::string("map ") + verb + " '" + path + "'");
      EXPECT_EQ(o.code, 2) << path;
      EXPECT_EQ(lineCount(o.err), 1) << o.err;
      EXPECT_EQ(o.err.rfind(path + ":0: " + what, 0), 0u) << o.err;
      EXPECT_TRUE(o.out.empty()) << o.out;
    }
  }
}

TEST(CliBadInput, BadArgumentsExitTwo) {
  EXPECT_EQ(runRbso("").code, 2);
  EXPECT_EQ(runRbso("frobnicate").code, 2);
  EXPECT_EQ(runRbso("map render '" + (kSource / "maps/office.yaml").string() + "'").code, 2);  // no --out
  const Outcome o = runRbso("map info");
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(lineCount(o.err), 1) << o.err;
}

TEST(Cli, HelpAndVersion) {
  const Outcome help = runRbso("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("map"), std::string::npos);
  const Outcome version = runRbso("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_TRUE(std::regex_search(version.out, std::regex(R"(^rbso \d+\.\d+\.\d+)"))) << version.out;
}

TEST(Cli, MapInfoJsonDescribesEveryShippedMap) {
  int maps = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "maps")) {
    if (entry.path().extension() != ".yaml") continue;
    const Outcome o = runRbso("map info --json '" + entry.path().string() + "'");
    ASSERT_EQ(o.code, 0) << entry.path() << o.err;
    const nlohmann::json j = nlohmann::json::parse(o.out);
    const double w = j["bounds"]["max"][0].get<double>() - j["bounds"]["min"][0].get<double>();
    const double h = j["bounds"]["max"][1].get<double>() - j["bounds"]["min"][1].get<double>();
    EXPECT_GT(j["free_area"].get<double>(), 0.0);
    EXPECT_LT(j["free_area"].get<double>(), w * h) << "a shipped map without obstacles?";
    EXPECT_GT(j["obstacles"].get<int>(), 0);
    ++maps;
  }
  EXPECT_GE(maps, 3);
}

TEST(Cli, MapRenderWritesAnSvgWithEveryObstacle) {
  const fs::path svg = scratch() / "paper.svg";
  const fs::path map = kSource / "maps/paper.yaml";  // a scenario: its map plus targets/starts
  const Outcome o = runRbso("map render '" + map.string() + "' --out '" + svg.string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string text = slurp(svg);
  EXPECT_EQ(text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0, true);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  const Outcome info = runRbso("map info --json '" + map.string() + "'");
  const int obstacles = nlohmann::json::parse(info.out)["obstacles"].get<int>();
  std::ptrdiff_t shapes = 0;
  for (const char* tag : {"<rect", "<polygon", "<circle"}) {
    for (std::size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) ++shapes;
  }
  EXPECT_GE(shapes, obstacles);
}

// --render needs the trajectory in memory; --no-trajectory still means no trajectory.csv.
TEST(Cli, RenderWithNoTrajectoryDrawsSnapshotsButWritesNoTrajectory) {
  const fs::path out = scratch() / "render-no-trajectory";
  fs::remove_all(out);
  const Outcome o =
      runRbso("run '" + (kSource / "maps/paper.yaml").string() +
              "' --set mission.max_steps=500 --render --render-steps 400 --no-trajectory --out '" +
              out.string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(fs::exists(out / "snapshot-400.svg"));
  EXPECT_TRUE(fs::exists(out / "results.json"));
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
  EXPECT_EQ(o.out.find("trajectory.csv"), std::string::npos) << o.out;
}

TEST(Cli, MapValidateAcceptsEveryShippedFile) {
  for (const auto& entry : fs::directory_iterator(kSource / "maps")) {
    if (entry.path().extension() != ".yaml") continue;
    const Outcome o = runRbso("map validate '" + entry.path().string() + "'");
    EXPECT_EQ(o.code, 0) << entry.path() << o.err;
    EXPECT_NE(o.out.find(": ok"), std::string::npos);
  }
}

}  // namespace
