// The AX-12 driver on a busy host: the reply timeout is computed from the baud rate, the
// servos' return delay and a host latency allowance, and doubles on each retry, instead of a
// fixed 20 ms that a busy machine overran ("servo 1 stopped answering" with no fault at all);
// an explicit `timeout` still fixes it; a servo that really is silent is still named, with its
// tries and how long they waited; a servo left behind is commanded the speed to catch up.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "manip/actuator.hpp"
#include "protocol.hpp"
#include "test_support.hpp"
#include "virtual_ax12.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {
using namespace ax12;

TEST(Ax12Timing, ReplyTimeoutIsTheBytesOnTheLinePlusReturnDelayPlusHostLatency) {
  const Bytes read2 = readPacket(1, present_position, 2);
  EXPECT_EQ(statusSize(read2), 8u);
  EXPECT_EQ(statusSize(readPacket(1, cw_angle_limit, 4)), 10u);
  EXPECT_EQ(statusSize(instructionPacket(1, ping)), 6u);
  EXPECT_EQ(statusSize(writePacket(1, torque_enable, {0})), 6u);
  // 8 + 8 bytes of 10 bits each.
  EXPECT_NEAR(replyTimeout(read2, 1000000, 0.0, 0.0), 160e-6, 1e-12);
  EXPECT_NEAR(replyTimeout(read2, 57600, 0.0, 0.0), 160.0 / 57600, 1e-12);
  EXPECT_NEAR(replyTimeout(read2, 1000000, 0.5e-3, 0.034), 160e-6 + 0.5e-3 + 0.034, 1e-12);
  // DynamixelSDK's allowance (twice a 16 ms USB latency timer, plus 2 ms), and the largest
  // return delay a servo may hold before the driver sets it.
  EXPECT_DOUBLE_EQ(kDefaultHostLatency, 0.034);
  EXPECT_NEAR(kMaxReturnDelay * kReturnDelayUnit, 0.508e-3, 1e-12);
}

struct Ax12TimingDriver : ::testing::Test {
  test::VirtualAx12Bus bus{{1, 2, 3}, 40.0};
  std::unique_ptr<ArmModel> arm = test::loadArm();

