#pragma once
// The map at its own (fine) resolution: each pixel free, occupied or unknown, and whether a robot
// centred there would touch an obstacle or unknown space (the inflation by the robot's radius).
// Paths are checked against it; the planning grid is resampled from it.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "socnav/hal/result.hpp"

namespace socnav::planner {

enum class PixelState : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

class ObstacleMap {
 public:
  static constexpr std::uint32_t kMaxSide = 2048;
  static constexpr std::uint32_t kMaxPixels = kMaxSide * kMaxSide;

  // `states` holds width * height PixelState values, row 0 at the bottom (+y up).
  hal::Status assign(std::uint32_t width, std::uint32_t height, double resolution_m,
                     double origin_x_m, double origin_y_m, std::span<const std::uint8_t> states);
  // Marks every pixel whose centre lies within radius_m (plus half a pixel diagonal, so that the
  // pixel's extent is covered) of an occupied or unknown pixel. Exact Euclidean distance transform
  // (Felzenszwalb & Huttenlocher 2012); initialisation only: it uses heap scratch space.
  // Specks, 8-connected groups of occupied or unknown pixels of at most `speck_max_pixels`
  // surrounded by free space, are not inflated: a SLAM map's single-pixel noise would otherwise
  // close corridors to the planner. They stay in state(), so obstacle_near and everything that
  // reads the map's pixels still sees them; only blocked_at and segment_clear pass them.
  void inflate(double radius_m, std::uint32_t speck_max_pixels = 0);
  // Pixels the last inflate() passed over as specks, and the specks they formed.
  std::uint32_t speck_pixels() const { return speck_pixels_; }
  std::uint32_t specks() const { return specks_; }
  // Each pixel's clearance: the distance in metres from its centre to the centre of the nearest
  // occupied or unknown pixel, or of the nearest pixel past the map's edge; row 0 at the bottom.
  // Initialisation and tools only: it uses the heap.
  void clearance_m(std::vector<float>& out) const { distances_m(kStateMask, out); }
  // Each pixel's room: the distance in metres from its centre to the nearest blocked pixel (the
  // inflation; 0 when blocked itself), or past the map's edge. The same terms as clearance_m.
  void room_m(std::vector<float>& out) const { distances_m(kInflatedBit, out); }

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  double origin_x_m() const { return origin_x_m_; }
  double origin_y_m() const { return origin_y_m_; }
  double inflation_radius_m() const { return inflation_radius_m_; }

  PixelState state(std::uint32_t i, std::uint32_t j) const {
    return static_cast<PixelState>(pixels_[index(i, j)] & kStateMask);
  }
  // Whether the robot's centre may not be at (x, y): inflated, or outside the map.
  bool blocked_at(double x_m, double y_m) const;
  // The same for pixel (i, j) of the map.
  bool blocked(std::uint32_t i, std::uint32_t j) const {
    return (pixels_[index(i, j)] & kInflatedBit) != 0;
  }
  // Whether the map has an obstacle (occupied or unknown pixel, or the outside) within
  // `tolerance_m` of (x, y): a sensor return there is the map's own wall, not something new.
  bool obstacle_near(double x_m, double y_m, double tolerance_m) const;
  // Whether every point of the segment (every 5 cm) is farther than `clearance_m` from the map's
  // obstacles: a check independent of the inflation, for moves off the planned path.
  bool segment_keeps_clear(double x0_m, double y0_m, double x1_m, double y1_m,
                           double clearance_m) const;
  // Whether every point of the segment is unblocked (sampled at a quarter pixel).
  bool segment_clear(double x0_m, double y0_m, double x1_m, double y1_m) const;

 private:
  static constexpr std::uint8_t kStateMask = 0x03;
  static constexpr std::uint8_t kInflatedBit = 0x80;
  std::size_t index(std::uint32_t i, std::uint32_t j) const { return std::size_t{j} * width_ + i; }
  // The distances from each pixel to the nearest pixel with any of `seed_bits` set, or past the
  // map's edge, in metres.
  void distances_m(std::uint8_t seed_bits, std::vector<float>& out) const;
  // Marks the pixels of every speck of at most `max_pixels` and counts them.
  std::vector<bool> find_specks(std::uint32_t max_pixels);

  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  double resolution_m_ = 1.0;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double inflation_radius_m_ = 0.0;
  std::uint32_t speck_pixels_ = 0;
  std::uint32_t specks_ = 0;
  std::array<std::uint8_t, kMaxPixels> pixels_{};
};

}  // namespace socnav::planner
