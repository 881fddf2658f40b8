// Every real map of maps/real (SOURCES.md there; copied from ../shared/real-maps) loads, with the free cells
// this test counts itself from the raw files, exactly as obstacles (cell by cell), and through every format.

#include "rbso/core/error.hpp"
#include "rbso/formats/grid_formats.hpp"
#include "rbso/formats/map_io.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace rbso {
namespace {

namespace fs = std::filesystem;

const fs::path kRealMaps = fs::path(RBSO_REAL_MAPS_DIR);

#define REQUIRE_REAL_MAPS()                                                             \
  do {                                                                                  \
    if (!fs::is_directory(kRealMaps))                                                   \
      FAIL() << "real maps (shipped in maps/real) not found at " << kRealMaps.string(); \
  } while (0)

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// --- The test's own readings of the raw files (deliberately simple, sharing no code with core) ---

struct RawGrid {
  int width = 0, height = 0;
  std::vector<bool> blocked;  // row-major, row 0 the top
  std::int64_t freeCount() const { return std::count(blocked.begin(), blocked.end(), false); }
};

RawGrid rawMovingAi(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line;
  RawGrid g;
  while (std::getline(in, line) && line.rfind("map", 0) != 0) {
    std::istringstream l(line);
    std::string key;
    int v = 0;
    l >> key >> v;
    if (key == "height") g.height = v;
    if (key == "width") g.width = v;
  }
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    for (char c : line) g.blocked.push_back(!(c == '.' || c == 'G' || c == 'S'));
  }
  return g;
}

// Netpbm header fields, then the raster (binary, maxval <= 255 here).
std::vector<int> netpbmHeader(const std::string& bytes, std::size_t& dataStart) {
  std::vector<int> fields;
  std::size_t i = 2;
  while (fields.size() < 3) {
    while (std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (bytes[i] == '#') {
      while (bytes[i] != '\n') ++i;
      continue;
    }
    std::size_t j = i;
    while (std::isdigit(static_cast<unsigned char>(bytes[j]))) ++j;
    fields.push_back(std::stoi(bytes.substr(i, j - i)));
    i = j;
  }
  dataStart = i + 1;
  return fields;
}

std::map<std::string, std::string> rawYaml(const fs::path& p) {
  std::map<std::string, std::string> kv;
  std::istringstream in(slurp(p));
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string v = line.substr(colon + 1);
    v.erase(0, v.find_first_not_of(" \t"));
    kv[line.substr(0, colon)] = v;
  }
  return kv;
}

// docs/algorithm.md §9: p = (255 - v) / 255 (v / 255 with negate); free when p < free_thresh; unknown
// and occupied cells are blocked.
RawGrid rawRos(const fs::path& yaml) {
  auto kv = rawYaml(yaml);
  const bool negate = kv["negate"] == "1";
  const double freeThresh = std::stod(kv["free_thresh"]);
  const std::string bytes = slurp(yaml.parent_path() / kv["image"]);
  std::size_t at = 0;
  const std::vector<int> f = netpbmHeader(bytes, at);
  RawGrid g;
  g.width = f[0];
  g.height = f[1];
  for (std::size_t i = 0; i < static_cast<std::size_t>(g.width) * g.height; ++i) {
    const double v = static_cast<unsigned char>(bytes[at + i]);
    const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
    g.blocked.push_back(!(p < freeThresh));
  }
  return g;
}

// OMPL: a pixel is free when red, green and blue are all > 127.
RawGrid rawPpm(const fs::path& p) {
  const std::string bytes = slurp(p);
  std::size_t at = 0;
  const std::vector<int> f = netpbmHeader(bytes, at);
  RawGrid g;
  g.width = f[0];
  g.height = f[1];
  for (std::size_t i = 0; i < static_cast<std::size_t>(g.width) * g.height; ++i) {
    bool light = true;
    for (int c = 0; c < 3; ++c) light = light && static_cast<unsigned char>(bytes[at + 3 * i + c]) > 127;
    g.blocked.push_back(!light);
  }
  return g;
}

struct RealMap {
  std::string file;  // relative to maps/real/
  std::string format;
};

std::vector<RealMap> realGridMaps() {
  std::vector<RealMap> out;
  for (const char* dir : {"movingai", "ros", "ompl"}) {
    if (!fs::is_directory(kRealMaps / dir)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(kRealMaps / dir)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& p : files) {
      const std::string ext = p.extension().string();
      if (ext == ".map") out.push_back({std::string(dir) + "/" + p.filename().string(), "movingai"});
      if (ext == ".ppm") out.push_back({std::string(dir) + "/" + p.filename().string(), "ppm"});
      if (ext == ".yaml" && p.stem() != "empty_room")
        out.push_back({std::string(dir) + "/" + p.filename().string(), "ros"});
    }
  }
  return out;
}

