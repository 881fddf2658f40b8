#pragma once
/// @file
/// Readers and writers of the grid map formats of docs/algorithm.md §9: ROS map_server (YAML + PGM),
/// MovingAI `.map` (and its `.scen` queries) and OMPL's PPM mazes. Each reader has a from-memory entry
/// point (used by the fuzz targets) and a from-file one. loadMap() (map_io.hpp) dispatches to them,
/// so a grid map works wherever a map is accepted; use loadGridFile() to keep the grid itself.
///
/// Every error is a MapFormatError "<file>:<line>: <key>: <what>": for text formats the line of the
/// offending header or row; for images the header line, or 0 for the pixel data as a whole. Claimed
/// sizes are checked (against GridMap::kMaxCells and against the bytes actually present) before
/// anything is allocated for them. All functions are thread-safe (no shared state).

#include "rbso/formats/grid_map.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rbso {

/// The grid formats.
enum class GridFormat { RosMapServer, MovingAi, OmplPpm };

/// "ros", "movingai" or "ppm" (the `format` of `rbso map info`).
std::string formatName(GridFormat format);

/// A grid map file as read.
struct GridFile {
  GridFormat format = GridFormat::MovingAi;
  std::string name;   ///< the file's stem
  std::string image;  ///< ROS: the image file, resolved against the YAML's folder; else empty
  GridMap grid;       ///< the cells (the source of truth; GridMap::toWorld() gives the World)
};

/// The grid format of `path`, from its extension (`.map`, `.ppm`) or, for `.yaml` / `.yml`, from its
/// content (a top-level `image` key: ROS map_server). std::nullopt for anything else (native YAML,
/// `.scen`, unknown extensions, unreadable or non-YAML files: loadMap() then says what is wrong).
std::optional<GridFormat> gridFormatOf(const std::string& path);

/// Reads a grid map of the format gridFormatOf(path) names.
/// @throws MapFormatError as the readers below, or when `path` is not a grid map file.
GridFile loadGridFile(const std::string& path);

// --- ROS map_server ---------------------------------------------------------------------------

/// How pixel values become occupancy (ROS map_server `mode`).
enum class RosMapMode { Trinary, Scale, Raw };

/// The keys of a ROS map_server YAML file.
///   image: the PGM (P5 or P2, 8 or 16 bit), relative to the YAML's folder unless absolute.
///   resolution: metres per pixel, finite, > 0.
///   origin: [x, y, yaw], the pose of the lower-left pixel, metres / radians; yaw must be 0 (rotated
///     maps are refused: rotate the image instead).
///   negate: 0 / 1 (or false / true): 1 means white is occupied.
///   occupied_thresh, free_thresh: in [0, 1], free_thresh < occupied_thresh.
///   mode: trinary (default), scale or raw.
///   treat_unknown_as: occupied (default) or free: where unknown cells go (an rbso extension).
///   map_type: accepted and ignored (map savers write it).
/// Occupancy of a pixel v with maxval M: p = (M - v) / M, or v / M with negate. trinary: occupied
/// when p > occupied_thresh, free when p < free_thresh, else unknown. scale: the same, except that a
/// value between the thresholds that nav2 would round to 0 or 100 is free or occupied (intermediate
/// grey values are unknown for a binary world). raw: the pixel is the occupancy in percent
/// (v * 255 / M rounded; negate ignored, as in nav2): free when below free_thresh * 100, occupied
/// above occupied_thresh * 100, unknown otherwise and above 100.
struct RosMapYaml {
  std::string file;              ///< the YAML file (for messages)
  std::string image;             ///< resolved path of the image
  int imageLine = 0;             ///< line of the `image` key, for messages about the image file
  int resolutionLine = 0;        ///< line of the `resolution` key
  double resolution = 1.0;       ///< metres per pixel, > 0
  Vec2 origin = Vec2::Zero();    ///< lower-left corner of the lower-left pixel, metres
  bool negate = false;           ///< white is occupied
  double occupiedThresh = 0.65;  ///< in [0, 1], > freeThresh
  double freeThresh = 0.196;     ///< in [0, 1]
  RosMapMode mode = RosMapMode::Trinary;
  bool unknownFree = false;  ///< treat_unknown_as: free
};

