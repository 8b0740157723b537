// The sliced search: its slices cover the view with a person's width of overlap, one slice a
// frame, and each person found becomes a probe at the bearing and range their depth gives.
#include "socnav/perception/sliced_person_search.hpp"

#include <gtest/gtest.h>

#include "head_scene.hpp"

namespace socnav::perception {
namespace {

// Gives one fixed box, wherever it lies, and remembers the region it was asked about.
class OneBox final : public ImagePersonFinder {
 public:
  explicit OneBox(PixelRect box) : box_(box) {}
  bool find(const hal::RgbdFrame&, const PixelRect& region, ImagePeople& out) override {
    out.clear();
    last_region = region;
    (void)out.try_push_back(box_);
    return !fail;
  }
  const char* name() const override { return "one box"; }
  PixelRect last_region;
  bool fail = false;

 private:
  PixelRect box_;
};

TEST(SlicedPersonSearch, SlicesCoverTheViewWithAPersonsWidthOfOverlap) {
  const SlicedPersonSearch search;  // 4 slices
  const float fx = 525.0f;
  int covered_to = 0;
  for (std::uint32_t k = 0; k < 4; ++k) {
    const PixelRect r = search.slice(k, 640, 480, fx);
    EXPECT_EQ(r.y, 0);
    EXPECT_EQ(r.height, 480);
    EXPECT_LE(r.x, covered_to - (k > 0 ? 50 : 0)) << k;  // overlaps the one before by ~a body
    covered_to = r.x + r.width;
  }
  EXPECT_EQ(covered_to, 640);
  EXPECT_EQ(search.slice(4, 640, 480, fx).x, search.slice(0, 640, 480, fx).x);  // and round again
}

TEST(SlicedPersonSearch, APersonFoundBecomesAProbeFromTheirDepth) {
  test::Scene scene(2.5);
  const std::array<PersonProbe, 2> truth{scene.probe(0), scene.probe(1)};
  DepthPersonFinder depth;
  DepthPersonFinder::Boxes boxes;
  depth.find(scene.camera->latest(), 1.0f, truth, boxes);
  ASSERT_EQ(boxes.size(), 2u);
  OneBox finder(boxes[0].body);
  SlicedPersonSearch search;
  SlicedPersonSearch::Probes probes;
  ASSERT_TRUE(search.search(scene.camera->latest(), finder, probes));
  EXPECT_EQ(finder.last_region.x, 0);  // the first slice first
  ASSERT_EQ(probes.size(), 1u);
  const PersonProbe& want = truth[boxes[0].probe];
  EXPECT_NEAR(probes[0].bearing_rad, want.bearing_rad, 0.03f);
  EXPECT_NEAR(probes[0].range_m, want.range_m, 0.15f);
  // The next frame, the next slice; a box with no depth behind it (above the people) is counted,
  // not placed; a failed detector is counted.
  OneBox sky(PixelRect{300, 0, 40, 20});
  ASSERT_TRUE(search.search(scene.camera->latest(), sky, probes));
  EXPECT_GT(sky.last_region.x, 0);
  EXPECT_TRUE(probes.empty());
  EXPECT_EQ(search.without_depth(), 1u);
  sky.fail = true;
  EXPECT_FALSE(search.search(scene.camera->latest(), sky, probes));
  EXPECT_EQ(search.failures(), 1u);
  EXPECT_EQ(search.slices_searched(), 3u);
}

}  // namespace
}  // namespace socnav::perception
