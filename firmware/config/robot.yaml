# socnav_fw on the robot: a UST-20LX on Ethernet, the Xtion on USB, the base's CANopen drive.
# Every key is optional; `socnav_fw --print-config` lists them all with defaults and ranges.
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
    driver: openni2
    uri: ""
  base:
    driver: canopen
    can_interface: "can0"
    node_id: 1
    command_timeout_ms: 150
