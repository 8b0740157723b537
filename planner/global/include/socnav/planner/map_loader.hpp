#pragma once
// Loads a ROS map_server map (YAML + PGM) into the obstacle map, inflated by the robot's radius,
// and the planning grid resampled from it. Initialisation only: it reads files and uses the heap
// for the decoded image.
#include <cstdint>

#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/hsr.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/planner/map_metadata.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner {

struct MapLoadOptions {
  // The global planning grid's cells (the map's pixels when those are coarser).
  double planning_resolution_m = 0.75;
  double robot_radius_m = hal::hsr::kBaseRadiusM;
  std::uint32_t speck_max_pixels = 0;  // see ObstacleMap::inflate
};

struct LoadedMap {
  MapMetadata metadata;
  hal::FixedString<512> image_path;   // the file actually read
  bool image_path_rewritten = false;  // the YAML's path did not exist; the file beside it was read
  std::uint32_t width = 0;            // pixels
  std::uint32_t height = 0;
  std::uint32_t occupied_pixels = 0;
  std::uint32_t unknown_pixels = 0;
  // Pixels of 205, the grey map_saver writes for unknown space, that the thresholds made free
  // (map_server's rule when free_thresh is above 50/255): the map's unknown space is then
  // planned through.
  std::uint32_t unknown_grey_read_free = 0;
  // The specks not planned round (MapLoadOptions::speck_max_pixels) and their pixels.
  std::uint32_t speck_max_pixels = 0;
  std::uint32_t specks = 0;
  std::uint32_t speck_pixels = 0;
};

// The map for its user in one line: the image, its size in pixels and metres, and its shares of
// free, occupied and unknown pixels; then a warning when unknown grey was read as free.
hal::FixedString<1024> describe_map(const LoadedMap& loaded);

// Pixel states of a map_server image by its metadata (map_server's rules: p = (255 - v) / 255,
// or v / 255 when negate; p > occupied_thresh occupied, p < free_thresh free; in between unknown
// in trinary mode, occupied from the middle of the band up in scale mode; raw: the value itself).
// `states` gets width * height PixelStates, row 0 at the bottom.
void classify_pixels(const MapMetadata& metadata, std::uint32_t max_value,
                     const std::uint16_t* top_down_pixels, std::uint32_t width,
                     std::uint32_t height, std::uint8_t* states);

hal::Result<LoadedMap> load_map(const char* yaml_path, const MapLoadOptions& options,
                                ObstacleMap& map, PlanningGrid& grid);

}  // namespace socnav::planner
