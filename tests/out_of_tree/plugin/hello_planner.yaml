# hello_planner with the installed first-party plugins in the other roles. The URDF is the
# source tree's (an install has it in <prefix>/share/manip/robots too).
robot:
  urdf: ../../../robots/handeye/handeye.urdf
  base_link: base
  tool_link: gripper
plugins:
  arm_model:       { plugin: urdf_arm }
  ik_solver:       { plugin: planar3_analytic_ik }
  collision_world: { plugin: sat2d_collision }
  planner:         { plugin: hello_planner, greeting: hi }
