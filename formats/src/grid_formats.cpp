// Grid formats: dispatch by file, OMPL's PPM mazes, and the writers.

#include "rbso/formats/grid_formats.hpp"

#include "pnm_image.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/format.hpp"
#include "rbso/formats/file_io.hpp"
#include "yaml_util.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

namespace rbso {
namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string netpbmHeader(char magic, const GridMap& g) {
  return std::string("P") + magic + "\n# written by rbso\n" + std::to_string(g.width()) + " " +
         std::to_string(g.height()) + "\n255\n";
}

}  // namespace

std::string formatName(GridFormat format) {
  switch (format) {
    case GridFormat::RosMapServer:
      return "ros";
    case GridFormat::MovingAi:
      return "movingai";
    case GridFormat::OmplPpm:
      return "ppm";
  }
  return "unknown";
}

std::optional<GridFormat> gridFormatOf(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".map") return GridFormat::MovingAi;
  if (ext == ".ppm") return GridFormat::OmplPpm;
  if (ext != ".yaml" && ext != ".yml") return std::nullopt;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  if (fs::file_size(path, ec) > detail::kMaxYamlBytes || ec) return std::nullopt;  // the reader refuses it
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (root.IsMap() && root["image"]) return GridFormat::RosMapServer;
  } catch (const std::exception&) {  // not YAML: the native reader says what is wrong
  }
  return std::nullopt;
}

GridFile loadGridFile(const std::string& path) {
  const std::optional<GridFormat> format = gridFormatOf(path);
  if (!format)
    throw MapFormatError({path, 0}, "format",
                         "not a grid map (.map, .ppm, or a ROS .yaml with an image key)");
  const std::string stem = toValidUtf8(fs::path(path).stem().string());
  switch (*format) {
    case GridFormat::RosMapServer:
      return loadRosMap(path);
    case GridFormat::MovingAi:
      return GridFile{*format, stem, "", parseMovingAiMap(readTextFile(path, "map", true), path)};
    case GridFormat::OmplPpm:
      return GridFile{*format, stem, "", parseOmplPpm(detail::readBinaryFile(path, "map"), path)};
  }
  throw MapFormatError({path, 0}, "format", "unknown grid format");
}

GridMap parseOmplPpm(std::string_view bytes, const std::string& file) {
  const detail::PnmHeader h = detail::readPnmHeader(bytes, file, "63", "a PPM image");
  const std::uint32_t maxval = static_cast<std::uint32_t>(h.maxval);
  // Light: v / maxval > 127 / 255 on every channel, in integers.
  auto light = [&](std::uint16_t v) { return 255u * v > 127u * maxval; };
  std::vector<CellState> cells = detail::decodePnm(bytes, h, file, [&](const std::uint16_t* px) {
    return light(px[0]) && light(px[1]) && light(px[2]) ? CellState::Free : CellState::Occupied;
  });
  return GridMap(h.width, h.height, std::move(cells));
}

std::string movingAiMapText(const GridMap& g) {
  std::string out = "type octile\nheight " + std::to_string(g.height()) + "\nwidth " +
                    std::to_string(g.width()) + "\nmap\n";
  out.reserve(out.size() + static_cast<std::size_t>(g.width() + 1) * static_cast<std::size_t>(g.height()));
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) out += g.blocked(col, row) ? '@' : '.';
    out += '\n';
  }
  return out;
}

std::string rosPgmBytes(const GridMap& g) {
  std::string out = netpbmHeader('5', g);
  out.reserve(out.size() + g.cells().size());
  for (CellState s : g.cells()) {
    out += static_cast<char>(s == CellState::Free ? 254 : s == CellState::Occupied ? 0 : 205);
  }
  return out;
}

std::string rosMapYamlText(const GridMap& g, const std::string& imageName) {
  YAML::Emitter name;  // quotes a file name YAML would misread
  name << imageName;
  std::string out = "image: " + std::string(name.c_str()) +
                    "\nmode: trinary\nresolution: " + num(g.resolution()) + "\norigin: [" +
                    num(g.origin().x()) + ", " + num(g.origin().y()) +
                    ", 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (g.unknownFree()) out += "treat_unknown_as: free\n";
  return out;
}

std::string omplPpmBytes(const GridMap& g) {
  std::string out = netpbmHeader('6', g);
  out.reserve(out.size() + 3 * g.cells().size());
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) out.append(3, static_cast<char>(g.blocked(col, row) ? 0 : 255));
  }
  return out;
}

void saveGridMap(const GridMap& grid, GridFormat format, const std::string& path) {
  switch (format) {
    case GridFormat::MovingAi:
      writeFileAtomically(path, movingAiMapText(grid));
      return;
    case GridFormat::OmplPpm:
      writeFileAtomically(path, omplPpmBytes(grid));
      return;
    case GridFormat::RosMapServer: {
      const fs::path yaml(path);
      const std::string image = yaml.stem().string() + ".pgm";
      writeFileAtomically((yaml.parent_path() / image).string(), rosPgmBytes(grid));
      writeFileAtomically(path, rosMapYamlText(grid, image));
      return;
    }
  }
}

}  // namespace rbso
