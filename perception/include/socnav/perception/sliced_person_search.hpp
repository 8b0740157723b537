#pragma once
// The slow whole-frame search for people the laser does not see (behind a table, a child's legs
// lost in clutter, someone beyond its plane). A person detector over a whole 640 x 480 frame costs
// HOG about 83 ms on one core, so each frame is searched in one vertical slice, the next frame
// the next: the whole view every `slices` frames. Slices overlap by a person's width, so that
// someone standing on a seam is whole in one of them. Each person found becomes a probe (the
// bearing of the box's centre, the range from the median depth of its central third, plus half
// a body) for DepthPersonFinder, which confirms them in depth and finds their heads, exactly as
// it does the laser's candidates. Fixed buffers.
#include <array>
#include <cstdint>
#include <span>

#include "socnav/hal/rgbd_frame.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/perception/depth_person_finder.hpp"
#include "socnav/perception/image_person_finder.hpp"

namespace socnav::perception {

struct SlicedSearchConfig {
  std::uint32_t slices = 4;       // frames to cover the whole view
  float overlap_m_at_3m = 0.6f;   // slices overlap by a person's width 3 m away
  float min_depth_m = 0.5f;       // the depth camera's blind zone
  float max_depth_m = 6.0f;       // beyond it depth is too poor to place anyone
  float centre_behind_m = 0.15f;  // the box's depth is of the body's front
};

class SlicedPersonSearch {
 public:
  using Probes = hal::StaticVector<PersonProbe, kMaxImagePeople>;

  explicit SlicedPersonSearch(const SlicedSearchConfig& config = {}) : config_(config) {}
  void reset() { next_slice_ = 0; }
  // Searches the next slice of `frame` with `finder`, and gives a probe for each person found
  // with a depth to place them. False when the finder failed (counted).
  bool search(const hal::RgbdFrame& frame, ImagePersonFinder& finder, Probes& out);
  // Slice k of a frame `width` x `height` seen with focal length `fx_px`.
  PixelRect slice(std::uint32_t k, int width, int height, float fx_px) const;

  std::uint64_t slices_searched() const { return slices_searched_; }
  std::uint64_t people_found() const { return people_found_; }
  std::uint64_t without_depth() const { return without_depth_; }  // found, but no depth there
  std::uint64_t failures() const { return failures_; }

 private:
  SlicedSearchConfig config_;
  std::uint32_t next_slice_ = 0;
  ImagePeople found_;
  std::array<std::uint16_t, 1024> depth_samples_{};
  std::uint64_t slices_searched_ = 0;
  std::uint64_t people_found_ = 0;
  std::uint64_t without_depth_ = 0;
  std::uint64_t failures_ = 0;
};

}  // namespace socnav::perception
