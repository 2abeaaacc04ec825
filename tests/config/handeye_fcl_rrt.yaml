# The Hand/Eye arm with FCL collision checking and the native RRT-Connect planner (the
# conformance kit runs the fcl_collision plugin, and a planner on it, through this config).
robot:
  urdf: ../../robots/handeye/handeye.urdf
  base_link: base
  tool_link: gripper
plugins:
  arm_model:         { plugin: urdf_arm }
  ik_solver:         { plugin: planar3_analytic_ik }
  collision_world:   { plugin: fcl_collision }
  planner:           { plugin: rrt_connect }
  motion_constraint: { plugin: cbracket }
  actuator:          { plugin: sim }
