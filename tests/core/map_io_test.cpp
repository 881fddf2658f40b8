#include "rbso/core/error.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/formats/map_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace rbso {
namespace {

const char* kMap = R"(name: sample
bounds: {min: [0, 0], max: [200, 100]}
obstacles:
  - rect: {min: [10, 10], max: [20, 30]}
  - polygon: [[50, 50], [60, 52], [54, 60]]
  - circle: {center: [150, 50], radius: 12.5}
targets: [[100, 90]]
robot_starts: [[5, 5], [195, 95]]
)";

TEST(MapIo, ParsesEveryShapeKind) {
  const World w = parseMap(kMap, "sample.yaml");
  EXPECT_EQ(w.name, "sample");
  EXPECT_EQ(w.bounds, (Rect{{0, 0}, {200, 100}}));
  ASSERT_EQ(w.obstacles.size(), 3u);
  EXPECT_EQ(std::get<Rect>(w.obstacles[0]), (Rect{{10, 10}, {20, 30}}));
  EXPECT_EQ(std::get<Polygon>(w.obstacles[1]).vertices().size(), 3u);
  EXPECT_EQ(std::get<Circle>(w.obstacles[2]), (Circle{{150, 50}, 12.5}));
  EXPECT_EQ(w.targets.size(), 1u);
  EXPECT_EQ(w.robotStarts.size(), 2u);
}

TEST(MapIo, DefaultsApplyToMissingKeysButBoundsAreRequired) {
  const World w = parseMap("bounds: {min: [0, 0], max: [10, 20]}\n", "dir/plain.yaml");
  EXPECT_EQ(w.name, "plain");
  EXPECT_EQ(w.bounds, (Rect{{0, 0}, {10, 20}}));
  EXPECT_TRUE(w.obstacles.empty());
  // Without bounds the map used to become [0, 0]-[1000, 1000] silently.
  EXPECT_THROW(parseMap("obstacles: []\n", "dir/plain.yaml"), MapFormatError);
}

TEST(MapIo, WriteThenReadRoundTripsExactly) {
  Rng rng(3);
  RectMapSpec spec;
  spec.count = 15;
  World w = generateRectMap(spec, rng);
  w.name = "round: trip";  // needs quoting in YAML
  w.obstacles.push_back(Circle{{1.0 / 3.0, 2.0 / 7.0}, 0.1});
  w.obstacles.push_back(Polygon({{900.125, 900}, {990, 910.5}, {950, 990}, {940, 940}}));
  w.targets = {{0.1 + 0.2, 500}};
  const World back = parseMap(mapToYaml(w), "rt.yaml");
  EXPECT_EQ(back.name, w.name);
  EXPECT_EQ(back.bounds, w.bounds);
  ASSERT_EQ(back.obstacles.size(), w.obstacles.size());
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) EXPECT_TRUE(back.obstacles[i] == w.obstacles[i]) << i;
  EXPECT_EQ(back.targets, w.targets);
}

TEST(MapIo, SaveIsAtomicAndLoadable) {
  const auto dir = std::filesystem::temp_directory_path() / "rbso_map_io_test";
  std::filesystem::create_directories(dir);
  const World w = parseMap(kMap, "sample.yaml");
  const std::string path = (dir / "saved.yaml").string();
  saveMap(w, path);
  const World back = loadMap(path);
  EXPECT_EQ(back.obstacles.size(), 3u);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left";
  }
  std::filesystem::remove_all(dir);
}

TEST(MapIo, ErrorsNameFileLineAndKey) {
  try {
    parseMap("bounds: {min: [0, 0], max: [10, 10]}\nobstacles:\n  - rect: {min: [1, 1], max: [0, 2]}\n",
             "m.yaml");
    FAIL() << "no error";
  } catch (const MapFormatError& e) {
    EXPECT_EQ(e.where().file, "m.yaml");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.key(), "obstacles[0].rect");
    EXPECT_EQ(std::string(e.what()).rfind("m.yaml:3: obstacles[0].rect: ", 0), 0u) << e.what();
  }
}

TEST(MapIo, MissingFileAndUnsupportedFormatAreRefused) {
  EXPECT_THROW(loadMap("/nonexistent/x.yaml"), MapFormatError);
  EXPECT_THROW(loadMap("/nonexistent/x.png"), MapFormatError);
}

}  // namespace
}  // namespace rbso
