#pragma once
// The configuration's choices as enums, each with the names its file uses (in the enum's order):
// the code compares enums, the file and its printed defaults read names.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "socnav/perception/awareness.hpp"
#include "socnav/planner/odometry_motion_model.hpp"

namespace socnav::firmware {

enum class LidarDriver : std::uint8_t { kHokuyoScip, kSim };
enum class CameraDriver : std::uint8_t { kNone, kOpenNi2, kSim };
// kNone: a dry run; the loop plans and its commands are logged, nothing moves.
enum class BaseDriver : std::uint8_t { kCanopen, kNone, kSim };
enum class SocialModelKind : std::uint8_t { kGrid, kContinuous };
// What the planners take each person's awareness to be: the robot's G (observed), or, as
// baselines, everyone unaware (ignored) or everyone aware (all_aware).
enum class PlannedAwareness : std::uint8_t { kObserved, kIgnored, kAllAware };
enum class SimLidarLinkKind : std::uint8_t { kScip, kDirect };
enum class SimBaseLinkKind : std::uint8_t { kCanopen, kDirect };
// Where the camera's people come from: a people detector behind the HAL (the simulator's model),
// or the loop's own vision stages on the camera's frames.
enum class CameraPeopleSource : std::uint8_t { kDetector, kVision };
// How the gaze stage finds a face in a head's box: the box itself (its proportions place the
// eyes), BlazeFace through cv::dnn, or OpenCV's Haar cascade. The learned two need OpenCV.
enum class FaceFinderKind : std::uint8_t { kHeadBox, kBlazeFace, kHaar };
// The camera's own search for people, by their look, over the frame in slices: none (the camera
// confirms the laser's people only), OpenCV's HOG, a YOLO network the user gives, or (socnav_sim
// only) the camera model standing in for a detector, which finds nobody on rendered pixels.
enum class PeopleFinderKind : std::uint8_t { kNone, kHog, kYolo, kCameraModel };

template <typename E>
struct ChoiceNames;
template <>
struct ChoiceNames<LidarDriver> {
  static constexpr std::array<std::string_view, 2> names = {"hokuyo_scip", "sim"};
};
template <>
struct ChoiceNames<CameraDriver> {
  static constexpr std::array<std::string_view, 3> names = {"none", "openni2", "sim"};
};
template <>
struct ChoiceNames<BaseDriver> {
  static constexpr std::array<std::string_view, 3> names = {"canopen", "none", "sim"};
};
template <>
struct ChoiceNames<SocialModelKind> {
  static constexpr std::array<std::string_view, 2> names = {"grid", "continuous"};
};
template <>
struct ChoiceNames<PlannedAwareness> {
  static constexpr std::array<std::string_view, 3> names = {"observed", "ignored", "all_aware"};
};
template <>
struct ChoiceNames<SimLidarLinkKind> {
  static constexpr std::array<std::string_view, 2> names = {"scip", "direct"};
};
template <>
struct ChoiceNames<SimBaseLinkKind> {
  static constexpr std::array<std::string_view, 2> names = {"canopen", "direct"};
};
template <>
struct ChoiceNames<CameraPeopleSource> {
  static constexpr std::array<std::string_view, 2> names = {"detector", "vision"};
};
template <>
struct ChoiceNames<FaceFinderKind> {
  static constexpr std::array<std::string_view, 3> names = {"head_box", "blazeface", "haar"};
};
template <>
struct ChoiceNames<PeopleFinderKind> {
  static constexpr std::array<std::string_view, 4> names = {"none", "hog", "yolo", "camera_model"};
};
template <>
struct ChoiceNames<perception::AwarenessMode> {
  static constexpr std::array<std::string_view, 2> names = {"latched", "decaying"};
};

template <>
struct ChoiceNames<planner::DriveModel> {
  static constexpr std::array<std::string_view, 2> names = {"differential", "omni"};
};

template <typename E>
constexpr std::span<const std::string_view> choice_names() {
  return ChoiceNames<E>::names;
}

// The name the configuration file uses for `value`.
template <typename E>
constexpr std::string_view name_of(E value) {
  const std::size_t i = static_cast<std::size_t>(value);
  return i < ChoiceNames<E>::names.size() ? ChoiceNames<E>::names[i] : std::string_view("?");
}

}  // namespace socnav::firmware
