// Faults during execution keep the result: `manip run --json` and the tic-tac-toe app on the
// Dynamixel config, through a virtual bus that dies, falls silent or reports an error bit in
// the middle of a motion, end with exit status 1 and a JSON result naming the phase, the servo
// and the last joint state read.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "dynamixel_config.hpp"
#include "protocol.hpp"
#include "test_support.hpp"
#include "virtual_ax12.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

// Start-up takes 18 packets (5 a servo, then a read of each); each waypoint then takes 4 (three
// reads, then a SYNC_WRITE). 60 is well inside the grasp phase.
constexpr int kMidMotion = 60;

std::string tool(const std::string& name) { return (test::binaryDir() / "bin" / name).string(); }
std::string sampleScene() {
  return (test::sourceDir() / "config/scenes/move_to_centre.yaml").string();
}

// `manip run --json` of the sample scene; stdout only, which must be one JSON object.
nlohmann::json runJson(const std::string& config, int expected_status) {
  const auto result = test::runCommand(tool("manip") + " run " + sampleScene() + " --config " +
                                       config + " --json 2>/dev/null");
  EXPECT_EQ(result.status, expected_status) << result.output;
  try {
    return nlohmann::json::parse(result.output);
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << "stdout is not one JSON object (" << e.what() << "): " << result.output;
    return {};
  }
}

// What every execution fault must report; returns the servo the JSON blames.
int expectFault(const nlohmann::json& json, const std::string& words) {
  EXPECT_EQ(json.value("ok", true), false);
  EXPECT_EQ(json.value("error", ""), "actuator_fault");
  EXPECT_EQ(json.value("failed_step", ""), "execute");
  const nlohmann::json fault = json.value("fault", nlohmann::json::object());
  const std::string phase = fault.value("phase", "");
  EXPECT_THAT(std::vector<std::string>({"grasp", "deliver", "disengage"}),
              ::testing::Contains(phase));
  const std::string message = json.value("message", "");
  EXPECT_THAT(message, HasSubstr(phase + ": servo "));
  EXPECT_THAT(message, HasSubstr(words));
  EXPECT_TRUE(fault.contains("joint_state") && fault["joint_state"].is_array() &&
              fault["joint_state"].size() == 3)
      << fault.dump();
  if (!fault.contains("servo") || !fault["servo"].is_number_integer()) {
    ADD_FAILURE() << "no servo in " << fault.dump();
    return -1;
  }
  const int servo = fault["servo"];
  EXPECT_THAT(message,
              HasSubstr("servo " + std::to_string(servo) + " (" + fault.value("joint", "?") + ")"));
  return servo;
}

TEST(ActuatorFaults, BusDiesMidMotion) {
  test::VirtualAx12Bus bus{{1, 2, 3}, 60.0};
  bus.dieAfter(kMidMotion);
  test::TempDir dir;
  const auto json = runJson(test::dynamixelConfig(dir, bus.port(), 0.02), 1);
  EXPECT_TRUE(bus.dead());
  const int servo = expectFault(json, "Input/output error");
  EXPECT_GE(servo, 1);
  EXPECT_LE(servo, 3);
}

TEST(ActuatorFaults, BusStopsAnsweringMidMotion) {
  test::VirtualAx12Bus bus{{1, 2, 3}, 60.0};
  bus.stopAnsweringAfter(kMidMotion);
  test::TempDir dir;
  const auto json = runJson(test::dynamixelConfig(dir, bus.port(), 0.02), 1);
  expectFault(json, "stopped answering");
  // The servos still hear: the driver turned their torque off on the way out.
  for (std::uint8_t id : {1, 2, 3}) EXPECT_EQ(bus.table(id, ax12::torque_enable, 1), 0);
}

TEST(ActuatorFaults, ErrorBitMidMotion) {
  test::VirtualAx12Bus bus{{1, 2, 3}, 60.0};
  test::TempDir dir;
  const std::string config = test::dynamixelConfig(dir, bus.port(), 0.02);
  std::thread overload([&] {  // once the motion is under way, servo 2 overloads
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (bus.instructions().size() < kMidMotion && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    bus.setErrorBits(2, ax12::overload);
  });
  const auto json = runJson(config, 1);
  overload.join();
  EXPECT_EQ(expectFault(json, "reports overload"), 2);
  EXPECT_EQ(json["fault"].value("joint", ""), "elbow");
  EXPECT_EQ(bus.table(1, ax12::torque_enable, 1), 0);
}

TEST(ActuatorFaults, VirtualBusCommandLineDiesAfterNPackets) {
  // The tool as a user starts it; the port it prints goes into the config.
  test::TempDir dir;
  const std::string port_file = (dir.path() / "port").string();
  const std::string config = test::dynamixelConfig(dir, "PORT", 0.02);
  const auto result = test::runCommand(
      tool("virtual-ax12") + " --die-after " + std::to_string(kMidMotion) + " 60 > " + port_file +
      " & bus=$!; for i in $(seq 50); do [ -s " + port_file + " ] && break; sleep 0.1; done; " +
      "sed -i \"s#PORT#$(cat " + port_file + ")#\" " + config + "; " + tool("manip") + " run " +
      sampleScene() + " --config " + config + " --json 2>/dev/null; status=$?; kill $bus; " +
      "exit $status");
  EXPECT_EQ(result.status, 1) << result.output;
  expectFault(nlohmann::json::parse(result.output, nullptr, false), "Input/output error");
  EXPECT_EQ(test::runCommand(tool("virtual-ax12") + " --die-after 0").status, 2);
}

TEST(ActuatorFaults, TicTacToeEndsTheGameWithTheReason) {
  test::VirtualAx12Bus bus{{1, 2, 3}, 80.0};
  bus.dieAfter(kMidMotion);
  test::TempDir dir;
  const std::string replay = (dir.path() / "game.json").string();
  const auto result = test::runCommand(
      tool("tictactoe") + " --config " + test::dynamixelConfig(dir, bus.port(), 0.01) +
      " --games 3 --seed 1 --json --record " + replay + " 2>/dev/null");
  EXPECT_EQ(result.status, 1) << result.output;
  const auto json = nlohmann::json::parse(result.output, nullptr, false);
  EXPECT_EQ(json.value("completed", -1), 0);
  ASSERT_TRUE(json.contains("stopped")) << result.output;
  ASSERT_EQ(json["stopped"].size(), 1u) << "the session stops at the fault";
  EXPECT_EQ(json["stopped"][0].value("game", 0), 1);
  const std::string reason = json["stopped"][0].value("reason", "");
  EXPECT_THAT(reason, HasSubstr("actuator_fault: "));
  EXPECT_THAT(reason, HasSubstr("Input/output error"));
  EXPECT_EQ(json["failures"].value("actuator_fault", 0), 1);
  // The replay says so too.
  const auto recorded = nlohmann::json::parse(test::readFile(replay), nullptr, false);
  bool said = false;
  for (const auto& event : recorded.value("events", nlohmann::json::array()))
    said = said || event.value("message", "").starts_with("The game ends: the arm has a fault");
  EXPECT_TRUE(said) << recorded.dump().substr(0, 2000);
}

}  // namespace
}  // namespace manip
