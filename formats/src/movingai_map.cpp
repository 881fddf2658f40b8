// MovingAI benchmark maps (.map) and scenarios (.scen): https://movingai.com/benchmarks/formats.html

#include "rbso/core/error.hpp"
#include "rbso/formats/file_io.hpp"
#include "rbso/formats/grid_formats.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace rbso {
namespace {

using E = MapFormatError;

// The text as lines (without their "\n" or "\r\n"), numbered from 1.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }
  std::size_t remaining() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::vector<std::string_view> splitBlank(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isBlank(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !isBlank(s[i])) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::string_view trimRight(std::string_view s) {
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

// For messages: at most 40 characters of a line, control bytes as '?'.
std::string quoted(std::string_view s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (s.size() > 40) out += "...";
  return out + "'";
}

std::string charName(char ch) {
  const unsigned char c = static_cast<unsigned char>(ch);
  if (c >= 0x20 && c < 0x7f) return std::string("'") + ch + "'";
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", c);
  return std::string("byte ") + hex;
}

// A whole non-negative decimal integer (digits only), capped at limit + 1; -1 when it is not one.
long long parseCount(std::string_view s, long long limit) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string_view::npos) return -1;
  const std::size_t firstNonZero = s.find_first_not_of('0');
  if (firstNonZero == std::string_view::npos) return 0;
  s.remove_prefix(firstNonZero);
  if (s.size() > 18) return limit + 1;
  long long v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v > limit ? limit + 1 : v;
}

std::optional<CellState> cellOf(char c) {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      return CellState::Free;
    case '@':
    case 'O':
    case 'T':
    case 'W':
      return CellState::Occupied;
    default:
      return std::nullopt;
  }
}

}  // namespace

GridMap parseMovingAiMap(std::string_view text, const std::string& file) {
  Lines lines(text);
  std::string_view line;
  long long width = -1, height = -1;
  int widthLine = 0, heightLine = 0, mapLine = 0;
  bool first = true;
  while (lines.next(line)) {
    const std::vector<std::string_view> t = splitBlank(line);
    const int n = lines.number();
    if (t.empty()) continue;
    if (t[0] == "type") {
      if (!first) throw E({file, n}, "type", "the 'type' line must come first");
      if (t.size() != 2 || t[1] != "octile") {
        throw E({file, n}, "type",
                "unknown map type " + quoted(line.substr(std::min<std::size_t>(line.size(), 5))) +
                    " (expected 'type octile')");
      }
    } else if (t[0] == "height" || t[0] == "width") {
      const std::string key(t[0]);
      long long& v = key == "height" ? height : width;
      (key == "height" ? heightLine : widthLine) = n;
      if (v >= 0) throw E({file, n}, key, "given twice");
      const long long parsed = t.size() == 2 ? parseCount(t[1], GridMap::kMaxCells) : -1;
      if (parsed < 0)
        throw E({file, n}, key, "expected '" + key + " N' with a whole number N, got " + quoted(line));
      if (parsed == 0) throw E({file, n}, key, "must be at least 1");
      if (parsed > GridMap::kMaxCells) throw E({file, n}, key, "absurd: " + std::string(t[1]) + " cells");
      v = parsed;
    } else if (t[0] == "map" && t.size() == 1) {
      mapLine = n;
      break;
    } else {
      throw E({file, n}, "header",
              "unexpected line " + quoted(line) +
                  " (a MovingAI map starts with [type octile,] height H, width W, map)");
    }
    first = false;
  }
  if (mapLine == 0) throw E({file, lines.number()}, "map", "the file ends before the 'map' line");
  if (height < 0) throw E({file, mapLine}, "height", "missing before the 'map' line");
  if (width < 0) throw E({file, mapLine}, "width", "missing before the 'map' line");
  if (width * height > GridMap::kMaxCells) {
    throw E({file, std::max(widthLine, heightLine)}, "map",
            "absurd size: " + std::to_string(width) + " x " + std::to_string(height) +
                " cells exceed the limit of " + std::to_string(GridMap::kMaxCells));
  }
  const int w = static_cast<int>(width), h = static_cast<int>(height);
  // Rows are appended as they are read, never more than the file holds: a claimed size the file
  // cannot back allocates nothing beyond its own bytes.
  std::vector<CellState> cells;
  cells.reserve(
      std::min<std::size_t>(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), lines.remaining()));
  for (int y = 0; y < h; ++y) {
    if (!lines.next(line)) {
      throw E({file, lines.number()}, "map",
              "the file ends after " + std::to_string(y) + " of " + std::to_string(h) + " rows");
    }
    const std::string key = "row " + std::to_string(y);
    const std::string_view row = trimRight(line);
    if (row.size() != static_cast<std::size_t>(w)) {
      throw E({file, lines.number()}, key,
              "has " + std::to_string(row.size()) + " cells, expected width " + std::to_string(w));
    }
    for (int x = 0; x < w; ++x) {
      const std::optional<CellState> s = cellOf(row[static_cast<std::size_t>(x)]);
      if (!s) {
        throw E({file, lines.number()}, key,
                "unknown cell character " + charName(row[static_cast<std::size_t>(x)]) + " at column " +
                    std::to_string(x) + " (passable: . G S; blocked: @ O T W)");
      }
      cells.push_back(*s);
    }
  }
  while (lines.next(line)) {
    if (!trimRight(line).empty()) {
      throw E({file, lines.number()}, "map",
              "more rows than the height " + std::to_string(h) + ": " + quoted(line));
    }
  }
  return GridMap(w, h, std::move(cells));
}

