#include "rbso/formats/grid_formats.hpp"
#include "rbso/core/error.hpp"
#include "rbso/formats/map_io.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>

namespace rbso {
namespace {

namespace fs = std::filesystem;
using C = CellState;

// Runs `f`, which must throw a MapFormatError at `line` with `key`, its message containing `what`.
void expectError(const std::function<void()>& f, int line, const std::string& key, const std::string& what,
                 const std::string& file = "") {
  try {
    f();
    ADD_FAILURE() << "no error; expected " << line << ": " << key << ": " << what;
  } catch (const MapFormatError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.what_only().find(what), std::string::npos) << e.what();
    if (!file.empty()) {
      EXPECT_EQ(e.where().file, file) << e.what();
    }
  }
}

std::vector<bool> blockedOf(const GridMap& g) {
  std::vector<bool> out;
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) out.push_back(g.blocked(col, row));
  }
  return out;
}

// --- MovingAI ---

const char* kMap = "type octile\nheight 3\nwidth 4\nmap\n.@GS\nOTW.\n....\n";

TEST(MovingAiMap, ReadsEveryCellCharacterRowZeroAtTheTop) {
  const GridMap g = parseMovingAiMap(kMap, "m.map");
  EXPECT_EQ(g.width(), 4);
  EXPECT_EQ(g.height(), 3);
  EXPECT_EQ(g.resolution(), 1.0);
  EXPECT_EQ(blockedOf(g), (std::vector<bool>{false, true, false, false, true, true, true, false, false, false,
                                             false, false}));
  EXPECT_EQ(g.freeCells(), 8);
  // Cell (1, 0) ('@', top row) covers [1, 2] x [2, 3].
  const World w = g.toWorld("m");
  EXPECT_FALSE(w.pointFree({1.5, 2.5}));
  EXPECT_TRUE(w.pointFree({1.5, 0.5}));
}

TEST(MovingAiMap, TypeLineIsOptionalAndCrLfAndHeaderOrderAreAccepted) {
  const GridMap a = parseMovingAiMap("height 3\nwidth 4\nmap\n.@GS\nOTW.\n....\n", "a.map");
  const GridMap b =
      parseMovingAiMap("type octile\r\nwidth 4\r\nheight 3\r\nmap\r\n.@GS\r\nOTW.\r\n....\r\n\r\n", "b.map");
  const GridMap c = parseMovingAiMap(kMap, "c.map");
  EXPECT_EQ(blockedOf(a), blockedOf(c));
  EXPECT_EQ(blockedOf(b), blockedOf(c));
}

TEST(MovingAiMap, BadInputIsLocated) {
  auto parse = [](const std::string& text) { return [text] { parseMovingAiMap(text, "bad.map"); }; };
  expectError(parse("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"), 6, "row 1",
              "has 2 cells, expected width 3");
  expectError(parse("type octile\nheight 2\nwidth 3\nmap\n...\n....\n"), 6, "row 1", "has 4 cells");
  expectError(parse("type octile\nheight 2\nwidth 3\nmap\n.x.\n...\n"), 5, "row 0",
              "unknown cell character 'x' at column 1");
  expectError(parse("type octile\nheight 3\nwidth 3\nmap\n...\n...\n"), 6, "map", "ends after 2 of 3 rows");
  expectError(parse("type octile\nheight 1\nwidth 3\nmap\n...\n...\n"), 6, "map",
              "more rows than the height 1");
  expectError(parse("type octile\nheight 1\nwidth 3\n"), 3, "map", "ends before the 'map' line");
  expectError(parse("type tile\nheight 1\nwidth 3\nmap\n...\n"), 1, "type", "unknown map type");
  expectError(parse("type octile\nheight 0\nwidth 3\nmap\n"), 2, "height", "at least 1");
  expectError(parse("type octile\nheight -1\nwidth 3\nmap\n"), 2, "height", "whole number");
  expectError(parse("type octile\nheight 2\nwidth three\nmap\n"), 3, "width", "whole number");
  expectError(parse("type octile\nheight 2\nheight 2\nwidth 3\nmap\n"), 3, "height", "given twice");
  expectError(parse("type octile\nwidth 3\nmap\n...\n"), 3, "height", "missing");
  expectError(parse("type octile\nheight 2\nwidth 3\nsize 4\nmap\n"), 4, "header", "unexpected line");
  // Absurd claims are refused before anything is allocated for them.
  expectError(parse("type octile\nheight 100000\nwidth 100000\nmap\n...\n"), 3, "map", "absurd size");
  expectError(parse("type octile\nheight 99999999999999999999\nwidth 1\nmap\n"), 2, "height", "absurd");
  expectError(parse("type octile\nheight 9000\nwidth 9000\nmap\n...\n"), 5, "row 0", "expected width 9000");
}

