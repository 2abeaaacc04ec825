#include "board_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "manip/vision/board_reader.hpp"
#include "manip/vision/reading_json.hpp"

namespace tictactoe {
namespace {

// The poses a request's result gives its objects, taken into the scene.
void takePoses(manip::Scene& scene, const std::vector<manip::ObjectState>& objects) {
  for (auto& object : scene.objects)
    for (const auto& seen : objects)
      if (seen.name == object.spec.name) object.spec.pose = seen.pose;
}

class WorldBoard : public BoardSource {
 public:
  WorldBoard(const Layout& layout, bool observes) : layout_(layout), observes_(observes) {}

  BoardRead read(manip::Scene& scene, const manip::GraspResult* last) override {
    if (last && observes_) takePoses(scene, last->objects);
    std::vector<manip::ObjectState> pieces;
    for (const auto& o : scene.objects) pieces.push_back({o.spec.name, o.spec.pose});
    BoardRead read;
    read.board = parseBoard(layout_, pieces);
    return read;
  }
  bool seesTable() const override { return observes_; }

 private:
  Layout layout_;
  bool observes_;
};

Colour fromVision(manip::vision::PieceColour colour) {
  switch (colour) {
    case manip::vision::PieceColour::blue:
      return Colour::blue;
    case manip::vision::PieceColour::green:
      return Colour::green;
    case manip::vision::PieceColour::none:
    case manip::vision::PieceColour::unknown:
      break;
  }
  return Colour::none;
}

class CameraBoard : public BoardSource {
 public:
  CameraBoard(manip::Camera& camera, const Layout& layout, std::string record_prefix,
              std::ostream& progress)
      : camera_(camera),
        reader_(camera.calibration()),
        layout_(layout),
        record_prefix_(std::move(record_prefix)),
        progress_(progress) {}

  BoardRead read(manip::Scene& scene, const manip::GraspResult* last) override {
    // Where the request left the pieces is the guess that names what the camera sees.
    if (last) takePoses(scene, last->objects);
    manip::vision::BoardReading best;
    for (int attempt = 0; attempt < 3; ++attempt) {
      manip::vision::BoardReading reading;
      cv::Mat frame;
      try {
        const manip::Image image = camera_.capture();
        frame = manip::vision::wrap(image).clone();
        reading = reader_.read(frame);
      } catch (const manip::Error& e) {
        reading.failure = std::string("the camera gave no image: ") + e.what();
      }
      record(frame, reading);
      if (attempt == 0 || (reading.ok && (!best.ok || betterThan(reading, best))))
        best = std::move(reading);
      if (best.ok && best.confidence >= 0.6 && unknownSquares(best).empty()) break;
    }
    BoardRead read;
    if (!best.ok) {
      read.ok = false;
      read.failure = "camera: " + best.failure;
      return read;
    }
    for (const std::string& note : best.notes) progress_ << "  camera: " << note << "\n";
    read.confidence = best.confidence;
    read.unknown = unknownSquares(best);
    for (int i = 0; i < 9; ++i) read.board[i] = fromVision(best.squares[i]);
    match(best, scene);
    return read;
  }
  bool seesTable() const override { return true; }

 private:
  // Each piece seen takes the name of the nearest known piece of its colour (within 5 cm),
  // nearest pairs first; a known piece not seen keeps where the game believed it was.
  void match(const manip::vision::BoardReading& reading, manip::Scene& scene) {
    struct Pair {
      double distance;
      size_t seen, known;
    };
    std::vector<Pair> pairs;
    for (size_t s = 0; s < reading.pieces.size(); ++s)
      for (size_t k = 0; k < scene.objects.size(); ++k) {
        const auto& known = scene.objects[k].spec;
        if (colourOf(known.name) != fromVision(reading.pieces[s].colour)) continue;
        const double d = std::hypot(known.pose.x - reading.pieces[s].position.x(),
                                    known.pose.y - reading.pieces[s].position.y());
        if (d <= 0.05) pairs.push_back({d, s, k});
      }
    std::sort(pairs.begin(), pairs.end(),
              [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
    std::vector<bool> seen_used(reading.pieces.size()), known_used(scene.objects.size());
    for (const Pair& p : pairs) {
      if (seen_used[p.seen] || known_used[p.known]) continue;
      seen_used[p.seen] = known_used[p.known] = true;
      auto& pose = scene.objects[p.known].spec.pose;
      pose.x = reading.pieces[p.seen].position.x();
      pose.y = reading.pieces[p.seen].position.y();
    }
    for (size_t k = 0; k < scene.objects.size(); ++k)
      if (!known_used[k] && colourOf(scene.objects[k].spec.name) != Colour::none)
        progress_ << "  camera: " << scene.objects[k].spec.name << " not seen\n";
    for (size_t s = 0; s < reading.pieces.size(); ++s)
      if (!seen_used[s]) {
        char text[120];
        std::snprintf(text, sizeof text,
                      "  camera: a %s piece the game does not know at (%.3f, %.3f)\n",
                      manip::vision::toString(reading.pieces[s].colour),
                      reading.pieces[s].position.x(), reading.pieces[s].position.y());
        progress_ << text;
      }
  }

  static std::vector<int> unknownSquares(const manip::vision::BoardReading& reading) {
    std::vector<int> out;
    for (int i = 0; i < 9; ++i)
      if (reading.squares[i] == manip::vision::PieceColour::unknown) out.push_back(i);
    return out;
  }

  // Fewer unknown squares first (each costs the game an arm move and a read), then the higher
  // confidence.
  static bool betterThan(const manip::vision::BoardReading& a,
                         const manip::vision::BoardReading& b) {
    const size_t unknown_a = unknownSquares(a).size(), unknown_b = unknownSquares(b).size();
    if (unknown_a != unknown_b) return unknown_a < unknown_b;
    return a.confidence > b.confidence;
  }

  void record(const cv::Mat& frame, const manip::vision::BoardReading& reading) {
    if (record_prefix_.empty() || frame.empty()) return;
    char number[16];
    std::snprintf(number, sizeof number, "%03d", ++reads_);
    const std::string frame_file = record_prefix_ + ".frame" + number + ".png";
    for (const auto& [file, image] :
         {std::pair{frame_file, frame},
          std::pair{record_prefix_ + ".read" + number + ".png", reader_.annotate(frame, reading)}})
      if (!cv::imwrite(file, image)) progress_ << "  camera: could not write " << file << "\n";
    // A new recording starts its reads afresh; its frames overwrite those of the same numbers.
    std::ofstream reads(record_prefix_ + ".reads.jsonl",
                        reads_ == 1 ? std::ios::trunc : std::ios::app);
    reads << manip::vision::readingJson(frame_file, reading) << "\n";
    if (!reads) progress_ << "  camera: could not write " << record_prefix_ << ".reads.jsonl\n";
  }

  manip::Camera& camera_;
  manip::vision::BoardReader reader_;
  Layout layout_;
  std::string record_prefix_;
  std::ostream& progress_;
  int reads_ = 0;
};

}  // namespace

std::unique_ptr<BoardSource> worldBoard(const Layout& layout, bool observes) {
  return std::make_unique<WorldBoard>(layout, observes);
}

std::unique_ptr<BoardSource> cameraBoard(manip::Camera& camera, const Layout& layout,
                                         std::string record_prefix, std::ostream& progress) {
  return std::make_unique<CameraBoard>(camera, layout, std::move(record_prefix), progress);
}

}  // namespace tictactoe
