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
# OMPL's RRT cannot tell that no path exists; it only stops. 20,000 iterations is about six
# times what the hardest push measured here needs (the blocked centre's push back into its
# walled square, 3,347, 1 s), and it ends a hopeless search in seconds instead of at the time
# limit: `manip plan config/scenes/blocked_centre.yaml` took 25 s with the default cap
# (1,000,000) and 12 s with this one, with the same plan.
grasper:
  planning: { max_iterations: 20000 }