TEST(MovingAiMap, WriterRoundTripsEveryCell) {
  const GridMap g = parseMovingAiMap(kMap, "m.map");
  const GridMap back = parseMovingAiMap(movingAiMapText(g), "back.map");
  EXPECT_EQ(blockedOf(back), blockedOf(g));
}

TEST(MovingAiScen, ReadsEntries) {
  const auto entries = parseMovingAiScen(
      "version 1\n1\tm.map\t16\t16\t8\t13\t7\t8\t5.41421356\n\n3\tm.map\t16\t16\t2\t15\t9\t2\t15.89949493\n",
      "s.scen");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].line, 2);
  EXPECT_EQ(entries[0].map, "m.map");
  EXPECT_EQ(entries[0].startX, 8);
  EXPECT_EQ(entries[0].startY, 13);
  EXPECT_EQ(entries[0].goalX, 7);
  EXPECT_EQ(entries[0].goalY, 8);
  EXPECT_DOUBLE_EQ(entries[0].optimalLength, 5.41421356);
  EXPECT_EQ(entries[1].line, 4);
  EXPECT_EQ(entries[1].bucket, 3);
}

TEST(MovingAiScen, BadInputIsLocated) {
  auto parse = [](const std::string& text) { return [text] { parseMovingAiScen(text, "bad.scen"); }; };
  expectError(parse("version 2\n"), 1, "version", "expected 'version 1'");
  expectError(parse(""), 0, "version", "empty");
  expectError(parse("version 1\n1\tm.map\t16\t16\t8\t13\t7\t8\n"), 2, "fields", "expected 9 fields");
  expectError(parse("version 1\n1\tm.map\t16\t16\t16\t13\t7\t8\t5\n"), 2, "start_x", "outside 0..15");
  expectError(parse("version 1\n1\tm.map\t16\t16\t1\t13\t7\t-8\t5\n"), 2, "goal_y", "whole number");
  expectError(parse("version 1\n1\tm.map\t16\t16\t1\t13\t7\t8\tnan\n"), 2, "optimal_length", "finite");
  expectError(parse("version 1\n1\tm.map\t16\t16\t1\t13\t7\t8\t-1\n"), 2, "optimal_length", ">= 0");
}

// --- ROS map_server ---

const char* kRosYaml =
    "image: tiny.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: "
    "0.65\nfree_thresh: 0.196\n";

// A 3 x 2 P5 image: white, black, grey (205) / 128, 254, 0.
std::string tinyP5() {
  return std::string("P5\n# c\n3 2\n255\n") + std::string("\xff\x00\xcd\x80\xfe\x00", 6);
}

TEST(RosMap, ParsesTheYamlKeys) {
  const RosMapYaml m = parseRosMapYaml(kRosYaml, "dir/t.yaml");
  EXPECT_EQ(m.image, (fs::path("dir") / "tiny.pgm").string());
  EXPECT_EQ(m.imageLine, 1);
  EXPECT_EQ(m.resolution, 0.5);
  EXPECT_EQ(m.origin, Vec2(-1.0, 2.0));
  EXPECT_FALSE(m.negate);
  EXPECT_EQ(m.mode, RosMapMode::Trinary);
  EXPECT_FALSE(m.unknownFree);
  const RosMapYaml abs = parseRosMapYaml(
      std::string(kRosYaml) + "mode: raw\ntreat_unknown_as: free\nmap_type: occupancy\n", "dir/t.yaml");
  EXPECT_EQ(abs.mode, RosMapMode::Raw);
  EXPECT_TRUE(abs.unknownFree);
  EXPECT_EQ(parseRosMapYaml("image: /abs/x.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: true\n"
                            "occupied_thresh: 0.6\nfree_thresh: 0.2\n",
                            "dir/t.yaml")
                .image,
            "/abs/x.pgm");
}

