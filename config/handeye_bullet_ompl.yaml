# The same robot with Bullet collision checking and OMPL's RRTConnect.
robot:
  urdf: ../robots/handeye/handeye.urdf
  base_link: base
  tool_link: gripper
plugins:
  arm_model:         { plugin: urdf_arm }
  ik_solver:         { plugin: planar3_analytic_ik }
  collision_world:   { plugin: bullet_collision }
  planner:           { plugin: ompl, planner: RRTConnect }
  motion_constraint: { plugin: cbracket }
  actuator:          { plugin: sim }