  std::unique_ptr<Actuator> driver(const std::string& extra = "") {
    return test::makePlugin<Actuator>("dynamixel_ax12",
                                      "{port: " + bus.port() + ", time_scale: 0.05" + extra + "}",
                                      nullptr, arm.get());
  }
  std::string error(const std::string& extra) {
    try {
      driver(extra);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }
};

// A ping and its status are 12 bytes (0.12 ms at 1 Mbaud); before start-up has set it, the
// return delay may be as long as 0.508 ms; the host allowance is 34 ms: the first try waits
// 34.6 ms, the retries 69.3 and 138.5 ms.
TEST_F(Ax12TimingDriver, TheDefaultIsComputedAndAnExplicitTimeoutStillFixesIt) {
  bus.silence(1);
  EXPECT_THAT(error(""), HasSubstr("servo 1 (shoulder) does not answer a ping on " + bus.port() +
                                   " at 1000000 baud (3 tries over 242 ms)"));
  // 12 bytes at 57600 baud take 2.08 ms: 36.6 ms, then twice and four times that.
  EXPECT_THAT(error(", baud: 57600"), HasSubstr("at 57600 baud (3 tries over 256 ms)"));
  EXPECT_THAT(error(", host_latency: 0.05, retries: 3"), HasSubstr("(4 tries over 759 ms)"));
  EXPECT_THAT(error(", retries: 0"), HasSubstr("(1 try over 35 ms)"));
  // The override: every try waits exactly that, as every try did before.
  EXPECT_THAT(error(", timeout: 0.01"), HasSubstr("(3 tries over 30 ms)"));
  EXPECT_THAT(error(", timeout: 0"), HasSubstr("'timeout' must be positive"));
  EXPECT_THAT(error(", host_latency: -0.001"), HasSubstr("'host_latency' must not be negative"));
  EXPECT_THAT(error(", return_delay: 300"), HasSubstr("'return_delay' is a register value"));
  // Bounds that keep a silent servo's report within seconds, and a run finite.
  EXPECT_THAT(error(", retries: 1000000000"),
              HasSubstr("'retries' must not be negative or more than 10"));
  EXPECT_THAT(error(", timeout: 100"),
              HasSubstr("'timeout' must not be negative or more than 1 s"));
  EXPECT_THAT(error(", move_timeout: 1e9"),
              HasSubstr("'move_timeout' must not be negative or more than 600 s"));
  EXPECT_THAT(error(", baud: 10"), HasSubstr("'baud' must be at least 7843"));
}

// With `echo: true` on a circuit that does not echo, the driver waited forever for its own
// bytes; now it waits no longer than a reply would, and the servo is reported silent (its
// reply was taken for the echo).
TEST_F(Ax12TimingDriver, EchoOnACircuitThatDoesNotEchoEndsInsteadOfHanging) {
  EXPECT_THAT(error(", echo: true"), HasSubstr("does not answer"));
}

// The old fixed 20 ms never waited this long; the computed timeout (34.2 ms for a read once
// the return delay is 0) takes the reply on the first and only try.
TEST_F(Ax12TimingDriver, AReplyLaterThanTheOldFixedTimeoutIsTakenOnTheFirstTry) {
  const auto ax = driver(", retries: 0");
  const std::size_t before = bus.instructions().size();
  bus.delayReplies(1, 0.022);
  Trajectory stay;
  stay.points = {JointVector::Zero(3)};
  stay.times = {0.0};
  const ExecutionResult result = ax->execute(stay);
  EXPECT_TRUE(result.ok) << result.message;
  ax->jointState();  // its replies mean that the bus has seen everything sent before them
  const std::vector<Bytes> sent = bus.instructions();
  ASSERT_EQ(sent.size(), before + 7) << "a read of each servo, a SYNC_WRITE, three reads";
  for (std::uint8_t id : {1, 2, 3})
    EXPECT_EQ(sent[before + id - 1], readPacket(id, present_position, 2)) << "no retry";
  EXPECT_EQ(sent[before + 3][4], sync_write);
}

TEST_F(Ax12TimingDriver, AServoThatFallsSilentMidMotionIsNamedAfterItsTries) {
  const auto ax = driver();
  const std::size_t before = bus.instructions().size();
  // The first waypoint (three reads and a SYNC_WRITE) is answered, nothing after it.
  bus.stopAnsweringAfter(static_cast<int>(before) + 4);
  const ExecutionResult result = ax->execute([] {
    Trajectory t;
    for (int k = 0; k <= 5; ++k) {
      t.points.push_back((JointVector(3) << 0.3, 0.2, 0.1).finished() * (k / 5.0));
      t.times.push_back(0.2 * k);
    }
    return t;
  }());
  EXPECT_FALSE(result.ok);
  EXPECT_FALSE(result.stopped);
  EXPECT_EQ(result.servo, 1);
  EXPECT_THAT(result.message,
              HasSubstr("servo 1 (shoulder) stopped answering (3 tries over 239 ms)"));
  // A read and its status are 16 bytes: the tries wait 34.2, 68.3 and 136.6 ms.
  const std::vector<Bytes> sent = bus.instructions();
  ASSERT_GE(sent.size(), before + 8);
  EXPECT_EQ(sent[before + 3][4], sync_write);
  for (std::size_t k = 4; k <= 6; ++k)
    EXPECT_EQ(sent[before + k], readPacket(1, present_position, 2)) << "try " << k - 3;
  // Torque off still reaches the servos that no longer answer: they hear the SYNC_WRITE.
  EXPECT_EQ(sent[before + 7], syncWritePacket(torque_enable, 1, {{1, {0}}, {2, {0}}, {3, {0}}}));
  for (std::uint8_t id : {1, 2, 3}) EXPECT_EQ(bus.table(id, torque_enable, 1), 0);
}

// The speed of each waypoint is from where the servo was read to be: one left behind (here it
// hardly moves at all) is commanded the speed to catch up within the segment, not the speed of
// the segment alone, which carried the lag to the end of a motion and past `move_timeout`.
TEST(Ax12Timing, AServoBehindIsCommandedTheSpeedToCatchUp) {
  test::VirtualAx12Bus still{{1, 2, 3}, 1e-9};
  const auto arm = test::loadArm();
  const auto ax = test::makePlugin<Actuator>(
      "dynamixel_ax12", "{port: " + still.port() + ", time_scale: 0.05, move_timeout: 0.1}",
      nullptr, arm.get());
  Trajectory t;
  t.points = {JointVector::Zero(3), (JointVector(3) << 0.1, 0, 0).finished(),
              (JointVector(3) << 0.11, 0, 0).finished()};
  t.times = {0.0, 2.0, 4.0};  // 0.1 s a segment at time_scale 0.05
  EXPECT_THAT(ax->execute(t).message, HasSubstr("did not reach its goal"));
  std::vector<Bytes> goals;
  for (const Bytes& packet : still.instructions())
    if (packet[4] == sync_write && packet[5] == goal_position && packet[6] == 4)
      goals.push_back(packet);
  ASSERT_EQ(goals.size(), 3u);
  // SYNC_WRITE: FF FF FE LEN 83 1E 04, then ID, goal (2 bytes), speed (2 bytes) a servo.
  const auto speed = [](const Bytes& sync, int servo) {
    const std::size_t at = 7 + 5 * static_cast<std::size_t>(servo - 1);
    EXPECT_EQ(sync[at], servo);
    return sync[at + 3] | sync[at + 4] << 8;
  };
  const double unit = 0.111 * 2 * M_PI / 60;                      // rad/s
  EXPECT_EQ(speed(goals[1], 1), std::lround(0.1 / 0.1 / unit));   // 86, as it was
  EXPECT_EQ(speed(goals[2], 1), std::lround(0.11 / 0.1 / unit));  // 95, not 9
  EXPECT_EQ(speed(goals[2], 2), 1) << "a joint that stays is sent speed 1, not 0 (no limit)";
}

// `manip run` on the shipped config, with its timing (no `timeout`), on a bus that falls silent
// mid-motion: the JSON result names the servo.
TEST(Ax12Timing, ManipRunWithTheShippedTimingNamesASilentServo) {
  test::VirtualAx12Bus bus{{1, 2, 3}, 60.0};
  bus.stopAnsweringAfter(60);  // start-up takes 18 packets, each waypoint 4
  test::TempDir dir;
  std::string config = test::readFile(test::sourceDir() / "config/handeye_dynamixel.yaml");
  config.replace(config.find("/dev/ttyUSB0"), 12, bus.port() + "\n    time_scale: 0.02");
  config.replace(config.find("../robots"), 9, (test::sourceDir() / "robots").string());
  const auto run =
      test::runCommand((test::binaryDir() / "bin/manip").string() + " run " +
                       (test::sourceDir() / "config/scenes/move_to_centre.yaml").string() +
                       " --config " + dir.write("dynamixel.yaml", config) + " --json 2>/dev/null");
  EXPECT_EQ(run.status, 1) << run.output;
  const auto json = nlohmann::json::parse(run.output, nullptr, false);
  EXPECT_EQ(json.value("error", ""), "actuator_fault") << run.output;
  EXPECT_THAT(json.value("message", ""), HasSubstr("stopped answering (3 tries over 239 ms)"));
  const nlohmann::json fault = json.value("fault", nlohmann::json::object());
  ASSERT_TRUE(fault.contains("servo") && fault["servo"].is_number_integer()) << run.output;
  EXPECT_THAT(json.value("message", ""),
              HasSubstr("servo " + std::to_string(fault["servo"].get<int>()) + " ("));
}

}  // namespace
}  // namespace manip
