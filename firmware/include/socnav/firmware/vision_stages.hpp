#pragma once
// The camera path in the loop, on the robot's own pixels (perception.camera_people: vision):
// `persons` confirms the laser's leg candidates in the registered depth of the newest frame and
// finds each person's head; `gaze` finds the eye centres in each head and judges p_gaze by the
// C(R) rule. Their output is the cycle's CameraPeople, which `track` fuses with the laser's and
// `awareness` integrates, exactly as it does the people a detector delivers.
// Both run on a new frame only; the people stay valid while the frame is within the camera's
// timeout. No heap on the loop's thread: fixed buffers throughout. `gaze` hands each frame to the
// camera worker, which also runs the camera's own sliced search for people the laser missed;
// with learned finders it runs on its own thread, and the people of a frame reach `track` when
// it is judged, a cycle or so later (camera_worker.hpp).
#include <array>

#include "socnav/firmware/camera_people.hpp"
#include "socnav/firmware/gaze_report.hpp"
#include "socnav/firmware/sensor_snapshot.hpp"
#include "socnav/firmware/stage_hook.hpp"
#include "socnav/perception/camera_worker.hpp"
#include "socnav/perception/depth_person_finder.hpp"
#include "socnav/perception/laser_people.hpp"

namespace socnav::firmware {

struct VisionConfig {
  perception::Pose2 camera_mount;
  perception::Pose2 lidar_mount;
  float camera_height_m = 1.0f;
  perception::CentreRectangle centre;
  std::uint32_t camera_timeout_ms = 500;
};

class PersonsStage final : public StageHook {
 public:
  PersonsStage(const SensorSnapshot& snapshot, const perception::LaserPeople& people)
      : snapshot_(snapshot), people_(people) {}
  void configure(const VisionConfig& config) { config_ = config; }
  // A new run: no boxes yet.
  void reset() { has_boxes_ = false; }
  void run(const CycleContext& ctx) override;
  // The people confirmed in the frame of sequence boxes_frame() (a skipped cycle leaves them on
  // an older frame than the snapshot's).
  const perception::DepthPersonFinder::Boxes& boxes() const { return boxes_; }
  std::uint32_t boxes_frame() const { return boxes_frame_; }
  bool has_boxes() const { return has_boxes_; }
  const perception::DepthPersonFinder& finder() const { return finder_; }

 private:
  const SensorSnapshot& snapshot_;
  const perception::LaserPeople& people_;
  VisionConfig config_;
  perception::DepthPersonFinder finder_;
  hal::StaticVector<perception::PersonProbe, perception::LegDetection::kMaxCandidates> probes_;
  perception::DepthPersonFinder::Boxes boxes_;
  std::uint32_t boxes_frame_ = 0;
  bool has_boxes_ = false;
};

class GazeStage final : public StageHook {
 public:
  GazeStage(const SensorSnapshot& snapshot, const PersonsStage& persons)
      : snapshot_(snapshot), persons_(persons) {}
  // The camera worker's finders and mode come in `worker` (its centre and camera height are
  // taken from `config`).
  void configure(const VisionConfig& config, perception::CameraWorkerSetup worker = {});
  // A new run: no people until a frame of it is judged.
  void reset();
  void run(const CycleContext& ctx) override;
  // The people the camera saw in the lidar's frame, with their p_gaze: what `track` fuses.
  const CameraPeople& people() const { return people_; }
  // Heads judged (eyes found in view) and heads seen, since configure().
  std::uint64_t heads_judged() const { return figures_.heads_judged; }
  std::uint64_t heads_seen() const { return figures_.heads_seen; }
  const perception::CameraWorker& worker() const { return worker_; }
  GazeReport report() const;

 private:
  const SensorSnapshot& snapshot_;
  const PersonsStage& persons_;
  VisionConfig config_;
  perception::CameraWorker worker_;
  // Since configure(), as the report gives them; the worker's own counts are read in report().
  GazeReport figures_;
  hal::DetectedPeople detected_;
  CameraPeople people_;
  std::uint32_t submitted_frame_ = 0;
  bool submitted_any_ = false;
};

}  // namespace socnav::firmware
