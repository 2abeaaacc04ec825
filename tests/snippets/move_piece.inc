auto robot = manip::Robot::load("config/handeye_sim.yaml");
manip::Grasper grasper(*robot);
auto scene = manip::Scene::load("config/scenes/move_to_centre.yaml");
auto result = grasper.run(scene, manip::Request::moveTo("blue1", {0.230, -0.230}));