/// Parses a ROS map_server YAML text; `file` names it in messages and anchors a relative image path.
/// @throws MapFormatError for bad YAML, a missing or unknown key, a value of the wrong type or out
/// of range, crossed thresholds, a non-zero yaw.
RosMapYaml parseRosMapYaml(const std::string& yamlText, const std::string& file);

/// The grid of a ROS map: the PGM bytes `image` (named `imageFile` in messages) read with `meta`.
/// @throws MapFormatError for a bad or truncated PGM (wrong magic, zero or absurd size, maxval
/// outside 1..65535, a sample above maxval, too few bytes).
GridMap parseRosMapImage(const RosMapYaml& meta, std::string_view image, const std::string& imageFile);

/// Reads a ROS map: the YAML, then its image.
/// @throws MapFormatError as above; a missing image is reported at the YAML's `image` line.
GridFile loadRosMap(const std::string& yamlPath);

// --- MovingAI -----------------------------------------------------------------------------------

/// Parses a MovingAI `.map` text: an optional `type octile` line, `height H` and `width W` (either
/// order), `map`, then H rows of W cells. Passable: `.` `G` `S`; blocked: `@` `O` `T` `W`. The grid
/// has resolution 1 and origin (0, 0): cell (x, y) covers [x, x+1] x [H-1-y, H-y]. Lines may end in
/// CR LF; blank lines after the last row are ignored.
/// @throws MapFormatError at the line of a bad header, a row of the wrong length (key `row <y>`, y
/// counted from 0 at the top), an unknown cell character, missing or extra rows.
GridMap parseMovingAiMap(std::string_view text, const std::string& file);

/// One query of a MovingAI `.scen` file.
struct MovingAiScenEntry {
  int line = 0;    ///< 1-based line in the file
  int bucket = 0;  ///< >= 0
  std::string map;
  int mapWidth = 0, mapHeight = 0;
  int startX = 0, startY = 0;  ///< column and row of the start cell, (0, 0) top-left
  int goalX = 0, goalY = 0;
  double optimalLength = 0.0;  ///< 8-connected (octile) shortest path between the cell centres
};

/// Parses a `.scen` text: `version 1` (or `version 1.0`), then lines of
/// `bucket map width height start_x start_y goal_x goal_y optimal_length` separated by tabs (or, in a
/// line without tabs, by spaces). Blank lines are skipped.
/// @throws MapFormatError naming the line and field of a bad entry (a coordinate outside the stated
/// map size, a negative or non-finite length, a missing or extra field).
std::vector<MovingAiScenEntry> parseMovingAiScen(std::string_view text, const std::string& file);

/// Reads a `.scen` file.
/// @throws MapFormatError as parseMovingAiScen(), or for an unreadable file.
std::vector<MovingAiScenEntry> loadMovingAiScen(const std::string& path);

// --- OMPL PPM ---------------------------------------------------------------------------------

/// Parses a PPM image (P6, or the plain P3) as an OMPL maze: a pixel is free when every channel is
/// light, above 127/255 of maxval (OMPL's test is > 127 at maxval 255). Resolution 1, origin (0, 0),
/// the first row at the top, as for MovingAI (OMPL's demos use y = row, i.e. y down: their (x, y) is
/// our (x, H - y)).
/// @throws MapFormatError for a bad or truncated image.
GridMap parseOmplPpm(std::string_view bytes, const std::string& file);

// --- Writers ----------------------------------------------------------------------------------

/// The grid as a MovingAI map: `.` for free cells, `@` for blocked ones (resolution and origin are
/// not part of the format).
std::string movingAiMapText(const GridMap& grid);

/// The grid as an 8-bit binary PGM in ROS map_saver's shades: free 254, occupied 0, unknown 205.
std::string rosPgmBytes(const GridMap& grid);

/// The ROS map_server YAML for rosPgmBytes() saved as `imageName` (trinary, negate 0,
/// occupied_thresh 0.65, free_thresh 0.196, the grid's resolution and origin, treat_unknown_as).
std::string rosMapYamlText(const GridMap& grid, const std::string& imageName);

/// The grid as a binary PPM (P6): white free, black blocked.
std::string omplPpmBytes(const GridMap& grid);

/// Writes the grid in `format` to `path` (atomically). For ROS, `path` is the YAML and the image is
/// written beside it with the same stem and `.pgm`.
/// @throws Error when a file cannot be written.
void saveGridMap(const GridMap& grid, GridFormat format, const std::string& path);

}  // namespace rbso
