#pragma once
// The metadata of a ROS map_server map (the YAML file beside the image), as map_server defines it:
// http://wiki.ros.org/map_server (YAML format) and nav2_map_server's map_io.
#include <cstddef>
#include <string_view>

#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::planner {

enum class MapMode : unsigned char {
  kTrinary,  // free, occupied or unknown (the default)
  kScale,    // grey levels between the thresholds scale to occupancy probabilities
  kRaw,      // pixel values are occupancy values
};

struct MapMetadata {
  hal::FixedString<512> image;  // as written in the file
  double resolution_m = 0.0;    // metres per pixel
  double origin_x_m = 0.0;      // world pose of the lower-left pixel
  double origin_y_m = 0.0;
  double origin_yaw_rad = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

// Parses the text of a map YAML file. The format is a flat mapping of the keys above (plus
// `origin: [x, y, yaw]`); `image`, `resolution`, `origin`, `negate`, `occupied_thresh` and
// `free_thresh` are required, as map_server requires them. Errors name `origin_name`, the line
// and the field. Keys map_server does not know are errors too: a typo must not go unnoticed.
hal::Result<MapMetadata> parse_map_metadata(std::string_view text, const char* origin_name);

}  // namespace socnav::planner
