#pragma once
// The HAL's values as the flight recording stores them: one encode and one decode per type, used
// by the recording taps and by the replay alike, so that the two cannot drift apart.
#include "socnav/firmware/byte_codec.hpp"
#include "socnav/hal/base.hpp"
#include "socnav/hal/device_health.hpp"
#include "socnav/hal/lidar_scan.hpp"
#include "socnav/hal/people_detector.hpp"
#include "socnav/hal/rgbd_frame.hpp"

namespace socnav::firmware {

void encode(ByteWriter& out, const hal::DeviceHealth& h);
hal::DeviceHealth decode_health(ByteReader& in);

// The scan's header and its beams; the intensities only when any is non-zero.
void encode(ByteWriter& out, const hal::LidarScan& scan);
// False when the beam count exceeds the scan's capacity.
bool decode(ByteReader& in, hal::LidarScan& scan);

void encode(ByteWriter& out, const hal::Odometry& odometry);
hal::Odometry decode_odometry(ByteReader& in);

void encode(ByteWriter& out, const hal::DetectedPeople& people);
// False when the count exceeds the list's capacity.
bool decode(ByteReader& in, hal::DetectedPeople& people);

void encode(ByteWriter& out, const hal::CameraIntrinsics& k);
hal::CameraIntrinsics decode_intrinsics(ByteReader& in);

// A camera frame's stamp, sequence and intrinsics: never its images.
void encode_frame_header(ByteWriter& out, const hal::RgbdFrame& frame);
void decode_frame_header(ByteReader& in, hal::RgbdFrame& frame);

void encode(ByteWriter& out, const hal::VelocityCommand& cmd);
hal::VelocityCommand decode_command(ByteReader& in);

}  // namespace socnav::firmware
