#pragma once
// Finds people by their look in a region of a colour image: implemented by the learned detectors
// (HOG, YOLO, through perception_vision) and, in simulation, by the camera model standing in for
// them. Boxes are whole people, in the frame's pixels.
#include "socnav/hal/rgbd_frame.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/perception/grey_image.hpp"

namespace socnav::perception {

inline constexpr std::size_t kMaxImagePeople = 16;
using ImagePeople = hal::StaticVector<PixelRect, kMaxImagePeople>;

class ImagePersonFinder {
 public:
  virtual ~ImagePersonFinder() = default;
  // People inside `region` of the frame's colour. False when the detector failed on it.
  virtual bool find(const hal::RgbdFrame& frame, const PixelRect& region, ImagePeople& out) = 0;
  virtual const char* name() const = 0;
};

}  // namespace socnav::perception
