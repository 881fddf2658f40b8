// Grid maps (ROS map_server, MovingAI, OMPL PPM) through the CLI: `rbso map info|validate|convert|
// render`, `rbso plan` and `rbso run` with a grid map, and the bad-map corpus (exit 2, one located line).

#include "rbso/formats/grid_formats.hpp"

#include "cli_helpers.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using rbso::test::slurp;
using Outcome = rbso::test::CliOutcome;

fs::path scratch() { return rbso::test::processScratch(); }

Outcome rbsoCli(const std::string& args) { return rbso::test::runRbso(args); }

int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

const fs::path kRealMaps = fs::path(RBSO_REAL_MAPS_DIR);
const fs::path kBad = fs::path(RBSO_SOURCE_DIR) / "tests/data/bad-maps";

#define REQUIRE_REAL_MAPS()                                                             \
  do {                                                                                  \
    if (!fs::is_directory(kRealMaps))                                                   \
      FAIL() << "real maps (shipped in maps/real) not found at " << kRealMaps.string(); \
  } while (0)

std::vector<bool> blockedOf(const rbso::GridMap& g) {
  std::vector<bool> out;
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) out.push_back(g.blocked(col, row));
  }
  return out;
}

TEST(GridMapsCli, EveryBadMapExitsTwoWithOneLocatedLine) {
  std::ifstream in(kBad / "expected.txt");
  std::string row;
  int checked = 0;
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    const std::string file = row.substr(0, row.find('\t'));
    std::string expected = row.substr(row.find('\t') + 1);
    const bool namesOther = !std::isdigit(static_cast<unsigned char>(expected[0]));
    const std::string reported =
        namesOther ? (kBad / expected.substr(0, expected.find(':'))).string() : (kBad / file).string();
    if (namesOther) expected = expected.substr(expected.find(':') + 1);
    const auto keyEnd = expected.find(": ", expected.find(": ") + 2) + 2;
    const std::string prefix = reported + ":" + expected.substr(0, keyEnd);
    for (const std::string verb : {"map validate", "map info --json", "run"}) {
      const Outcome o =
          rbsoCli(verb + " " + q(kBad / file) + (verb == "run" ? " --out " + q(scratch() / "run") : ""));
      EXPECT_EQ(o.code, 2) << verb << " " << file << "\n" << o.err;
      EXPECT_EQ(lineCount(o.err), 1) << verb << " " << file << "\n" << o.err;
      EXPECT_EQ(o.err.rfind(prefix, 0), 0u) << verb << "\nexpected: " << prefix << "\n     got: " << o.err;
      EXPECT_NE(o.err.find(expected.substr(keyEnd)), std::string::npos) << o.err;
      EXPECT_TRUE(o.out.empty()) << o.out;
    }
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

TEST(GridMapsCli, InfoJsonReportsTheGridOfEveryRealMap) {
  REQUIRE_REAL_MAPS();
  int maps = 0;
  for (const char* dir : {"movingai", "ros", "ompl"}) {
    for (const auto& e : fs::directory_iterator(kRealMaps / dir)) {
      const std::string path = e.path().string();
      if (!rbso::gridFormatOf(path) || e.path().stem() == "empty_room") continue;
      const rbso::GridFile f = rbso::loadGridFile(path);
      const Outcome o = rbsoCli("map info --json " + q(e.path()));
      ASSERT_EQ(o.code, 0) << path << "\n" << o.err;
      const json j = json::parse(o.out);
      EXPECT_EQ(j["format"], rbso::formatName(f.format)) << path;
      EXPECT_EQ(j["width"], f.grid.width()) << path;
      EXPECT_EQ(j["height"], f.grid.height()) << path;
      EXPECT_EQ(j["resolution"], f.grid.resolution()) << path;
      EXPECT_EQ(j["free_cells"], f.grid.freeCells()) << path;
      EXPECT_EQ(j["obstacles"], f.grid.toWorld("x").obstacles.size()) << path;
      EXPECT_EQ(j["bounds"]["min"][0], f.grid.bounds().min.x()) << path;
      EXPECT_EQ(j["bounds"]["max"][1], f.grid.bounds().max.y()) << path;
      EXPECT_TRUE(j.contains("load_time_s")) << path;
      ++maps;
    }
  }
  EXPECT_EQ(maps, 19);
  const Outcome broken = rbsoCli("map info --json " + q(kRealMaps / "ros/empty_room.yaml"));
  EXPECT_EQ(broken.code, 2);
  EXPECT_EQ(broken.err.rfind((kRealMaps / "ros/empty_room.yaml").string() + ":1: image: ", 0), 0u)
      << broken.err;
  EXPECT_NE(broken.err.find("empty.pgm: file not found"), std::string::npos) << broken.err;
}

TEST(GridMapsCli, ConvertingBackAndForthKeepsEveryCell) {
  REQUIRE_REAL_MAPS();
  const fs::path dir = scratch() / "convert";
  fs::create_directories(dir);
  struct Case {
    fs::path in;
    std::string resolution;
  };
  for (const Case& c :
       {Case{kRealMaps / "movingai/den312d.map", "1"}, Case{kRealMaps / "ros/turtlebot3_world.yaml", "0.05"},
        Case{kRealMaps / "ompl/thin.ppm", "1"}}) {
    SCOPED_TRACE(c.in.string());
    const std::vector<bool> expected = blockedOf(rbso::loadGridFile(c.in.string()).grid);
    const Outcome toNative = rbsoCli("map convert " + q(c.in) + " " + q(dir / "native.yaml"));
    ASSERT_EQ(toNative.code, 0) << toNative.err;
    EXPECT_NE(slurp(dir / "native.yaml").find("--resolution " + c.resolution), std::string::npos);
    // The native file is a map like any other.
    EXPECT_EQ(rbsoCli("map validate " + q(dir / "native.yaml")).code, 0);
    for (const std::string out : {"back.map", "back.ppm", "back-ros.yaml"}) {
      const Outcome back =
          rbsoCli("map convert " + q(dir / "native.yaml") + " " + q(dir / out) + " --resolution " +
                  c.resolution + (out == "back-ros.yaml" ? " --to ros" : ""));
      ASSERT_EQ(back.code, 0) << back.err;
      EXPECT_EQ(blockedOf(rbso::loadGridFile((dir / out).string()).grid), expected) << out;
    }
    // Straight between grid formats, too.
    ASSERT_EQ(rbsoCli("map convert " + q(c.in) + " " + q(dir / "direct.map")).code, 0);
    EXPECT_EQ(blockedOf(rbso::loadGridFile((dir / "direct.map").string()).grid), expected);
  }
  // Bad requests are refused with exit 2.
  EXPECT_EQ(rbsoCli("map convert " + q(kRealMaps / "movingai/arena.map") + " " + q(dir / "x.png")).code, 2);
  EXPECT_EQ(
      rbsoCli("map convert " + q(kRealMaps / "movingai/arena.map") + " " + q(dir / "x.map") + " --to jpeg")
          .code,
      2);
  EXPECT_EQ(rbsoCli("map convert " + q(fs::path(RBSO_SOURCE_DIR) / "maps/paper-map.yaml") + " " +
                    q(dir / "x.map") + " --resolution 7")
                .code,
            2);  // 1000 is not a whole number of cells of 7
}

TEST(GridMapsCli, RenderDrawsGridMaps) {
  REQUIRE_REAL_MAPS();
  for (const char* m : {"movingai/room-32-32-4.map", "ros/map_circular.yaml", "ompl/normal.ppm"}) {
    const fs::path out = scratch() / "grid.svg";
    fs::remove(out);
    const Outcome o = rbsoCli("map render " + q(kRealMaps / m) + " --out " + q(out));
    EXPECT_EQ(o.code, 0) << m << "\n" << o.err;
    EXPECT_NE(slurp(out).find("<rect"), std::string::npos) << m;
  }
}

TEST(GridMapsCli, PlanAndRunAcceptGridMapsInMapUnits) {
  REQUIRE_REAL_MAPS();
  const fs::path map = kRealMaps / "movingai/random-32-32-10.map";
  const Outcome plan =
      rbsoCli("plan --map " + q(map) + " --start 0.5,31.5 --goal 31.5,0.5 --radius 0.3 --json");
  ASSERT_EQ(plan.code, 0) << plan.err;
  EXPECT_TRUE(json::parse(plan.out)["solved"].get<bool>()) << plan.out;

  // A scenario naming the map (radius and speed in cells).
  const fs::path sc = scratch() / "grid-scenario.yaml";
  std::ofstream(sc) << "map: " << map.string() << "\nseed: 3\nswarm: {robots: 4, radius: 0.3, speed: 1}\n"
                    << "targets: {random: 2}\nsignal: {influence_radius: 10, capture_distance: 0.5}\n"
                    << "mission: {max_steps: 2000}\n";
  const Outcome run = rbsoCli("run " + q(sc) + " --out " + q(scratch() / "grid-run"));
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(fs::exists(scratch() / "grid-run/results.json"));
  const Outcome info = rbsoCli("map info --json " + q(sc));
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_EQ(json::parse(info.out)["format"], "movingai");

  // The default radius (5, meant for the 1000-unit paper map) fits nowhere in a 32 x 32 map: say so.
  const Outcome tooBig = rbsoCli("run " + q(map) + " --out " + q(scratch() / "too-big"));
  EXPECT_EQ(tooBig.code, 2);
  EXPECT_EQ(lineCount(tooBig.err), 1) << tooBig.err;
  EXPECT_NE(tooBig.err.find("swarm.radius: a robot disc of radius 5 fits nowhere"), std::string::npos)
      << tooBig.err;
  EXPECT_NE(tooBig.err.find("cells for MovingAI"), std::string::npos) << tooBig.err;
}

}  // namespace
