// The AX-12 driver byte for byte: Protocol 1.0 golden packets, the parser, and the
// dynamixel_ax12 plugin against a virtual servo bus on a pseudo-terminal, with faults.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "dynamixel_config.hpp"
#include "manip/actuator.hpp"
#include "manip/grasper.hpp"
#include "protocol.hpp"
#include "test_support.hpp"
#include "virtual_ax12.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {
using namespace ax12;
using SyncData = std::vector<std::pair<std::uint8_t, Bytes>>;
constexpr double kTick = 300.0 / 1023.0 * M_PI / 180.0;  // rad

TEST(Ax12Protocol, GoldenBytes) {
  EXPECT_EQ(instructionPacket(1, ping), (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}));
  EXPECT_EQ(statusPacket(1, 0), (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}));
  EXPECT_EQ(writePacket(1, goal_position, word(512)),
            (Bytes{0xFF, 0xFF, 0x01, 0x05, 0x03, 0x1E, 0x00, 0x02, 0xD6}));
}

TEST(Ax12Protocol, EveryInstructionEncodes) {
  // READ present position (2 bytes) of ID 1: checksum ~(1 + 4 + 2 + 36 + 2) = ~45.
  EXPECT_EQ(readPacket(1, present_position, 2),
            (Bytes{0xFF, 0xFF, 0x01, 0x04, 0x02, 0x24, 0x02, 0xD2}));
  EXPECT_EQ(instructionPacket(2, reg_write, {goal_position, 0x00, 0x02}),
            (Bytes{0xFF, 0xFF, 0x02, 0x05, 0x04, 0x1E, 0x00, 0x02, 0xD4}));
  EXPECT_EQ(instructionPacket(kBroadcast, action), (Bytes{0xFF, 0xFF, 0xFE, 0x02, 0x05, 0xFA}));
  // SYNC_WRITE goal and speed to IDs 1 and 2: FF FF FE LEN 83 1E 04 (ID G G S S)x2 CHK.
  const Bytes sync = syncWritePacket(
      goal_position, 4, {{1, {0x10, 0x02, 0x50, 0x01}}, {2, {0x20, 0x02, 0x60, 0x01}}});
  const Bytes expected_start{0xFF, 0xFF, 0xFE, 0x0E, 0x83, 0x1E, 0x04, 0x01, 0x10,
                             0x02, 0x50, 0x01, 0x02, 0x20, 0x02, 0x60, 0x01};
  ASSERT_EQ(sync.size(), expected_start.size() + 1);
  EXPECT_TRUE(std::equal(expected_start.begin(), expected_start.end(), sync.begin()));
  EXPECT_EQ(sync.back(), checksum(Bytes(sync.begin() + 2, sync.end() - 1)));
}

TEST(Ax12Protocol, ParserResynchronisesAndDropsBadFrames) {
  PacketParser parser;
  Bytes stream{0x00, 0x13, 0xFF, 0x42};  // garbage
  const Bytes good = statusPacket(3, overload, {0x10, 0x02});
  Bytes bad = statusPacket(4, 0, {0x01});
  bad.back() ^= 0xFF;                                    // wrong checksum
  const Bytes impossible{0xFF, 0xFF, 0x05, 0xF0, 0x00};  // a length no AX-12 sends
  for (const Bytes* part : std::vector<const Bytes*>{&bad, &impossible, &good})
    stream.insert(stream.end(), part->begin(), part->end());
  // Fed a byte at a time, as a serial port may deliver it.
  std::vector<Status> found;
  for (std::uint8_t b : stream) {
    parser.feed(&b, 1);
    while (auto status = parser.next()) found.push_back(*status);
  }
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, 3);
  EXPECT_EQ(found[0].error, overload);
  EXPECT_EQ(found[0].params, (Bytes{0x10, 0x02}));
  EXPECT_EQ(parser.bad_checksums, 1);
  EXPECT_EQ(parser.bad_lengths, 1);
  EXPECT_GT(parser.dropped_bytes, 4);
  EXPECT_EQ(describeErrors(overload | overheating), "overheating, overload");
}

struct Ax12Driver : ::testing::Test {
  test::VirtualAx12Bus bus{{1, 2, 3}, 40.0};
  std::unique_ptr<ArmModel> arm = test::loadArm();

