#pragma once
// The gaze stage's work on one frame: for each person's head (from DepthPersonFinder), the face
// in it, its eye centres and p_gaze. The face is the head box itself unless a face finder is given
// (BlazeFace on the robot, through perception_vision): a head seen from behind then has no face,
// where the head box alone leaves it to the eye-centre search, which finds no pair of irises in
// hair. Only the head boxes' pixels are turned grey.
#include <array>
#include <cstdint>
#include <span>

#include "socnav/hal/rgbd_frame.hpp"
#include "socnav/perception/depth_person_finder.hpp"
#include "socnav/perception/face_gaze.hpp"

namespace socnav::perception {

// Finds the face inside a head's box: implemented by the learned detectors, outside the core.
class FaceFinder {
 public:
  virtual ~FaceFinder() = default;
  // False: no face in `head` (a head seen from behind, or too small).
  virtual bool find(const hal::RgbdFrame& frame, const PixelRect& head, FaceObservation& face) = 0;
  virtual const char* name() const = 0;
};

// Where the eyes sit in a head box from depth (crown to chin, ear to ear): 0.10 m below the
// crown of a 0.25 m head, 31.5 mm either side of the middle of a 0.20 m wide one.
inline constexpr EyeRegionShape kHeadBoxEyes{0.40f, 0.3425f, 0.25f, 0.16f};

class HeadGaze {
 public:
  explicit HeadGaze(const CentreRectangle& centre = {}, FaceFinder* finder = nullptr);
  // One FaceGaze per box, in order (out must hold boxes.size()).
  void estimate(const hal::RgbdFrame& frame, std::span<const PersonBox> boxes,
                std::span<FaceGaze> out);
  void set_face_finder(FaceFinder* finder) { finder_ = finder; }
  // C(R) anew, in place: the object is large (a frame of grey), never copied.
  void set_centre(const CentreRectangle& centre) {
    box_faces_.set_centre(centre);
    found_faces_.set_centre(centre);
  }

 private:
  void to_grey(const hal::RgbdFrame& frame, const PixelRect& r);

  FaceFinder* finder_ = nullptr;
  FaceGazeEstimator box_faces_;    // regions placed by kHeadBoxEyes
  FaceGazeEstimator found_faces_;  // regions placed by a face finder's box or eye points
  std::array<std::uint8_t, hal::RgbdFrame::kMaxPixels> grey_{};
};

}  // namespace socnav::perception
