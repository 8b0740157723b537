# socnav_fw against the simulated world, paced in real time: the robot program end to end with no
# hardware attached.
devices:
  lidar:
    driver: sim
  camera:
    driver: sim
  base:
    driver: sim

sim:
  scenario: paper
