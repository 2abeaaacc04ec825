# The real Hand/Eye arm: three AX-12 servos on one Dynamixel bus. Without hardware, start
# `build/bin/virtual-ax12` and put the port it prints here.
robot:
  urdf: ../robots/handeye/handeye.urdf
  base_link: base
  tool_link: gripper
plugins:
  arm_model:         { plugin: urdf_arm }
  ik_solver:         { plugin: planar3_analytic_ik }
  collision_world:   { plugin: sat2d_collision }
  planner:           { plugin: rrt_connect }
  motion_constraint: { plugin: cbracket }
  actuator:
    plugin: dynamixel_ax12
    port: /dev/ttyUSB0
    baud: 1000000
    speed_limit: 1.5          # rad/s
    joints:                   # servo ID, angle at tick 512, direction, extra limits (rad)
      - { id: 1, offset: 0.0, direction: 1 }
      - { id: 2, offset: 0.0, direction: 1 }
      - { id: 3, offset: 0.0, direction: 1 }
