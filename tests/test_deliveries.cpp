// Deliveries onto a partly filled board through the Grasper on the default setup, the way a game
// makes them: the next piece from the spawn point to a square, two to four of the others taken.
// Every plan is re-checked independently (result_check.hpp: collisions in the unpadded scene at
// ten times the planner's resolution, the carrying phase by check::checkPushRule). Where the
// piece cannot be pushed there at all the answer must say so, not run out of time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/grasper.hpp"
#include "result_check.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

// The next piece to square `target`, with `placed` squares taken.
struct Board {
  int target;
  std::vector<int> placed;
};

void PrintTo(const Board& board, std::ostream* out) {
  *out << "to " << board.target << " past";
  for (const int s : board.placed) *out << " " << s;
}

Scene boardScene(const Board& board) {
  Scene scene;
  for (const int s : board.placed)
    scene.objects.push_back(
        {test::gamePiece("p" + std::to_string(s), test::kSquareX[s], test::kSquareY[s]), true});
  scene.objects.push_back({test::gamePiece("next", test::kSpawnX, test::kSpawnY), true});
  return scene;
}

Request boardRequest(const Board& board, unsigned seed) {
  Request request =
      Request::moveTo("next", {test::kSquareX[board.target], test::kSquareY[board.target]});
  request.time_limit = 30.0;
  request.seed = seed;
  return request;
}

class Deliveries : public ::testing::Test {
 protected:
  // Plans, and re-checks what was planned.
  GraspResult planAndCheck(const Scene& scene, const Request& request) {
    const GraspResult result = Grasper(*robot).plan(scene, request);
    test::recheckResult(*robot, scene, request, result);
    return result;
  }
  std::unique_ptr<Robot> robot =
      Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
};

// Square 2 with squares 6 and 8 taken. On one elbow branch the forearm threads between the
// two pieces and touches one of them as soon as the bracket backs 1-2 cm off the square; on
// the other, the arm reaches the square only stretched past square 6 or folded round square 8
// with the wrist turned past its limit. The search over the bracket's plane pose reaches
// every state from which the piece could still be pushed into the square and none is
// reachable from the spawn, so the move is impossible as asked: it must fail with that
// reason (it used to take the whole time limit and report a timeout).
TEST_F(Deliveries, SquareTwoPastSixAndEightIsReportedImpossible) {
  const Board board{2, {6, 8}};
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const GraspResult result = planAndCheck(boardScene(board), boardRequest(board, seed));
    EXPECT_EQ(result.error, ErrorKind::no_deliver_path)
        << "seed " << seed << ": " << toString(result.error) << ": " << result.message;
    EXPECT_THAT(result.message, HasSubstr("cannot be carried there"));
    EXPECT_THAT(result.message, HasSubstr("never meet"));
  }
}

// The same move with relocation, as the game asks for it: a neighbour is pushed aside, the
// piece delivered, the neighbour put back.
TEST_F(Deliveries, SquareTwoPastSixAndEightIsMadeByMovingANeighbour) {
  const Board board{2, {6, 8}};
  Request request = boardRequest(board, 1);
  request.relocate = Relocate::restore;
  const GraspResult result = planAndCheck(boardScene(board), request);
  ASSERT_TRUE(result.ok) << toString(result.error) << ": " << result.message;
  ASSERT_FALSE(result.relocations.empty());
  EXPECT_TRUE(result.relocations.front().restored);
}

class BoardDeliveries : public Deliveries, public ::testing::WithParamInterface<Board> {};

TEST_P(BoardDeliveries, PlaceTheNextPiece) {
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const GraspResult result = planAndCheck(boardScene(GetParam()), boardRequest(GetParam(), seed));
    ASSERT_TRUE(result.ok) << "seed " << seed << ": " << toString(result.error) << " at "
                           << result.failed_step << ": " << result.message;
    ASSERT_EQ(result.phases.size(), 3u);
    EXPECT_EQ(result.phases[1].kind, PhaseKind::deliver);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Boards, BoardDeliveries,
    ::testing::Values(
        // Square 2 with one of the two pieces above: around square 6 or past square 8.
        Board{2, {6}}, Board{2, {8}},
        // The old joint-space search took 0.5 to 10 s on these, or ran out of 10 s.
        Board{4, {0, 6, 8, 5}}, Board{2, {4, 3, 0}}, Board{5, {4, 6, 8, 3}}, Board{1, {2, 6}},
        Board{1, {4, 6}}, Board{2, {4, 5}}, Board{4, {6, 8}}, Board{5, {0, 7}}, Board{5, {7, 8}},
        // The carry winds the arm round the base; the way home goes back along it.
        Board{2, {4, 7}}, Board{2, {6, 7}},
        // One of each other square, two to four placed.
        Board{0, {2, 3, 5}}, Board{1, {4, 0}}, Board{3, {8, 2, 6, 4}}, Board{6, {3, 7, 2}},
        Board{7, {5, 8, 3, 1}}, Board{8, {2, 7, 6}}),
    [](const auto& info) {
      std::string name = "to" + std::to_string(info.param.target) + "past";
      for (const int s : info.param.placed) name += std::to_string(s);
      return name;
    });

// Moves the search over the plane pose shows impossible: each fails with that reason.
class ImpossibleDeliveries : public Deliveries, public ::testing::WithParamInterface<Board> {};

TEST_P(ImpossibleDeliveries, FailWithTheReason) {
  const GraspResult result = planAndCheck(boardScene(GetParam()), boardRequest(GetParam(), 1));
  EXPECT_EQ(result.error, ErrorKind::no_deliver_path)
      << toString(result.error) << ": " << result.message;
  EXPECT_THAT(result.message, HasSubstr("cannot be carried there"));
}

INSTANTIATE_TEST_SUITE_P(Boards, ImpossibleDeliveries,
                         ::testing::Values(Board{1, {6, 8}}, Board{2, {6, 8}}, Board{2, {5, 6}},
                                           Board{1, {2, 8, 6}}),
                         [](const auto& info) {
                           std::string name = "to" + std::to_string(info.param.target) + "past";
                           for (const int s : info.param.placed) name += std::to_string(s);
                           return name;
                         });

}  // namespace
}  // namespace manip