TEST(RosMap, BadYamlIsLocated) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string y = kRosYaml;
    y.replace(y.find(from), from.size(), to);
    return [y] { parseRosMapYaml(y, "bad.yaml"); };
  };
  expectError(with("resolution: 0.5", "resolution: -0.5"), 2, "resolution", "must be > 0");
  expectError(with("resolution: 0.5", "resolution: 0"), 2, "resolution", "must be > 0");
  expectError(with("resolution: 0.5", "resolution: .nan"), 2, "resolution", "not finite");
  expectError(with("free_thresh: 0.196", "free_thresh: 0.7"), 6, "free_thresh", "crossed thresholds");
  expectError(with("occupied_thresh: 0.65", "occupied_thresh: 1.5"), 5, "occupied_thresh", "[0, 1]");
  expectError(with("origin: [-1.0, 2.0, 0.0]", "origin: [-1.0, 2.0, 0.5]"), 3, "origin",
              "yaw 0.5 is not supported");
  expectError(with("origin: [-1.0, 2.0, 0.0]", "origin: [-1.0, 2.0]"), 3, "origin", "expected [x, y, yaw]");
  expectError(with("negate: 0", "negate: 2"), 4, "negate", "expected 0 or 1");
  expectError(with("negate: 0", "negate: 0\nmode: fancy"), 5, "mode", "unknown mode 'fancy'");
  expectError(with("negate: 0", "negate: 0\ncolour: red"), 5, "colour", "unknown key");
  expectError(with("negate: 0\n", ""), 0, "negate", "missing");
  expectError(with("image: tiny.pgm", "image: ''"), 1, "image", "empty file name");
  expectError(with("negate: 0", "negate: 0\ntreat_unknown_as: maybe"), 5, "treat_unknown_as",
              "occupied or free");
}

TEST(RosMap, TrinaryThresholdsNegateAndUnknownCells) {
  RosMapYaml m = parseRosMapYaml(kRosYaml, "t.yaml");
  // p = (255 - v) / 255: white 0 free, black 1 occupied, 205 -> 0.196 unknown, 128 -> 0.498 unknown,
  // 254 -> 0.004 free.
  GridMap g = parseRosMapImage(m, tinyP5(), "tiny.pgm");
  EXPECT_EQ(g.cells(),
            (std::vector<CellState>{C::Free, C::Occupied, C::Unknown, C::Unknown, C::Free, C::Occupied}));
  EXPECT_EQ(g.freeCells(), 2);
  EXPECT_EQ(g.resolution(), 0.5);
  EXPECT_EQ(g.bounds(), (Rect{{-1.0, 2.0}, {0.5, 3.0}}));
  m.unknownFree = true;
  EXPECT_EQ(parseRosMapImage(m, tinyP5(), "tiny.pgm").freeCells(), 4);
  m.unknownFree = false;
  m.negate = true;  // p = v / 255
  EXPECT_EQ(parseRosMapImage(m, tinyP5(), "tiny.pgm").cells(),
            (std::vector<CellState>{C::Occupied, C::Free, C::Occupied, C::Unknown, C::Occupied, C::Free}));
}

TEST(RosMap, ScaleAndRawModes) {
  RosMapYaml m = parseRosMapYaml(kRosYaml, "t.yaml");
  m.mode = RosMapMode::Raw;  // the value is the occupancy in percent
  const std::string raw =
      std::string("P5 4 1 255\n") + std::string("\x00\x0a\x64\xff", 4);  // 0, 10, 100, 255
  EXPECT_EQ(parseRosMapImage(m, raw, "r.pgm").cells(),
            (std::vector<CellState>{C::Free, C::Free, C::Occupied, C::Unknown}));
  m.mode = RosMapMode::Scale;
  EXPECT_EQ(parseRosMapImage(m, tinyP5(), "tiny.pgm").cells(),
            (std::vector<CellState>{C::Free, C::Occupied, C::Free, C::Unknown, C::Free, C::Occupied}));
}