  std::unique_ptr<Actuator> driver(const std::string& extra = "") {
    return test::makePlugin<Actuator>("dynamixel_ax12",
                                      "{port: " + bus.port() + ", time_scale: 0.05" + extra + "}",
                                      nullptr, arm.get());
  }
  static Trajectory line(const JointVector& from, const JointVector& to, int steps,
                         double seconds) {
    Trajectory t;
    for (int k = 0; k <= steps; ++k) {
      t.points.push_back(from + (to - from) * (static_cast<double>(k) / steps));
      t.times.push_back(seconds * k / steps);
    }
    return t;
  }
  std::string error(const std::function<void()>& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(Ax12Driver, StartUpPingsChecksModelSetsReturnDelayAndEnablesTorque) {
  const auto ax = driver();
  for (std::uint8_t id : {1, 2, 3}) {
    EXPECT_EQ(bus.table(id, torque_enable, 1), 1);
    EXPECT_EQ(bus.table(id, return_delay, 1), 0);
  }
  const auto sent = bus.instructions();
  EXPECT_EQ(sent.front(), instructionPacket(1, ping));
  EXPECT_LT(ax->jointState().norm(), 0.01);
}

TEST_F(Ax12Driver, TrajectoryConvergesWithSyncWritesAndNeverSpeedZero) {
  const auto ax = driver();
  const JointVector goal = (JointVector(3) << 0.5, -0.4, 0.3).finished();
  ASSERT_TRUE(ax->execute(line(JointVector::Zero(3), goal, 10, 2.0)).ok);
  const JointVector reached = ax->jointState();
  EXPECT_LT((reached - goal).cwiseAbs().maxCoeff(), 0.02);
  // 0.5 rad = 97.7 ticks from 512.
  EXPECT_NEAR(bus.table(1, goal_position), 512 + std::lround(0.5 / (300.0 / 1023.0 * M_PI / 180.0)),
              1);
  int syncs = 0;
  for (const Bytes& packet : bus.instructions()) {
    if (packet[4] != sync_write) continue;
    ++syncs;
    for (std::size_t i = 7; i + 4 < packet.size(); i += 5)
      EXPECT_GT(packet[i + 3] | packet[i + 4] << 8, 0) << "speed 0 was sent";
  }
  EXPECT_EQ(syncs, 11);
}

TEST_F(Ax12Driver, GoalsOutsideTheLimitsAreClamped) {
  const auto ax = driver(", joints: [{id: 1, upper: 0.3}, {id: 2}, {id: 3}]");
  ASSERT_TRUE(
      ax->execute(line(JointVector::Zero(3), (JointVector(3) << 1.0, 0, 0).finished(), 2, 0.5)).ok);
  EXPECT_NEAR(ax->jointState()[0], 0.3, 0.01);
  EXPECT_LE(bus.table(1, goal_position), 512 + std::lround(0.3 / (300.0 / 1023.0 * M_PI / 180.0)));
}

TEST_F(Ax12Driver, DroppedCorruptedAndLateRepliesAreRetried) {
  const auto ax = driver();
  bus.dropReplies(1);
  EXPECT_LT(ax->jointState().norm(), 0.01);
  bus.corruptReplies(1);
  EXPECT_LT(ax->jointState().norm(), 0.01);
  bus.delayReplies(1, 0.05);
  EXPECT_LT(ax->jointState().norm(), 0.01);
}

TEST_F(Ax12Driver, EchoIsRemovedWhenTheCircuitEchoes) {
  bus.setEcho(true);
  const auto ax = driver(", echo: true");
  ASSERT_TRUE(
      ax->execute(line(JointVector::Zero(3), (JointVector(3) << 0.2, 0.1, 0).finished(), 3, 0.5))
          .ok);
  EXPECT_NEAR(ax->jointState()[0], 0.2, 0.02);
}

TEST_F(Ax12Driver, OverloadLatchesAFaultNamingTheServoAndBit) {
  const auto ax = driver();
  bus.setErrorBits(2, overload);
  const ExecutionResult result =
      ax->execute(line(JointVector::Zero(3), (JointVector(3) << 0.2, 0.1, 0).finished(), 3, 0.5));
  ASSERT_FALSE(result.ok);
  EXPECT_THAT(result.message, HasSubstr("servo 2 (elbow) reports overload"));
  bus.setErrorBits(2, 0);
  const ExecutionResult again =
      ax->execute(line(JointVector::Zero(3), JointVector::Zero(3), 1, 0.1));
  EXPECT_FALSE(again.ok);
  EXPECT_THAT(again.message, HasSubstr("latched fault: overload"));
}

TEST_F(Ax12Driver, ASilentServoOrTheWrongModelIsAClearStartUpError) {
  bus.silence(3);
  EXPECT_THAT(error([&] { driver(); }),
              HasSubstr("servo 3 (wrist) does not answer a ping on " + bus.port() +
                        " at 1000000 baud (3 tries over 242 ms)"));
}

TEST_F(Ax12Driver, WrongModel) {
  bus.setModel(2, 18);
  EXPECT_THAT(error([&] { driver(); }), HasSubstr("servo 2 reports model 18, not an AX-12"));
}

// A waypoint as execute() sends it: a SYNC_WRITE of goal position and speed (4 bytes a servo).
bool isGoalSync(const Bytes& packet) {
  return packet.size() > 7 && packet[4] == sync_write && packet[5] == goal_position &&
         packet[6] == 4;
}
long countGoalSyncs(const std::vector<Bytes>& sent) {
  return std::count_if(sent.begin(), sent.end(), isGoalSync);
}
// Where `packet` is among the packets the bus received from `from` on; -1 if it is not.
long indexOf(const std::vector<Bytes>& sent, const Bytes& packet, long from = 0) {
  const auto at = std::find(sent.begin() + from, sent.end(), packet);
  return at == sent.end() ? -1 : at - sent.begin();
}

TEST_F(Ax12Driver, AStopRequestHoldsTurnsTorqueOffOnEveryServoAndReturnsStopped) {
  const auto ax = driver();
  // 101 waypoints over 10 s (time_scale 0.05): the stop comes long before the end.
  const Trajectory slow =
      line(JointVector::Zero(3), (JointVector(3) << 0.6, -0.5, 0.4).finished(), 100, 200.0);
  ExecutionResult result;
  std::thread run([&] { result = ax->execute(slow); });
  // Once the motion is under way (no clock is asserted on: the wait only ends the test sooner).
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (countGoalSyncs(bus.instructions()) < 3 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ax->requestStop();  // from another thread, as a signal handler would
  run.join();
  EXPECT_FALSE(result.ok);
  EXPECT_TRUE(result.stopped);
  EXPECT_EQ(result.message, "stopped on request: torque off on servos 1, 2, 3");
  EXPECT_EQ(result.servo, -1);
  ASSERT_EQ(result.joint_state.size(), 3);

  const std::vector<Bytes> sent = bus.instructions();
  EXPECT_GE(countGoalSyncs(sent), 3);
  EXPECT_LT(countGoalSyncs(sent), 101) << "the motion went on to its end";
  // Hold at the last position read, then torque off: at once, then servo by servo.
  SyncData hold, off;
  for (std::uint8_t id : {1, 2, 3}) {
    hold.emplace_back(
        id,
        word(static_cast<std::uint16_t>(512 + std::lround(result.joint_state[id - 1] / kTick))));
    off.emplace_back(id, Bytes{0});
  }
  const long held = indexOf(sent, syncWritePacket(goal_position, 2, hold));
  const long all_off = indexOf(sent, syncWritePacket(torque_enable, 1, off));
  ASSERT_GE(held, 0) << "no SYNC_WRITE holding the last position read";
  ASSERT_GT(all_off, held);
  for (std::uint8_t id : {1, 2, 3}) {
    EXPECT_GT(indexOf(sent, writePacket(id, torque_enable, {0}), all_off), all_off)
        << "no Torque Enable = 0 written to servo " << int(id);
    EXPECT_EQ(bus.table(id, torque_enable, 1), 0);
  }
  EXPECT_EQ(std::count_if(sent.begin() + held, sent.end(), isGoalSync), 0)
      << "a goal was sent after the stop";

  // Later motions return the same at once and send nothing: the next packets on the line are
  // the reads of jointState().
  const ExecutionResult again = ax->execute(slow);
  EXPECT_TRUE(again.stopped);
  EXPECT_FALSE(again.ok);
  EXPECT_EQ(again.message, result.message);
  ax->jointState();
  const std::vector<Bytes> later = bus.instructions();
  ASSERT_EQ(later.size(), sent.size() + 3);
  for (std::uint8_t id : {1, 2, 3})
    EXPECT_EQ(later[sent.size() + id - 1], readPacket(id, present_position, 2));
}

TEST_F(Ax12Driver, AStopBeforeAMotionSendsNoGoalAndNamesAServoThatDoesNotConfirm) {
  const auto ax = driver();
  const std::size_t before = bus.instructions().size();
  bus.silence(2);  // it still hears, but does not answer
  ax->requestStop();
  const ExecutionResult result =
      ax->execute(line(JointVector::Zero(3), (JointVector(3) << 0.3, 0, 0).finished(), 3, 0.5));
  EXPECT_FALSE(result.ok);
  EXPECT_TRUE(result.stopped);
  EXPECT_EQ(result.message,
            "stopped on request: torque off on servos 1, 3; servo 2 did not confirm torque off");
  const std::vector<Bytes> sent = bus.instructions();
  EXPECT_EQ(std::count_if(sent.begin() + static_cast<long>(before), sent.end(), isGoalSync), 0);
  for (std::uint8_t id : {1, 2, 3}) {
    EXPECT_GE(indexOf(sent, writePacket(id, torque_enable, {0}), static_cast<long>(before)), 0);
    EXPECT_EQ(bus.table(id, torque_enable, 1), 0) << "servo " << int(id);
  }
}

TEST_F(Ax12Driver, BadConfigAndMissingPort) {
  EXPECT_THAT(
      error([&] { test::makePlugin<Actuator>("dynamixel_ax12", "{}", nullptr, arm.get()); }),
      HasSubstr("missing required parameter 'port'"));
  EXPECT_THAT(error([&] {
                test::makePlugin<Actuator>("dynamixel_ax12", "{port: /dev/nonexistent-ax12}",
                                           nullptr, arm.get());
              }),
              HasSubstr("cannot open serial port /dev/nonexistent-ax12"));
  EXPECT_THAT(error([&] { driver(", joints: [{id: 1, direction: 2}, {id: 2}, {id: 3}]"); }),
              HasSubstr("'direction' must be 1 or -1"));
}

}  // namespace
}  // namespace manip

namespace manip {
namespace {

// `manip run` with config/handeye_dynamixel.yaml, its port pointed at the virtual bus.
TEST(Ax12EndToEnd, ManipRunMovesAPieceOnTheVirtualBus) {
  test::VirtualAx12Bus bus{{1, 2, 3}, 60.0};
  test::TempDir dir;
  const std::string file = test::dynamixelConfig(dir, bus.port(), 0.02);
  const auto result =
      test::runCommand((test::binaryDir() / "bin/manip").string() + " run " +
                       (test::sourceDir() / "config/scenes/move_to_centre.yaml").string() +
                       " --config " + file + " --json");
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("\"ok\": true"));
  // The servos ended where the plan's last waypoint is (the rest state, all zeros: tick 512).
  for (std::uint8_t id : {1, 2, 3}) EXPECT_NEAR(bus.table(id, ax12::present_position), 512, 4);
  int syncs = 0;
  for (const auto& packet : bus.instructions()) syncs += packet[4] == ax12::sync_write;
  EXPECT_GT(syncs, 50) << "the trajectory was sent as SYNC_WRITEs";
  EXPECT_EQ(bus.table(1, ax12::torque_enable, 1), 0) << "torque is off after shut-down";

