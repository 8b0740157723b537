# A real map with people: the robot crosses the nav2 "depot" warehouse (a map_server map made by
# SLAM, 30 x 15 m at 5 cm; tests/data/maps/SOURCE.md) from one corner to the other, 29 m of aisle,
# while three walkers by the social force model cross its way, each looking at the robot or not
# (drawn per run). The soak runs it back to back with the paper scenario.
name: depot_social
map: {file: ../../tests/data/maps/depot.yaml}
start: [2.0, 2.0]
goal: [28.0, 13.0]
time_limit_s: 240
people:
  - start: [10.0, 1.5]      # up and down the aisle at x = 10 m, across the robot's way
    behaviour: social_force
    waypoints: [[10.0, 13.5], [10.0, 1.5]]
    loop: true
    speed_mps: [0.4, 0.8]
    looks_at_robot: 0.5
  - start: [25.0, 7.5]      # along the middle aisle, against the robot
    behaviour: social_force
    waypoints: [[5.0, 7.5], [25.0, 7.5]]
    loop: true
    speed_mps: [0.4, 0.8]
    looks_at_robot: 0.5
  - start: [20.0, 13.5]     # down from the goal's side and back
    behaviour: social_force
    waypoints: [[20.0, 9.0], [20.0, 13.5]]
    loop: true
    speed_mps: [0.4, 0.8]
    looks_at_robot: 0.5
