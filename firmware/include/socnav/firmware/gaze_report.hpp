#pragma once
// The gaze stage's line of the timing-budget report: how faces and people were found, where the
// camera worker ran, how many frames and heads it judged, what the sliced search for people of
// the camera's own found, and what a frame's work cost on its thread. On the worker's thread the
// heap it allocates (cv::dnn's, HOG's) is reported here, not in the stage's row, which counts the
// loop's thread alone.
#include <cstdint>

namespace socnav::firmware {

struct GazeReport {
  bool wired = false;
  const char* face_finder = "head box";
  const char* people_finder = "none";
  bool on_worker_thread = false;
  std::uint64_t frames_judged = 0;
  std::uint64_t frames_superseded = 0;  // handed over and replaced before the worker took them
  std::uint64_t heads_seen = 0;
  std::uint64_t heads_judged = 0;  // both eyes found
  std::uint64_t slices_searched = 0;
  std::uint64_t search_failures = 0;
  std::uint64_t camera_only_people = 0;    // found by the search, not where the laser pointed
  std::uint64_t people_without_depth = 0;  // found by the search, with no depth to place them
  std::uint64_t people_over_capacity = 0;  // found by the search, the frame's list full
  std::uint64_t heap_per_frame_max = 0;
  double cpu_per_frame_max_ms = 0.0;
};

}  // namespace socnav::firmware