  // At start-up, an overloaded servo is a clear error; during a move, the request ends with
  // actuator_fault naming the servo and the bit.
  const auto robot = Robot::load(file);
  bus.setErrorBits(2, ax12::overload);
  const Scene scene =
      Scene::load((test::sourceDir() / "config/scenes/move_to_centre.yaml").string());
  const GraspResult faulted = Grasper(*robot).run(scene, *scene.request);
  EXPECT_EQ(toString(faulted.error), std::string("actuator_fault")) << faulted.message;
  EXPECT_THAT(faulted.message, HasSubstr("servo 2 (elbow) reports overload"));
  bus.setErrorBits(2, 0);
  const auto restart =
      test::runCommand((test::binaryDir() / "bin/manip").string() + " check-config " + file);
  EXPECT_EQ(restart.status, 0) << restart.output;
  bus.setErrorBits(3, ax12::overheating);
  const auto refused =
      test::runCommand((test::binaryDir() / "bin/manip").string() + " check-config " + file);
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.output, HasSubstr("at start-up: servo 3 (wrist) reports overheating"));
}

}  // namespace
}  // namespace manip

namespace manip {
namespace {

// The game runs on any actuator config: a game on the Dynamixel config and the virtual bus.
TEST(Ax12EndToEnd, TicTacToeOnTheVirtualBus) {
  test::VirtualAx12Bus bus{{1, 2, 3}, 80.0};
  test::TempDir dir;
  const std::string file = test::dynamixelConfig(dir, bus.port(), 0.01);
  const auto result = test::runCommand((test::binaryDir() / "bin/tictactoe").string() +
                                       " --config " + file + " --seed 1 --json 2>/dev/null");
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("\"completed\": 1"));
  int syncs = 0;
  for (const auto& packet : bus.instructions()) syncs += packet[4] == ax12::sync_write;
  EXPECT_GT(syncs, 200);
}

}  // namespace
}  // namespace manip
