auto robot = manip::Robot::load("config/handeye_sim.yaml");
manip::Grasper grasper(*robot);
auto scene = manip::Scene::load("config/scenes/move_to_centre.yaml");
auto request = manip::Request::moveTo("blue1", {0.230, -0.230});
request.time_limit = 120.0;  // s: the planners search until they find a path or this is spent
manip::resetSimulation(*robot, scene);  // the simulator starts from the scene
auto result = grasper.run(scene, request);
