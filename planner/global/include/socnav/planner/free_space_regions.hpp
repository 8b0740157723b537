#pragma once
// Why a goal cannot be reached, in the map's own terms. The map's pixels are labelled twice by
// their 8-connected regions: the free space (free pixels, and specks the planner passes), and
// the space the robot's centre may take (the free space less the inflation by its radius). Two
// points in different free regions are disconnected: no free way joins them. In one free region
// but different robot regions, a passage narrower than the robot separates them. In one robot
// region, the robot fits all the way, and it is the planning grid's cells that do not: finer
// cells (planner.global_resolution_m) would find the way. Labelled once when a map is set
// (initialisation: the labels and the queue are on the heap, sized by the map).
#include <cstdint>
#include <vector>

#include "socnav/planner/obstacle_map.hpp"

namespace socnav::planner {

enum class Separation : std::uint8_t {
  kJoined,        // the robot fits all the way: the planning grid is what is missing
  kDisconnected,  // no free way joins the two points
  kNarrow,        // a free way joins them, but somewhere it is narrower than the robot
};
const char* to_string(Separation separation);

class FreeSpaceRegions {
 public:
  void label(const ObstacleMap& map);
  // What separates (x0, y0) from (x1, y1). A point in an obstacle or off the map is disconnected.
  Separation separation(double x0_m, double y0_m, double x1_m, double y1_m) const;

 private:
  static constexpr std::uint32_t kNone = 0;
  // The label of the pixel under (x, y), or of the nearest labelled pixel within a few pixels
  // (a robot a centimetre inside the inflation still belongs where it stands); kNone if none.
  std::uint32_t label_near(const std::vector<std::uint32_t>& label, double x_m, double y_m) const;

  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  double resolution_m_ = 1.0;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  std::vector<std::uint32_t> free_;   // regions of the free space
  std::vector<std::uint32_t> robot_;  // regions of the robot's centre
  std::vector<std::uint32_t> queue_;
};

}  // namespace socnav::planner
