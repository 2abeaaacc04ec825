# A six-axis arm (UR5 kinematics) in simulation: numeric IK on KDL, FCL collision, the native
# RRT-Connect planner. No motion constraint: nothing is carried, so moves are joint and pose goals.
robot:
  urdf: ../robots/six_axis/six_axis.urdf
  base_link: base_link
  tool_link: tool0
plugins:
  arm_model:       { plugin: urdf_arm }
  ik_solver:       { plugin: kdl_ik, max_solutions: 6, max_attempts: 30, timeout: 0.1 }
  collision_world: { plugin: fcl_collision, self_padding: 0.002 }
  planner:         { plugin: rrt_connect }
  actuator:        { plugin: sim }