RawGrid rawOf(const RealMap& m) {
  const fs::path p = kRealMaps / m.file;
  if (m.format == "movingai") return rawMovingAi(p);
  if (m.format == "ros") return rawRos(p);
  return rawPpm(p);
}

// World::pointFree semantics (inside the bounds, in no obstacle), with the obstacles bucketed so
// that a 2000 x 2000 map is checkable: a bucket lists every rectangle whose box comes within a cell
// of it, so the candidates of a point include every rectangle that can contain it.
class BucketedWorld {
 public:
  BucketedWorld(const World& w, const GridMap& g) : world_(w), grid_(g) {
    nx_ = (g.width() + kB - 1) / kB;
    ny_ = (g.height() + kB - 1) / kB;
    buckets_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
      const Rect box = boundingBox(w.obstacles[i]);
      const auto [c0, r1] = cellIndex(box.min, -1);
      const auto [c1, r0] = cellIndex(box.max, +1);
      for (int by = r0 / kB; by <= r1 / kB; ++by) {
        for (int bx = c0 / kB; bx <= c1 / kB; ++bx)
          buckets_[static_cast<std::size_t>(by) * nx_ + bx].push_back(i);
      }
    }
  }
  bool pointFree(const Vec2& p) const {
    if (!contains(Shape{world_.bounds}, p)) return false;
    const auto [c, r] = cellIndex(p, 0);
    for (std::size_t i : buckets_[static_cast<std::size_t>(r / kB) * nx_ + c / kB]) {
      if (contains(world_.obstacles[i], p)) return false;
    }
    return true;
  }

 private:
  static constexpr int kB = 16;
  std::pair<int, int> cellIndex(const Vec2& p, int margin) const {
    const double res = grid_.resolution();
    const int c = static_cast<int>(std::floor((p.x() - grid_.origin().x()) / res)) + margin;
    const int j = static_cast<int>(std::floor((p.y() - grid_.origin().y()) / res)) + margin;
    return {std::clamp(c, 0, grid_.width() - 1), std::clamp(grid_.height() - 1 - j, 0, grid_.height() - 1)};
  }
  const World& world_;
  const GridMap& grid_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> buckets_;
};

// At each cell's centre and just inside its edges and corners: free iff the raw cell is free.
void expectExactCells(const GridMap& g, const World& w, const RawGrid& raw, const std::string& name) {
  const bool small = static_cast<std::int64_t>(g.width()) * g.height() <= 64 * 64;
  const BucketedWorld bucketed(w, g);
  const double in = 1e-6 * g.resolution();
  std::int64_t wrong = 0;
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      const Rect b = g.cellBox(col, row);
      const Vec2 c = g.cellCentre(col, row);
      const bool expectFree = !raw.blocked[static_cast<std::size_t>(row) * g.width() + col];
      for (const Vec2& p : {c, Vec2(b.min.x() + in, c.y()), Vec2(b.max.x() - in, c.y()),
                            Vec2(c.x(), b.min.y() + in), Vec2(c.x(), b.max.y() - in),
                            Vec2(b.min.x() + in, b.min.y() + in), Vec2(b.max.x() - in, b.max.y() - in)}) {
        const bool free = small ? w.pointFree(p) : bucketed.pointFree(p);
        if (free != expectFree && ++wrong <= 5) {
          ADD_FAILURE() << name << ": cell (" << col << ", " << row << ") at " << p.transpose() << " is "
                        << (free ? "free" : "blocked") << " in the world";
        }
      }
    }
  }
  EXPECT_EQ(wrong, 0) << name;
}

std::vector<bool> blockedOf(const GridMap& g) {
  std::vector<bool> out;
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) out.push_back(g.blocked(col, row));
  }
  return out;
}

