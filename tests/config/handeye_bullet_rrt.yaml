# The Hand/Eye arm with Bullet collision checking and the native RRT-Connect planner (the
# conformance kit runs each planner with each collision world).
robot:
  urdf: ../../robots/handeye/handeye.urdf
  base_link: base
  tool_link: gripper
plugins:
  arm_model:         { plugin: urdf_arm }
  ik_solver:         { plugin: planar3_analytic_ik }
  collision_world:   { plugin: bullet_collision }
  planner:           { plugin: rrt_connect }
  motion_constraint: { plugin: cbracket }
  actuator:          { plugin: sim }
