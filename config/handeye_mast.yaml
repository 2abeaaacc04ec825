# The default setup with the thesis's camera: the Hand/Eye arm in simulation, the native
# planners and the plane collision checker, and a simulated webcam on top of the mast that
# looks at the board obliquely (the game reads the board from it).
robot:
  urdf: ../robots/handeye/handeye.urdf
  base_link: base
  tool_link: gripper
plugins:
  arm_model:         { plugin: urdf_arm }
  ik_solver:         { plugin: planar3_analytic_ik }
  collision_world:   { plugin: sat2d_collision }
  planner:           { plugin: rrt_connect }
  motion_constraint: { plugin: cbracket, max_deviation: 0.6981 }
  actuator:          { plugin: sim }
  camera:            { plugin: sim_camera, calibration: handeye_mast_camera.yaml, seed: 1 }