TEST(RosMap, PlainAndSixteenBitImages) {
  const RosMapYaml m = parseRosMapYaml(kRosYaml, "t.yaml");
  const std::vector<CellState> expected{C::Free, C::Occupied, C::Unknown, C::Unknown, C::Free, C::Occupied};
  EXPECT_EQ(parseRosMapImage(m, "P2\n# plain\n3 2\n255\n255 0 205\n128 254 0\n", "p2.pgm").cells(), expected);
  // 16 bit: maxval 65535, big-endian samples; the same shades scaled by 257.
  std::string p5 = "P5\n3 2\n65535\n";
  for (int v : {255, 0, 205, 128, 254, 0}) {
    p5 += static_cast<char>(v);
    p5 += static_cast<char>(v);
  }
  EXPECT_EQ(parseRosMapImage(m, p5, "p5-16.pgm").cells(), expected);
  EXPECT_EQ(parseRosMapImage(m, "P2 3 2 65535 65535 0 52685 32896 65278 0", "p2-16.pgm").cells(), expected);
}

TEST(RosMap, BadImagesAreLocatedAndAbsurdSizesRefusedBeforeAllocating) {
  const RosMapYaml m = parseRosMapYaml(kRosYaml, "t.yaml");
  auto image = [&](const std::string& bytes) { return [&m, bytes] { parseRosMapImage(m, bytes, "i.pgm"); }; };
  expectError(image("P6\n3 2\n255\n......"), 1, "header", "wrong magic number 'P6'", "i.pgm");
  expectError(image("GIF89a"), 1, "header", "wrong magic number 'GI'");
  expectError(image("P5\n3 2\n255\n\xff\x00"), 0, "image", "truncated: 3 x 2 pixels need 6 bytes");
  expectError(image("P5\n3 2\n65535\n\xff\x00\xff\x00\xff\x00"), 0, "image", "need 12 bytes");
  expectError(image("P5\n3 2\n255"), 3, "image", "ends after its header");
  expectError(image("P5\n3\n"), 3, "header", "expected the height");
  expectError(image("P5\n0 2\n255\n"), 2, "header", "the width 0 is outside");
  expectError(image("P5\n3 2\n0\n......"), 3, "header", "the maxval 0 is outside 1..65535");
  expectError(image("P5\n3 2\n70000\n......"), 3, "header", "the maxval 70000 is outside 1..65535");
  expectError(image("P5\n100000 100000\n255\n..."), 2, "header", "exceed the limit");
  expectError(image("P5\n99999999999999999999 2\n255\n"), 2, "header", "absurdly large");
  expectError(image("P5\n9000 9000\n255\n..."), 0, "image",
              "truncated");  // 81 M pixels claimed, 3 bytes present
  expectError(image("P2\n3 2\n15\n1 2 3\n4 16 6\n"), 5, "image", "pixel (1, 1) has value 16 above maxval 15");
  expectError(image("P2\n3 2\n15\n1 2 3\n4 5 x\n"), 5, "image", "expected a sample");
  expectError(image("P2\n3 2\n15\n1 2 3\n4 5 \n\n\n"), 0, "image", "ends after 5 of 6 pixels");
  expectError(image("P5\n3x 2\n255\n......"), 2, "header", "followed by 'x'");
}

// --- OMPL PPM ---

TEST(OmplPpm, LightPixelsAreFree) {
  // 127 is dark, 128 light; every channel must be light.
  const std::string p6 =
      std::string("P6\n4 1\n255\n") + std::string("\xff\xff\xff\x80\x80\x80\x7f\xff\xff\x00\x00\x00", 12);
  const GridMap g = parseOmplPpm(p6, "m.ppm");
  EXPECT_EQ(g.cells(), (std::vector<CellState>{C::Free, C::Free, C::Occupied, C::Occupied}));
  EXPECT_EQ(parseOmplPpm("P3 2 1 255 255 255 255 127 255 255", "p3.ppm").cells(),
            (std::vector<CellState>{C::Free, C::Occupied}));
  expectError([] { parseOmplPpm("P5\n1 1\n255\n\xff", "m.ppm"); }, 1, "header",
              "wrong magic number 'P5' (expected P6 or P3");
  expectError([] { parseOmplPpm("P6\n2 2\n255\n\xff\xff\xff", "m.ppm"); }, 0, "image", "truncated");
}

