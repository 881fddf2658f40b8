// The corpus tests/data/bad-maps: every malformed grid map fails with its expected located message
// (expected.txt there), and nothing in the folder is left unchecked.

#include "rbso/core/error.hpp"
#include "rbso/formats/map_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace rbso {
namespace {

namespace fs = std::filesystem;

const fs::path kBad = fs::path(RBSO_SOURCE_DIR) / "tests/data/bad-maps";

struct Expectation {
  std::string map;       // file name in kBad
  std::string reported;  // the file the message names
  int line = 0;
  std::string key;
  std::string what;  // a part of the message after "<key>: "
};

std::vector<Expectation> corpus() {
  std::vector<Expectation> out;
  std::ifstream in(kBad / "expected.txt");
  std::string row;
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    const auto tab = row.find('\t');
    Expectation e;
    e.map = row.substr(0, tab);
    std::string rest = row.substr(tab + 1);
    e.reported = (kBad / e.map).string();
    if (!std::isdigit(static_cast<unsigned char>(rest[0]))) {  // "<image file>:<line>: ..."
      const auto colon = rest.find(':');
      e.reported = (kBad / rest.substr(0, colon)).string();
      rest = rest.substr(colon + 1);
    }
    const auto k = rest.find(": ");
    const auto w = rest.find(": ", k + 2);
    e.line = std::stoi(rest.substr(0, k));
    e.key = rest.substr(k + 2, w - k - 2);
    e.what = rest.substr(w + 2);
    out.push_back(e);
  }
  return out;
}

TEST(BadGridMaps, EveryFileFailsWithItsLocatedMessage) {
  const std::vector<Expectation> cases = corpus();
  ASSERT_GE(cases.size(), 40u);
  for (const Expectation& e : cases) {
    SCOPED_TRACE(e.map);
    try {
      loadMap((kBad / e.map).string());
      ADD_FAILURE() << e.map << " loaded";
    } catch (const MapFormatError& ex) {
      EXPECT_EQ(ex.where().file, e.reported) << ex.what();
      EXPECT_EQ(ex.where().line, e.line) << ex.what();
      EXPECT_EQ(ex.key(), e.key) << ex.what();
      EXPECT_NE(ex.what_only().find(e.what), std::string::npos) << "expected '" << e.what << "' in\n"
                                                                << ex.what();
      const std::string prefix = e.reported + ":" + std::to_string(e.line) + ": " + e.key + ": ";
      EXPECT_EQ(std::string(ex.what()).rfind(prefix, 0), 0u) << ex.what();
    }
  }
}

TEST(BadGridMaps, TheCorpusListsEveryMapInTheFolder) {
  std::set<std::string> listed, images;
  for (const Expectation& e : corpus()) {
    listed.insert(e.map);
    images.insert(fs::path(e.reported).filename().string());
  }
  for (const auto& entry : fs::directory_iterator(kBad)) {
    const std::string name = entry.path().filename().string();
    if (name == "expected.txt" || name == "good.pgm" || name == "empty-image.pgm") continue;
    EXPECT_TRUE(listed.count(name) || images.count(name)) << name << " is not in expected.txt";
  }
}

}  // namespace
}  // namespace rbso
