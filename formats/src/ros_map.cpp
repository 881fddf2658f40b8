// ROS map_server maps: a YAML file of metadata and a PGM image (http://wiki.ros.org/map_server,
// nav2_map_server's map_io), read as docs/algorithm.md §9 describes.

#include "pnm_image.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/format.hpp"
#include "rbso/formats/file_io.hpp"
#include "rbso/formats/grid_formats.hpp"
#include "yaml_util.hpp"

#include <cmath>
#include <filesystem>

namespace rbso {
namespace {

using E = MapFormatError;
using detail::lineOf;
using detail::raise;

double unitInterval(const YAML::Node& node, const std::string& file, const std::string& key) {
  const double v = detail::real<E>(node, file, key);
  if (v < 0.0 || v > 1.0) raise<E>(file, node, key, "must lie in [0, 1], got " + node.Scalar());
  return v;
}

std::string scalarText(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) raise<E>(file, node, key, "expected a single value");
  return node.Scalar();
}

}  // namespace

RosMapYaml parseRosMapYaml(const std::string& yamlText, const std::string& file) {
  const YAML::Node root = detail::parseDocument<E>(yamlText, file);
  detail::checkKeys<E>(root, file, "",
                       {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode",
                        "treat_unknown_as", "map_type"});
  for (const char* key : {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    if (!root[key]) {
      throw E(
          {file, 0}, key,
          "missing (a ROS map YAML needs image, resolution, origin, negate, occupied_thresh, free_thresh)");
    }
  }
  RosMapYaml m;
  m.file = file;

  const YAML::Node image = root["image"];
  const std::string name = scalarText(image, file, "image");
  if (name.empty()) raise<E>(file, image, "image", "empty file name");
  m.imageLine = lineOf(image);
  const std::filesystem::path imagePath(name);
  m.image = imagePath.is_absolute() ? name : (std::filesystem::path(file).parent_path() / imagePath).string();

  const YAML::Node res = root["resolution"];
  m.resolution = detail::real<E>(res, file, "resolution");
  m.resolutionLine = lineOf(res);
  if (!(m.resolution > 0.0))
    raise<E>(file, res, "resolution", "must be > 0 (metres per pixel), got " + res.Scalar());

  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() != 3) raise<E>(file, origin, "origin", "expected [x, y, yaw]");
  m.origin = {detail::real<E>(origin[0], file, "origin"), detail::real<E>(origin[1], file, "origin")};
  const double yaw = detail::real<E>(origin[2], file, "origin");
  if (yaw != 0.0) {
    raise<E>(file, origin, "origin",
             "yaw " + origin[2].Scalar() +
                 " is not supported: rbso reads unrotated maps only (yaw 0); rotate the "
                 "image instead");
  }

  const YAML::Node negate = root["negate"];
  const std::string neg = scalarText(negate, file, "negate");
  if (neg == "0" || neg == "false" || neg == "False") {
    m.negate = false;
  } else if (neg == "1" || neg == "true" || neg == "True") {
    m.negate = true;
  } else {
    raise<E>(file, negate, "negate", "expected 0 or 1, got '" + neg + "'");
  }

  m.occupiedThresh = unitInterval(root["occupied_thresh"], file, "occupied_thresh");
  m.freeThresh = unitInterval(root["free_thresh"], file, "free_thresh");
  if (!(m.freeThresh < m.occupiedThresh)) {
    raise<E>(file, root["free_thresh"], "free_thresh",
             "crossed thresholds: free_thresh " + root["free_thresh"].Scalar() +
                 " must be below occupied_thresh " + root["occupied_thresh"].Scalar());
  }

  if (const YAML::Node mode = root["mode"]) {
    const std::string v = scalarText(mode, file, "mode");
    if (v == "trinary")
      m.mode = RosMapMode::Trinary;
    else if (v == "scale")
      m.mode = RosMapMode::Scale;
    else if (v == "raw")
      m.mode = RosMapMode::Raw;
    else
      raise<E>(file, mode, "mode", "unknown mode '" + v + "' (known: trinary, scale, raw)");
  }
  if (const YAML::Node u = root["treat_unknown_as"]) {
    const std::string v = scalarText(u, file, "treat_unknown_as");
    if (v == "occupied")
      m.unknownFree = false;
    else if (v == "free")
      m.unknownFree = true;
    else
      raise<E>(file, u, "treat_unknown_as", "expected occupied or free, got '" + v + "'");
  }
  if (const YAML::Node t = root["map_type"]) scalarText(t, file, "map_type");  // accepted, ignored
  return m;
}

GridMap parseRosMapImage(const RosMapYaml& meta, std::string_view image, const std::string& imageFile) {
  const detail::PnmHeader h = detail::readPnmHeader(image, imageFile, "52", "a PGM image");
  // One state per possible sample value: the thresholds are applied once per value, not per pixel.
  const int maxval = h.maxval;
  std::vector<CellState> table(static_cast<std::size_t>(maxval) + 1);
  for (int v = 0; v <= maxval; ++v) {
    CellState s = CellState::Unknown;
    if (meta.mode == RosMapMode::Raw) {
      const double percent = std::round(v * 255.0 / maxval);  // nav2: round(shade * 255)
      if (percent <= 100.0) {
        const double p = percent / 100.0;
        s = p > meta.occupiedThresh ? CellState::Occupied
            : p < meta.freeThresh   ? CellState::Free
                                    : CellState::Unknown;
      }
    } else {
      const double p =
          meta.negate ? static_cast<double>(v) / maxval : static_cast<double>(maxval - v) / maxval;
      if (p > meta.occupiedThresh) {
        s = CellState::Occupied;
      } else if (p < meta.freeThresh) {
        s = CellState::Free;
      } else if (meta.mode == RosMapMode::Scale) {
        const double scaled =
            std::rint((p - meta.freeThresh) / (meta.occupiedThresh - meta.freeThresh) * 100.0);
        s = scaled <= 0.0 ? CellState::Free : scaled >= 100.0 ? CellState::Occupied : CellState::Unknown;
      }
    }
    table[static_cast<std::size_t>(v)] = s;
  }
  std::vector<CellState> cells =
      detail::decodePnm(image, h, imageFile, [&](const std::uint16_t* px) { return table[px[0]]; });
  try {
    return GridMap(h.width, h.height, std::move(cells), meta.resolution, meta.origin, meta.unknownFree);
  } catch (const GeometryError& ex) {
    throw E({meta.file, meta.resolutionLine}, "resolution", ex.what());
  }
}

GridFile loadRosMap(const std::string& yamlPath) {
  const RosMapYaml meta = parseRosMapYaml(readTextFile(yamlPath, "map", true), yamlPath);
  std::string bytes;
  try {
    bytes = detail::readBinaryFile(meta.image, "image");
  } catch (const MapFormatError& ex) {
    throw E({yamlPath, meta.imageLine}, "image", meta.image + ": " + ex.what_only());
  }
  return GridFile{GridFormat::RosMapServer, toValidUtf8(std::filesystem::path(yamlPath).stem().string()),
                  meta.image, parseRosMapImage(meta, bytes, meta.image)};
}

}  // namespace rbso
