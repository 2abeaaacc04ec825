# A second planar 3R arm (tests/robots/long_arm.urdf) with the shipped plugins: nothing but
# this file tells the framework about its lengths, limits and names.
robot:
  urdf: ../robots/long_arm.urdf
  base_link: root
  tool_link: tool_point
plugins:
  arm_model:         { plugin: urdf_arm }
  ik_solver:         { plugin: planar3_analytic_ik }
  collision_world:   { plugin: sat2d_collision }
  planner:           { plugin: rrt_connect }
  motion_constraint: { plugin: cbracket }
  actuator:          { plugin: sim }
