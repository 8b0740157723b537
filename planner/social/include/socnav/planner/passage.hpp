#pragma once
// Whether the base stands in a passage: a doorway, a gap in a wall, a corridor too narrow for a
// person to pass a base that stands in it. A base that stops there is in the way of everyone who
// walks through, and an unaware walker does not yield: in the social-force scenario seven of
// twelve contacts in 20 runs were walkers reaching a base that stood in the one gap of the wall
// (1.5 m wide), where it spent a fifth of its time. People do not wait in a doorway; they wait
// before it, or go through and out of it.
#include "socnav/planner/obstacle_map.hpp"

namespace socnav::planner {

// The free width of the map across `heading_rad` through (x, y): how far one can go either way,
// square to the heading, before a mapped obstacle (or the map's edge), at most `max_m` in all.
double free_width_across(const ObstacleMap& map, double x_m, double y_m, double heading_rad,
                         double max_m);

// Whether the base at (x, y), heading `heading_rad`, is in or within `reach_m` (along its heading,
// either way) of a passage narrower than `width_m`.
bool in_passage(const ObstacleMap& map, double x_m, double y_m, double heading_rad, double width_m,
                double reach_m);

}  // namespace socnav::planner
