#include "socnav/planner/map_loader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "socnav/hal/random.hpp"
#include "socnav/planner/grid_path.hpp"
#include "socnav/planner/mdp_planner.hpp"
#include "socnav/planner/path_smoother.hpp"

namespace socnav::planner {
namespace {

const std::string kMaps = std::string(SOCNAV_SOURCE_DIR) + "/tests/data/maps/";

struct Loaded {
  std::unique_ptr<ObstacleMap> map = std::make_unique<ObstacleMap>();
  std::unique_ptr<PlanningGrid> grid = std::make_unique<PlanningGrid>();
};

TEST(MapLoader, LoadsTheSharedMaps) {
  for (const char* name : {"tb3_sandbox", "depot", "willow-2010-02-18-0.10", "map_office_raw"}) {
    Loaded l;
    auto r = load_map((kMaps + name + ".yaml").c_str(), MapLoadOptions{}, *l.map, *l.grid);
    ASSERT_TRUE(r) << r.error().message.c_str();
    EXPECT_GT(r.value().occupied_pixels, 100u) << name;
    EXPECT_GT(l.grid->width(), 10u);
    // The planning grid covers the image.
    EXPECT_GE(l.grid->width() * 0.75, l.map->width() * l.map->resolution_m() - 1e-9);
  }
}

TEST(MapLoader, FindsAnImageWhosePathWasWrittenOnAnotherMachine) {
  Loaded l;
  auto r = load_map((kMaps + "map_office_raw.yaml").c_str(), MapLoadOptions{}, *l.map, *l.grid);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r.value().image_path_rewritten);
  EXPECT_NE(r.value().image_path.view().find("tests/data/maps/map_office_raw.pgm"),
            std::string_view::npos);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(MapLoader, SaysWhatIsWrongWithABrokenMap) {
  Loaded l;
  const auto error = [&](const std::string& yaml_path) {
    auto r = load_map(yaml_path.c_str(), MapLoadOptions{}, *l.map, *l.grid);
    EXPECT_FALSE(r);
    return r ? std::string() : std::string(r.error().message.view());
  };
  EXPECT_NE(error("/nonexistent/map.yaml").find("cannot read"), std::string::npos);
  const std::string head =
      "resolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  EXPECT_NE(error(write_temp("noimage.yaml", head + "image: missing.pgm\n")).find("cannot read"),
            std::string::npos);
  write_temp("truncated.pgm", "P5 10 10 255\n\x01\x02");
  EXPECT_NE(error(write_temp("trunc.yaml", head + "image: truncated.pgm\n")).find("truncated"),
            std::string::npos);
  write_temp("tiny.pgm", std::string("P5 2 2 255\n") + std::string(4, '\xfe'));
  EXPECT_NE(error(write_temp("rot.yaml",
                             "image: tiny.pgm\nresolution: 0.05\norigin: [0, 0, 0.5]\n"
                             "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"))
                .find("yaw"),
            std::string::npos);
  EXPECT_NE(error(write_temp("bad.yaml", head + "image: tiny.pgm\nmode: fuzzy\n")).find("mode"),
            std::string::npos);
}

TEST(MapLoader, DescribesTheMapsSharesAndWarnsWhenUnknownGreyIsReadFree) {
  // 4 x 2: a row of black, white, unknown grey, white over a row of four whites.
  write_temp("shares.pgm", std::string("P5 4 2 255\n") + std::string("\x00\xfe\xcd\xfe", 4) +
                               std::string(4, '\xfe'));
  const std::string head =
      "image: shares.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\n";
  Loaded l;
  auto strict = load_map(write_temp("shares.yaml", head + "free_thresh: 0.196\n").c_str(),
                         MapLoadOptions{.planning_resolution_m = 1.0}, *l.map, *l.grid);
  ASSERT_TRUE(strict) << strict.error().message.c_str();
  EXPECT_EQ(strict.value().width, 4u);
  EXPECT_EQ(strict.value().unknown_grey_read_free, 0u);
  const std::string line(describe_map(strict.value()).view());
  EXPECT_NE(line.find("4x2 pixels of 0.500 m (2.0 x 1.0 m): 75.0 % free, 12.5 % occupied, 12.5 % "
                      "unknown"),
            std::string::npos)
      << line;
  EXPECT_EQ(line.find("warning"), std::string::npos);
  auto loose = load_map(write_temp("shares_loose.yaml", head + "free_thresh: 0.25\n").c_str(),
                        MapLoadOptions{.planning_resolution_m = 1.0}, *l.map, *l.grid);
  ASSERT_TRUE(loose);
  EXPECT_EQ(loose.value().unknown_grey_read_free, 1u);
  EXPECT_NE(std::string(describe_map(loose.value()).view()).find("1 pixels of the unknown grey"),
            std::string::npos);
}

TEST(MapLoader, ClassifiesPixelsAsMapServerDoes) {
  MapMetadata m;
  const std::uint16_t pixels[] = {0, 254, 205, 100};  // one row
  std::uint8_t states[4];
  classify_pixels(m, 255, pixels, 4, 1, states);
  EXPECT_EQ(states[0], 1);  // black: occupied
  EXPECT_EQ(states[1], 0);  // white: free
  EXPECT_EQ(states[2], 2);  // 205: unknown
  EXPECT_EQ(states[3], 2);  // p = 0.61: between the thresholds
  m.negate = true;
  classify_pixels(m, 255, pixels, 4, 1, states);
  EXPECT_EQ(states[0], 0);
  EXPECT_EQ(states[1], 1);
}

// On every shared map, paths between random reachable cells smooth into curves that stay in
// free space.
TEST(MapLoader, SmoothedPathsStayClearOnTheSharedMaps) {
  auto mdp = std::make_unique<MdpPlanner>();
  auto smoother = std::make_unique<PathSmoother>();
  auto path = std::make_unique<GridPath>();
  auto smooth = std::make_unique<SmoothPath>();
  for (const char* name : {"tb3_sandbox", "depot", "willow-2010-02-18-0.10", "map_office_raw"}) {
    Loaded l;
    ASSERT_TRUE(load_map((kMaps + name + ".yaml").c_str(), MapLoadOptions{}, *l.map, *l.grid));
    hal::Random rng(11);
    int planned = 0;
    for (int attempt = 0; attempt < 400 && planned < 8; ++attempt) {
      const GridCell goal = l.grid->cell_of(rng.below(l.grid->cell_count()));
      if (!l.grid->free(goal)) continue;
      ASSERT_TRUE(mdp->solve(*l.grid, goal, MdpOptions{}));
      if (mdp->stats().reachable_cells < 10) continue;
      // A start among the cells that can reach the goal.
      GridCell start = goal;
      for (int pick = 0; pick < 1000 && (start == goal || !mdp->reachable(start)); ++pick) {
        start = l.grid->cell_of(rng.below(l.grid->cell_count()));
      }
      if (start == goal || !mdp->reachable(start)) continue;
      ASSERT_TRUE(extract_path(*mdp, *l.grid, start, *path));
      ASSERT_TRUE(smoother->smooth(*l.grid, *l.map, *path, SmoothingOptions{}, *smooth));
      for (const PathPoint& p : smooth->points) {
        ASSERT_FALSE(l.map->blocked_at(p.x_m, p.y_m)) << name << " at " << p.x_m << "," << p.y_m;
      }
      ++planned;
    }
    EXPECT_GE(planned, 3) << name;
  }
}

}  // namespace
}  // namespace socnav::planner
