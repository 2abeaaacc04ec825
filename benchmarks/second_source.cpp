// manip-vision-bench's frames from the independent renderer (vision/second_renderer): its own
// cameras, scenes, light and lens, and its own calibration of each camera.
#include "frame_sources.hpp"
#include "manip/second_renderer/second_renderer.hpp"

namespace manip::vision {
namespace {

namespace second = manip::second_renderer;

PieceColour toReader(second::Colour colour) {
  switch (colour) {
    case second::Colour::blue:
      return PieceColour::blue;
    case second::Colour::green:
      return PieceColour::green;
    case second::Colour::empty:
      break;
  }
  return PieceColour::none;
}

class SecondRendererSource : public FrameSource {
 public:
  explicit SecondRendererSource(const SourceOptions& options)
      : renderer_(options.view == "mast" ? second::View::mast : second::View::above),
        seed_(options.seed),
        view_(options.view) {}

  BenchFrame frame(int index) override {
    second::Frame drawn = renderer_.frame(seed_, index);
    BenchFrame out;
    out.image = std::move(drawn.bgr);
    for (int s = 0; s < 9; ++s) out.squares[s] = toReader(drawn.squares[s]);
    for (const second::TruePiece& piece : drawn.pieces) {
      out.pieces.push_back({toReader(piece.colour), piece.position, piece.square});
      if (piece.square >= 0) out.washed_out[piece.square] = piece.washed_out;
    }
    for (int s = 0; s < 9; ++s) out.visible[s] = drawn.square_visible[s];
    out.arm_clear = drawn.arm_parked;
    return out;
  }
  const CameraCalibration& calibration() const override { return renderer_.calibration(); }
  std::string cameraName() const override { return view_; }

 private:
  second::SecondRenderer renderer_;
  unsigned seed_;
  std::string view_;
};

}  // namespace

std::unique_ptr<FrameSource> makeSecondRenderer(const SourceOptions& options) {
  return std::make_unique<SecondRendererSource>(options);
}

}  // namespace manip::vision
