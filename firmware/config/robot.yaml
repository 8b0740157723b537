# socnav_fw on the robot: a UST-20LX on Ethernet, the Xtion on USB, the base's CANopen drive.
# Every key is optional; `socnav_fw --print-config` lists them all with defaults and ranges.
# This file names the robot's real lidar address: run it on the robot only.
loop:
  period_us: 100000

supervisor:
  lidar_timeout_ms: 200
  camera_required: false

devices:
  lidar:
    driver: hokuyo_scip
    host: "192.168.0.10"
    port: 10940
  camera:
    # openni2: the Xtion (uri "" for the first device found); none tracks people by laser alone.
    # socnav_fw refuses to start when the configured camera cannot be opened.
    driver: openni2
    uri: ""
  base:
    # canopen: three CiA 402 drives on can0, node_id the right wheel's, the next two the left
    # wheel's and the roll joint's; none is a dry run: commands logged, nothing moves.
    driver: canopen
    can_interface: "can0"
    node_id: 1
    command_timeout_ms: 200

# Eye contact judged from the Xtion's own frames (the persons and gaze stages), with BlazeFace
# finding the face in each head on the camera worker's thread (toolchain/install-deps.sh installs
# the model).
perception:
  camera_people: vision
  gaze:
    face_finder: blazeface

# The robot's map (ROS map_server), and where it stands on it when the program starts.
map:
  yaml: "/etc/socnav/map.yaml"
  initial_pose: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}

# Goals and telemetry: socnav_ctl --connect 127.0.0.1:7460 status. On another address every
# command must carry command.secret.
command:
  address: "127.0.0.1"
  port: 7460
  telemetry_period_ms: 500
