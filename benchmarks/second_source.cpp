// manip-vision-bench's frames from the independent renderer (vision/second_renderer).
#include "frame_sources.hpp"

namespace manip::vision {

std::unique_ptr<FrameSource> makeSecondRenderer(const SourceOptions&) {
  throw Error("the second renderer is not built yet");
}

}  // namespace manip::vision
