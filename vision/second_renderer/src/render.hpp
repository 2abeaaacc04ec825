// Drawing a scene: every pixel's ray cast against the table and the solids (the nearest wins,
// which is what hides the board under the arm), then lit by the lamp and the room, with
// shadows, in linear light before the camera's own effects.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "camera_model.hpp"
#include "scene.hpp"
#include "textures.hpp"

namespace manip::second_renderer {

struct Rendered {
  cv::Mat linear;       // CV_32FC3, BGR, linear light
  cv::Mat surface;      // CV_8UC1, a Surface per pixel
  cv::Mat piece_index;  // CV_16SC1, index into Scene::pieces, else -1
};

// The bare table as each pixel sees it, wood and ink: the same in every frame of one table (one
// seed), so worked out once for all of them.
struct TableImage {
  std::vector<Eigen::Vector3f> albedo;  // linear RGB
  std::vector<Surface> surface;         // table, ink or outside
};
TableImage tableImage(const CameraModel& camera, const TableLook& look,
                      const manip::BoardMarks& board, const Noise& noise);

Rendered render(const CameraModel& camera, const Scene& scene, const TableImage& table,
                const Noise& noise);

}  // namespace manip::second_renderer
