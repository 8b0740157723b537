#include "socnav/sim/camera_model_person_finder.hpp"

#include <cmath>

#include "socnav/hal/sim/sim_person.hpp"

namespace socnav::firmware {

bool CameraModelPersonFinder::find(const hal::RgbdFrame& frame, const perception::PixelRect& region,
                                   perception::ImagePeople& out) {
  out.clear();
  const hal::CameraIntrinsics& k = frame.intrinsics;
  if (!(k.fx_px > 0.0f) || !(k.fy_px > 0.0f)) return true;
  constexpr double kHalfWidthM = 0.25;
  for (const hal::sim::VisiblePerson& p : camera_.visible_people()) {
    const double z = p.range_m * std::cos(p.bearing_rad);
    if (z < 0.3) continue;
    const double u = k.cx_px - k.fx_px * std::tan(p.bearing_rad);
    const double half = k.fx_px * kHalfWidthM / z;
    const double top = k.cy_px - k.fy_px * (hal::sim::SimPerson::kHeightM - camera_height_m_) / z;
    const double bottom = k.cy_px + k.fy_px * camera_height_m_ / z;
    const perception::PixelRect box{
        static_cast<int>(std::lround(u - half)), static_cast<int>(std::lround(top)),
        static_cast<int>(std::lround(2.0 * half)), static_cast<int>(std::lround(bottom - top))};
    // A detector searching the region finds the people whose box's middle lies in it.
    if (!region.contains(static_cast<float>(u), static_cast<float>(0.5 * (top + bottom)))) continue;
    if (!out.try_push_back(box)) break;
  }
  return true;
}

}  // namespace socnav::firmware
