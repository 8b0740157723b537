# socnav_sim in real time with the command channel, as the robot program runs:
#   socnav_sim --scenario paper --realtime --command 127.0.0.1:7460 --config firmware/config/sim.yaml
# then socnav_ctl --connect 127.0.0.1:7460 goal 5.625 5.625, status, watch.
loop:
  period_us: 100000

command:
  telemetry_period_ms: 500

sim:
  lidar_link: scip