TEST(GridWriters, EveryFormatRoundTripsEveryCell) {
  const GridMap g = parseRosMapImage(parseRosMapYaml(kRosYaml, "t.yaml"), tinyP5(), "tiny.pgm");
  EXPECT_EQ(blockedOf(parseMovingAiMap(movingAiMapText(g), "x.map")), blockedOf(g));
  EXPECT_EQ(blockedOf(parseOmplPpm(omplPpmBytes(g), "x.ppm")), blockedOf(g));
  const RosMapYaml meta = parseRosMapYaml(rosMapYamlText(g, "x.pgm"), "x.yaml");
  const GridMap ros = parseRosMapImage(meta, rosPgmBytes(g), "x.pgm");
  EXPECT_EQ(ros.cells(), g.cells());  // unknown stays unknown
  EXPECT_EQ(ros.resolution(), g.resolution());
  EXPECT_EQ(ros.origin(), g.origin());
}

// --- Files and dispatch ---

class GridFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rbso_grid_formats_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(GridFiles, LoadMapDispatchesByExtensionAndContent) {
  write("tiny.pgm", tinyP5());
  const std::string ros = write("ros.yaml", kRosYaml);
  EXPECT_EQ(gridFormatOf(ros), GridFormat::RosMapServer);
  const World w = loadMap(ros);
  EXPECT_EQ(w.name, "ros");
  EXPECT_EQ(w.bounds, (Rect{{-1.0, 2.0}, {0.5, 3.0}}));
  EXPECT_FALSE(w.obstacles.empty());

  const std::string mai = write("m.map", kMap);
  EXPECT_EQ(gridFormatOf(mai), GridFormat::MovingAi);
  EXPECT_EQ(loadMap(mai).bounds, (Rect{{0, 0}, {4, 3}}));
  EXPECT_EQ(loadGridFile(mai).grid.freeCells(), 8);

  const std::string ppm = write("m.ppm", "P6 1 1 255 \xff\xff\xff");
  EXPECT_EQ(loadGridFile(ppm).format, GridFormat::OmplPpm);

  const std::string native = write("native.yaml", "bounds: {min: [0, 0], max: [5, 5]}\n");
  EXPECT_FALSE(gridFormatOf(native).has_value());
  EXPECT_EQ(loadMap(native).bounds, (Rect{{0, 0}, {5, 5}}));

  expectError([&] { loadMap(write("q.scen", "version 1\n")); }, 0, "format", "is not a map");
  expectError([&] { loadMap(dir_.string() + "/tiny.pgm"); }, 0, "format", "load the ROS map_server .yaml");
}

TEST_F(GridFiles, AMissingImageIsReportedAtTheImageLineOfTheYaml) {
  const std::string y = write("lost.yaml",
                              "# a map\nimage: nowhere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  expectError([&] { loadMap(y); }, 2, "image", "nowhere.pgm: file not found", y);
}

TEST_F(GridFiles, SaveGridMapWritesEveryFormat) {
  const GridMap g = parseRosMapImage(parseRosMapYaml(kRosYaml, "t.yaml"), tinyP5(), "tiny.pgm");
  saveGridMap(g, GridFormat::RosMapServer, (dir_ / "out.yaml").string());
  EXPECT_TRUE(fs::exists(dir_ / "out.pgm"));
  EXPECT_EQ(loadGridFile((dir_ / "out.yaml").string()).grid.cells(), g.cells());
  saveGridMap(g, GridFormat::MovingAi, (dir_ / "out.map").string());
  EXPECT_EQ(blockedOf(loadGridFile((dir_ / "out.map").string()).grid), blockedOf(g));
  saveGridMap(g, GridFormat::OmplPpm, (dir_ / "out.ppm").string());
  EXPECT_EQ(blockedOf(loadGridFile((dir_ / "out.ppm").string()).grid), blockedOf(g));
}

}  // namespace
}  // namespace rbso
