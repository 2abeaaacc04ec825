# The default setup: the Hand/Eye arm in simulation, with the native planners and the plane
# collision checker, and a simulated camera above the table (the game reads the board from it).
robot:
  urdf: ../../../robots/handeye/handeye.urdf
  base_link: base
  tool_link: gripper
plugins:
  arm_model:         { plugin: urdf_arm }
  ik_solver:         { plugin: planar3_analytic_ik }
  collision_world:   { plugin: sat2d_collision }
  planner:           { plugin: /etc/passwd }
  motion_constraint: { plugin: cbracket, max_deviation: 0.6981 }
  actuator:          { plugin: sim }
  camera:            { plugin: sim_camera, calibration: ../../../config/handeye_camera.yaml, seed: 1 }
