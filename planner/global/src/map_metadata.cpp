#include "socnav/planner/map_metadata.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace socnav::planner {
namespace {

using hal::Error;
using hal::ErrorCode;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// Removes a comment: a '#' at the start or after white space, outside quotes.
std::string_view strip_comment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

bool parse_number(std::string_view text, double& out) {
  char buffer[64];
  if (text.empty() || text.size() >= sizeof buffer) return false;
  std::memcpy(buffer, text.data(), text.size());
  buffer[text.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  out = std::strtod(buffer, &end);
  return *end == '\0' && errno != ERANGE && std::isfinite(out);
}

struct Field {
  const char* name;
  bool required;
  bool seen;
};

}  // namespace

hal::Result<MapMetadata> parse_map_metadata(std::string_view text, const char* name) {
  MapMetadata m;
  Field fields[] = {
      {"image", true, false},  {"resolution", true, false},      {"origin", true, false},
      {"negate", true, false}, {"occupied_thresh", true, false}, {"free_thresh", true, false},
      {"mode", false, false}};
  int line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    line = trim(strip_comment(line));
    if (line.empty() || line == "---") continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) {
      return Error::make(ErrorCode::kParseError, "%s:%d: expected 'key: value', found '%.*s'", name,
                         line_no, static_cast<int>(line.size()), line.data());
    }
    const std::string_view key = trim(line.substr(0, colon));
    std::string_view value = trim(line.substr(colon + 1));
    Field* field = nullptr;
    for (Field& f : fields) {
      if (key == f.name) field = &f;
    }
    if (field == nullptr) {
      return Error::make(ErrorCode::kParseError,
                         "%s:%d: unknown key '%.*s' (a map YAML has image, resolution, origin, "
                         "negate, occupied_thresh, free_thresh, mode)",
                         name, line_no, static_cast<int>(key.size()), key.data());
    }
    if (field->seen) {
      return Error::make(ErrorCode::kParseError, "%s:%d: '%s' given twice", name, line_no,
                         field->name);
    }
    field->seen = true;
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') &&
        value.back() == value.front()) {
      value = value.substr(1, value.size() - 2);
    }

    const auto bad = [&](const char* expected) {
      return Error::make(ErrorCode::kParseError, "%s:%d: %s: '%.*s' is not %s", name, line_no,
                         field->name, static_cast<int>(value.size()), value.data(), expected);
    };
    if (key == "image") {
      if (value.empty()) return bad("a file name");
      if (!m.image.assign(value)) return bad("a path of at most 511 characters");
    } else if (key == "resolution") {
      if (!parse_number(value, m.resolution_m) || m.resolution_m <= 0.0) {
        return bad("a positive number of metres per pixel");
      }
    } else if (key == "origin") {
      if (value.size() < 2 || value.front() != '[' || value.back() != ']') {
        return bad("a list [x, y, yaw]");
      }
      std::string_view items = value.substr(1, value.size() - 2);
      double xyz[3];
      int count = 0;
      while (!items.empty() || count == 0) {
        const std::size_t comma = items.find(',');
        const std::string_view item = trim(items.substr(0, comma));
        if (count == 3 || !parse_number(item, xyz[count]))
          return bad("a list of three numbers [x, y, yaw]");
        ++count;
        if (comma == std::string_view::npos) break;
        items = items.substr(comma + 1);
      }
      if (count != 3) return bad("a list of three numbers [x, y, yaw]");
      m.origin_x_m = xyz[0];
      m.origin_y_m = xyz[1];
      m.origin_yaw_rad = xyz[2];
    } else if (key == "negate") {
      if (value == "0" || value == "false") {
        m.negate = false;
      } else if (value == "1" || value == "true") {
        m.negate = true;
      } else {
        return bad("0 or 1");
      }
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      double v = 0.0;
      if (!parse_number(value, v) || v < 0.0 || v > 1.0) return bad("a probability from 0 to 1");
      (key == "occupied_thresh" ? m.occupied_thresh : m.free_thresh) = v;
    } else if (key == "mode") {
      if (value == "trinary") {
        m.mode = MapMode::kTrinary;
      } else if (value == "scale") {
        m.mode = MapMode::kScale;
      } else if (value == "raw") {
        m.mode = MapMode::kRaw;
      } else {
        return bad("trinary, scale or raw");
      }
    }
  }
  for (const Field& f : fields) {
    if (f.required && !f.seen) {
      return Error::make(ErrorCode::kParseError, "%s: the required key '%s' is missing", name,
                         f.name);
    }
  }
  if (m.free_thresh >= m.occupied_thresh) {
    return Error::make(ErrorCode::kParseError,
                       "%s: free_thresh %g must be below occupied_thresh %g", name, m.free_thresh,
                       m.occupied_thresh);
  }
  return m;
}

}  // namespace socnav::planner