std::vector<MovingAiScenEntry> parseMovingAiScen(std::string_view text, const std::string& file) {
  Lines lines(text);
  std::string_view line;
  bool versioned = false;
  while (lines.next(line)) {
    const std::vector<std::string_view> t = splitBlank(line);
    if (t.empty()) continue;
    if (t.size() != 2 || t[0] != "version" || (t[1] != "1" && t[1] != "1.0")) {
      throw E({file, lines.number()}, "version",
              "expected 'version 1' as the first line, got " + quoted(line));
    }
    versioned = true;
    break;
  }
  if (!versioned) throw E({file, 0}, "version", "the file is empty (expected 'version 1' and queries)");

  static const char* const kFields[] = {"bucket",  "map",    "width",  "height",        "start_x",
                                        "start_y", "goal_x", "goal_y", "optimal_length"};
  std::vector<MovingAiScenEntry> out;
  while (lines.next(line)) {
    const int n = lines.number();
    const std::string_view body = trimRight(line);
    if (body.find_first_not_of(" \t\r\v\f") == std::string_view::npos) continue;
    std::vector<std::string_view> f;
    if (body.find('\t') != std::string_view::npos) {
      for (std::size_t start = 0;;) {
        const std::size_t tab = body.find('\t', start);
        f.push_back(body.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
        if (tab == std::string_view::npos) break;
        start = tab + 1;
      }
    } else {
      f = splitBlank(body);
    }
    if (f.size() != 9) {
      throw E(
          {file, n}, "fields",
          "expected 9 fields (bucket map width height start_x start_y goal_x goal_y optimal_length), got " +
              std::to_string(f.size()));
    }
    MovingAiScenEntry e;
    e.line = n;
    auto integer = [&](int i, long long lo, long long hi) {
      const long long v = parseCount(f[static_cast<std::size_t>(i)], 1'000'000'000);
      if (v < 0)
        throw E({file, n}, kFields[i],
                "expected a whole number >= 0, got " + quoted(f[static_cast<std::size_t>(i)]));
      if (v < lo || v > hi) {
        throw E({file, n}, kFields[i],
                std::string(f[static_cast<std::size_t>(i)]) + " is outside " + std::to_string(lo) + ".." +
                    std::to_string(hi));
      }
      return static_cast<int>(v);
    };
    e.bucket = integer(0, 0, 1'000'000'000);
    if (f[1].empty()) throw E({file, n}, "map", "empty map name");
    e.map = std::string(f[1]);
    e.mapWidth = integer(2, 1, GridMap::kMaxCells);
    e.mapHeight = integer(3, 1, GridMap::kMaxCells);
    e.startX = integer(4, 0, e.mapWidth - 1);
    e.startY = integer(5, 0, e.mapHeight - 1);
    e.goalX = integer(6, 0, e.mapWidth - 1);
    e.goalY = integer(7, 0, e.mapHeight - 1);
    const std::string len(f[8]);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(len.c_str(), &end);
    if (len.empty() || end != len.c_str() + len.size() || errno == ERANGE || !std::isfinite(v) || v < 0.0) {
      throw E({file, n}, "optimal_length", "expected a finite number >= 0, got " + quoted(len));
    }
    e.optimalLength = v;
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<MovingAiScenEntry> loadMovingAiScen(const std::string& path) {
  return parseMovingAiScen(readTextFile(path, "scen", true), path);
}

}  // namespace rbso