TEST(RealGridMaps, EveryMapLoadsWithTheFreeCellsCountedFromTheRawFileAndExactObstacles) {
  REQUIRE_REAL_MAPS();
  const std::vector<RealMap> maps = realGridMaps();
  ASSERT_GE(maps.size(), 19u) << "expected the 13 MovingAI, 4 ROS and 2 PPM maps of SOURCES.md";
  std::printf("%-34s %-9s %11s %10s %10s %7s %9s\n", "map", "format", "size", "free", "test's", "shapes",
              "load ms");
  for (const RealMap& m : maps) {
    SCOPED_TRACE(m.file);
    const std::string path = (kRealMaps / m.file).string();
    const auto t0 = std::chrono::steady_clock::now();
    const GridFile f = loadGridFile(path);
    const World w = f.grid.toWorld(f.name);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const RawGrid raw = rawOf(m);
    EXPECT_EQ(formatName(f.format), m.format);
    ASSERT_EQ(f.grid.width(), raw.width);
    ASSERT_EQ(f.grid.height(), raw.height);
    ASSERT_EQ(raw.blocked.size(), static_cast<std::size_t>(raw.width) * raw.height);
    EXPECT_EQ(f.grid.freeCells(), raw.freeCount());
    EXPECT_EQ(blockedOf(f.grid), raw.blocked);
    EXPECT_EQ(w.bounds, f.grid.bounds());
    EXPECT_EQ(loadMap(path).obstacles.size(), w.obstacles.size());  // loadMap gives the same world
    expectExactCells(f.grid, w, raw, m.file);
    std::printf("%-34s %-9s %5d x %-5d %10lld %10lld %7zu %9.1f\n", m.file.c_str(), m.format.c_str(),
                raw.width, raw.height, static_cast<long long>(f.grid.freeCells()),
                static_cast<long long>(raw.freeCount()), w.obstacles.size(), ms);
    RecordProperty(f.name + "_shapes", static_cast<int>(w.obstacles.size()));
  }
}

TEST(RealGridMaps, EveryMapSurvivesEveryFormatCellForCell) {
  REQUIRE_REAL_MAPS();
  const fs::path dir = fs::temp_directory_path() / ("rbso_real_grid_maps_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const RealMap& m : realGridMaps()) {
    SCOPED_TRACE(m.file);
    const GridFile f = loadGridFile((kRealMaps / m.file).string());
    const std::vector<bool> expected = blockedOf(f.grid);
    // Native YAML (merged rectangles) and back, through text.
    const World native = parseMap(mapToYaml(f.grid.toWorld(f.name)), "native.yaml");
    const GridMap back = rasterize(native, f.grid.resolution());
    EXPECT_EQ(back.origin(), f.grid.origin());
    EXPECT_EQ(blockedOf(back), expected);
    // The grid formats, through files.
    for (GridFormat format : {GridFormat::MovingAi, GridFormat::RosMapServer, GridFormat::OmplPpm}) {
      const std::string out = (dir / ("x." + std::string(format == GridFormat::MovingAi  ? "map"
                                                         : format == GridFormat::OmplPpm ? "ppm"
                                                                                         : "yaml")))
                                  .string();
      saveGridMap(f.grid, format, out);
      EXPECT_EQ(blockedOf(loadGridFile(out).grid), expected) << formatName(format);
    }
  }
  fs::remove_all(dir);
}

TEST(RealGridMaps, TheBrokenRosMapFailsClearly) {
  REQUIRE_REAL_MAPS();
  const std::string path = (kRealMaps / "ros/empty_room.yaml").string();
  try {
    loadMap(path);
    FAIL() << "empty_room.yaml names empty.pgm, which does not exist";
  } catch (const MapFormatError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.key(), "image");
    EXPECT_NE(e.what_only().find("empty.pgm: file not found"), std::string::npos) << e.what();
  }
}

TEST(RealGridMaps, EveryScenEntryFitsItsMap) {
  REQUIRE_REAL_MAPS();
  int files = 0;
  for (const auto& e : fs::directory_iterator(kRealMaps / "movingai")) {
    if (e.path().extension() != ".scen") continue;
    ++files;
    const std::vector<MovingAiScenEntry> entries = loadMovingAiScen(e.path().string());
    ASSERT_FALSE(entries.empty()) << e.path();
    const GridMap g = loadGridFile((kRealMaps / "movingai" / entries.front().map).string()).grid;
    for (const MovingAiScenEntry& q : entries) {
      EXPECT_EQ(q.mapWidth, g.width()) << e.path() << ":" << q.line;
      EXPECT_EQ(q.mapHeight, g.height()) << e.path() << ":" << q.line;
      EXPECT_FALSE(g.blocked(q.startX, q.startY)) << e.path() << ":" << q.line;
      EXPECT_FALSE(g.blocked(q.goalX, q.goalY)) << e.path() << ":" << q.line;
    }
    // Every entry is a line of the file (after `version 1`).
    std::istringstream in(slurp(e.path()));
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) lines += line.empty() ? 0 : 1;
    EXPECT_EQ(static_cast<int>(entries.size()), lines - 1) << e.path();
  }
  EXPECT_EQ(files, 3);
}

}  // namespace
}  // namespace rbso
