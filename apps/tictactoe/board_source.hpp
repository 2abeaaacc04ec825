// Where the game reads the board from. `world`: the pieces' poses as the game knows them, updated
// from what the simulator reports after each move (an actuator that sees the table). `camera`:
// an image from the config's camera, read by vision's BoardReader, as the thesis's robot did:
// the board comes from the image, and every piece the game knows takes the position it was
// seen at, so the next move plans from there and the placement check measures it.
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "game.hpp"
#include "manip/grasper.hpp"

namespace tictactoe {

struct BoardRead {
  bool ok = true;
  std::string failure;       // why the table could not be read
  Board board{};             // an unknown square is none here, and listed in `unknown`
  std::vector<int> unknown;  // squares the camera could not see (the arm over them, glare)
  double confidence = 1.0;   // 0..1, the camera reader's
};

class BoardSource {
 public:
  virtual ~BoardSource() = default;
  // Reads the table now. `last` is the result of the request just executed, or null. Moves the
  // pieces of `scene` to where they were seen.
  virtual BoardRead read(manip::Scene& scene, const manip::GraspResult* last) = 0;
  // Whether read() sees the table (else the game takes a delivered piece to be where it went).
  virtual bool seesTable() const = 0;
};

// `observes`: the actuator reports where objects are (a simulator).
std::unique_ptr<BoardSource> worldBoard(const Layout& layout, bool observes);

// Reads each frame of `camera`; retries up to 3 frames while the reading is unreadable, has
// unknown squares or its confidence is under 0.6. With a non-empty `record_prefix`, each frame
// is saved as <record_prefix>.frame<N>.png, its annotated reading as <record_prefix>.read<N>.png
// and the reading as a line of <record_prefix>.reads.jsonl (as `manip read-board --json` prints
// it), so that the frames can be read again, or played as an image_files camera. Doubts and
// pieces it cannot match go to `progress`.
std::unique_ptr<BoardSource> cameraBoard(manip::Camera& camera, const Layout& layout,
                                         std::string record_prefix, std::ostream& progress);

}  // namespace tictactoe
