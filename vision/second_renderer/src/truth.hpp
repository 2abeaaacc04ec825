// The truth of a frame beyond what was put where: how much of each piece's top and each empty
// square the camera actually sees, and which pieces glare has washed out.
#pragma once

#include "camera_model.hpp"
#include "render.hpp"
#include "scene.hpp"

namespace manip::second_renderer {

void fillTruth(const CameraModel& camera, const Scene& scene, const manip::BoardMarks& board,
               const Rendered& rendered, Frame& frame);

}  // namespace manip::second_renderer
