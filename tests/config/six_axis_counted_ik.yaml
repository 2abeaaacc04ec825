# The six-axis setup with a search that only its attempts end (a 10 s clock that never binds),
# so that tests of kdl_ik's answers give the same figures on a slow or loaded machine.
robot:
  urdf: ../../robots/six_axis/six_axis.urdf
  base_link: base_link
  tool_link: tool0
plugins:
  arm_model:       { plugin: urdf_arm }
  ik_solver:       { plugin: kdl_ik, max_solutions: 6, max_attempts: 30, timeout: 10 }
  collision_world: { plugin: fcl_collision, self_padding: 0.002 }
  planner:         { plugin: rrt_connect }
