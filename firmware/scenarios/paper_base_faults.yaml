# The paper's scenario with the base's faults on the way: the left wheel's drive faults for 2 s,
# the roll drive falls silent (no heartbeat, no PDOs) for 2 s, and the bus goes off for 2 s.
# Each must stop the robot within the cycles the heartbeat and PDO checks allow, and the robot
# must go on once the fault clears, with no contact meanwhile. Through sim.base_link canopen
# (the default) the faults are the simulated drives'; in memory the base node plays dead.
name: paper_base_faults
map:
  resolution_m: 0.75
  rows:               # '#' a wall, '.' free; the top row (y = 9) first
    - ".........."
    - ".........."
    - "......#..."
    - "......#..."
    - "...####..."
    - "......#..."
    - "###...#..."
    - "......#..."
    - "......#..."
    - "......#..."
start: {cell: [0, 1]}
goal: {cell: [7, 7]}
time_limit_s: 120
people_count: [3, 4]
people:
  - start: {cell: [8, 9]}
    behaviour: waypoints
    waypoints: [{cell: [2, 8]}, {cell: [2, 9]}, {cell: [8, 9]}]
    loop: true
    speed_mps: [0.4, 0.8]
    looks_at_robot: 0.5
  - {start: {cell: [8, 6]}, behaviour: random, speed_mps: [0.4, 0.8], looks_at_robot: 0.5}
  - {start: {cell: [9, 8]}, behaviour: random, speed_mps: [0.4, 0.8], looks_at_robot: 0.5}
  - {start: {cell: [7, 9]}, behaviour: random, speed_mps: [0.4, 0.8], looks_at_robot: 0.5}
faults:
  - {kind: base_drive_fault, at_s: 10, for_s: 2}
  - {kind: base_heartbeat_loss, at_s: 25, for_s: 2}
  - {kind: base_bus_off, at_s: 40, for_s: 2}
