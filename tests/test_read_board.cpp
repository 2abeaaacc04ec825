// `manip read-board` on image files: frames of known boards read as made, one JSON line each in
// the order given; bad files (not an image, the wrong size, empty) each get a line that says
// why, and the status says one could not be read; bad input is refused with status 2. The
// image_files camera plays a folder as frames. Frames of both renderers are read.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "json_lines.hpp"
#include "manip/robot.hpp"
#include "manip/second_renderer/second_renderer.hpp"
#include "manip/vision/random_board.hpp"
#include "test_support.hpp"

namespace manip::vision {
namespace {

using ::testing::HasSubstr;

std::string manipTool() { return (test::binaryDir() / "bin/manip").string(); }
std::string calibrationFile() {
  return (test::sourceDir() / "config/handeye_camera.yaml").string();
}

std::string nameOf(PieceColour colour) {
  return colour == PieceColour::none ? "" : toString(colour);
}

struct ReadBoard : ::testing::Test {
  test::TempDir dir;
  CameraCalibration calibration = CameraCalibration::load(calibrationFile());
  std::vector<RandomBoard> boards;

  // Three seeded boards as frame0.png, frame1.jpg (JPEG at 90) and frame2.png.
  void writeFrames() {
    const TableRenderer renderer(calibration);
    std::mt19937 rng(5);
    for (int k = 0; k < 3; ++k) {
      boards.push_back(randomBoard(rng, calibration));
      const std::string name = "frame" + std::to_string(k) + (k == 1 ? ".jpg" : ".png");
      ASSERT_TRUE(cv::imwrite((dir.path() / "frames" / name).string(),
                              renderer.render(boards.back().scene),
                              {cv::IMWRITE_JPEG_QUALITY, 90}));
    }
  }
  void SetUp() override { std::filesystem::create_directories(dir.path() / "frames"); }
  test::CommandResult readBoard(const std::string& args) {
    return test::runCommand(manipTool() + " read-board " + args + " 2>&1");
  }
};

TEST_F(ReadBoard, AFolderIsReadInNameOrderAsMade) {
  writeFrames();
  const auto run = readBoard((dir.path() / "frames").string() + " --calibration " +
                             calibrationFile() + " --json");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto lines = test::jsonLines(run.output);
  ASSERT_EQ(lines.size(), 3u) << run.output;
  for (int k = 0; k < 3; ++k) {
    EXPECT_THAT(lines[k]["image"].get<std::string>(), HasSubstr("frame" + std::to_string(k)));
    EXPECT_TRUE(lines[k]["ok"].get<bool>());
    for (int s = 0; s < 9; ++s)
      EXPECT_EQ(lines[k]["board"][s].get<std::string>(), nameOf(boards[k].squares[s]))
          << "frame " << k << " square " << s;
    EXPECT_EQ(lines[k]["pieces"].size(), boards[k].pieces.size());
    for (const auto& piece : lines[k]["pieces"]) {
      EXPECT_EQ(piece["position"].size(), 2u);
      EXPECT_GE(piece["square"].get<int>(), -1);
    }
  }
}

// Photos the project did not draw: frames of the second renderer, written by someone who read
// neither the first renderer nor the reader, through its own mast camera and calibration file.
// Each square is read as made or `unknown` (its arm may stand over it); another colour only in
// a reading of confidence under 0.9.
TEST_F(ReadBoard, FramesOfTheSecondRendererReadAsMadeOrUnknown) {
  const second_renderer::SecondRenderer second(second_renderer::View::mast);
  std::vector<second_renderer::Frame> frames;
  for (int k = 0; k < 6; ++k) {
    frames.push_back(second.frame(3, k));
    ASSERT_TRUE(
        cv::imwrite((dir.path() / "frames" / ("photo" + std::to_string(k) + ".jpg")).string(),
                    frames.back().bgr, {cv::IMWRITE_JPEG_QUALITY, 95}));
  }
  const std::string file =
      (test::sourceDir() / "vision/second_renderer/cameras/mast.yaml").string();
  const auto run = readBoard((dir.path() / "frames").string() + " --json --calibration " + file);
  EXPECT_LE(run.status, 1) << run.output;  // 1 if a glare hid the board's lines in a frame
  const auto lines = test::jsonLines(run.output);
  ASSERT_EQ(lines.size(), frames.size()) << run.output;
  int read_as_made = 0;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (!lines[k]["ok"].get<bool>()) continue;  // a glare over the board's lines: said so
    for (int s = 0; s < 9; ++s) {
      const std::string read = lines[k]["board"][s].get<std::string>();
      const second_renderer::Colour made = frames[k].squares[s];
      const std::string truth = made == second_renderer::Colour::blue    ? "blue"
                                : made == second_renderer::Colour::green ? "green"
                                                                         : "";
      if (read == "unknown") continue;
      // A square read as another colour only in a reading that says it is in doubt.
      if (read != truth) {
        EXPECT_LT(lines[k]["confidence"].get<double>(), 0.9) << "photo " << k << ", square " << s;
      }
      read_as_made += read == truth;
    }
  }
  EXPECT_GE(read_as_made, 40) << "of 54 squares";  // most are seen, and read
}

TEST_F(ReadBoard, BadFilesEachSayWhyAndTheStatusIsOne) {
  writeFrames();
  const std::string frames = (dir.path() / "frames").string();
  dir.write("frames/empty.png", "");
  dir.write("frames/not_an_image.png", "this is text, not a PNG\n");
  ASSERT_TRUE(
      cv::imwrite(frames + "/small.png", cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 120, 150))));
  const auto run = readBoard(frames + " --calibration " + calibrationFile() + " --json");
  EXPECT_EQ(run.status, 1) << run.output;
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& line : test::jsonLines(run.output))
    by_name[std::filesystem::path(line["image"].get<std::string>()).filename().string()] = line;
  ASSERT_EQ(by_name.size(), 6u) << run.output;
  EXPECT_THAT(by_name["empty.png"]["failure"].get<std::string>(), HasSubstr("empty"));
  EXPECT_THAT(by_name["not_an_image.png"]["failure"].get<std::string>(), HasSubstr("not an image"));
  EXPECT_THAT(by_name["small.png"]["failure"].get<std::string>(), HasSubstr("320 x 240"));
  for (const char* bad : {"empty.png", "not_an_image.png", "small.png"})
    EXPECT_FALSE(by_name[bad]["ok"].get<bool>()) << bad;
  EXPECT_TRUE(by_name["frame0.png"]["ok"].get<bool>());  // the good ones are still read
}

TEST_F(ReadBoard, BadInputIsRefusedWithStatusTwo) {
  writeFrames();
  const std::string frame = (dir.path() / "frames/frame0.png").string();
  auto run = readBoard(frame);
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.output, HasSubstr("--calibration"));
  run = readBoard(frame + " /no/such/image.png --calibration " + calibrationFile());
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.output, HasSubstr("/no/such/image.png: no such file"));
  std::filesystem::create_directories(dir.path() / "nothing");
  run = readBoard((dir.path() / "nothing").string() + " --calibration " + calibrationFile());
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.output, HasSubstr("no image files"));
  const std::string broken = dir.write("broken.yaml", "image: { width: 640 }\n");
  run = readBoard(frame + " --calibration " + broken);
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.output, HasSubstr("broken.yaml:"));
}

TEST_F(ReadBoard, AnnotatedImagesAreWrittenWhereAsked) {
  writeFrames();
  std::filesystem::create_directories(dir.path() / "out");
  const auto run = readBoard((dir.path() / "frames/frame2.png").string() + " --calibration " +
                             calibrationFile() + " --annotate " + (dir.path() / "out").string());
  ASSERT_EQ(run.status, 0) << run.output;
  const cv::Mat annotated = cv::imread((dir.path() / "out/frame2.png.read.png").string());
  ASSERT_FALSE(annotated.empty());
  EXPECT_EQ(annotated.cols, calibration.width);
  // The text form: three rows of the board.
  EXPECT_THAT(run.output, ::testing::ContainsRegex("frame2.png: [.BG] [.BG] [.BG] / "));
}

std::string imageFilesConfig(const test::TempDir& dir, const std::string& camera) {
  const std::string root = test::sourceDir().string();
  return dir.write("robot.yaml", "robot:\n  urdf: " + root +
                                     "/robots/handeye/handeye.urdf\n  base_link: base\n"
                                     "  tool_link: gripper\nplugins:\n"
                                     "  arm_model: { plugin: urdf_arm }\n"
                                     "  ik_solver: { plugin: planar3_analytic_ik }\n"
                                     "  collision_world: { plugin: sat2d_collision }\n"
                                     "  planner: { plugin: rrt_connect }\n"
                                     "  camera: " +
                                     camera + "\n");
}

TEST_F(ReadBoard, TheImageFilesCameraPlaysAFolderInOrder) {
  writeFrames();
  const std::string camera = "{ plugin: image_files, folder: " + (dir.path() / "frames").string() +
                             ", calibration: " + calibrationFile();
  auto robot = Robot::load(imageFilesConfig(dir, camera + " }"));
  ASSERT_NE(robot->camera(), nullptr);
  const BoardReader reader(robot->camera()->calibration());
  for (int k = 0; k < 3; ++k) {
    const BoardReading reading = reader.read(robot->camera()->capture());
    EXPECT_EQ(reading.squares, boards[k].squares) << "frame " << k;
  }
  EXPECT_THROW(
      try { robot->camera()->capture(); } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("all 3 images"));
        throw;
      },
      Error);
  robot = Robot::load(imageFilesConfig(dir, camera + ", loop: true }"));
  for (int k = 0; k < 3; ++k) robot->camera()->capture();
  EXPECT_EQ(reader.read(robot->camera()->capture()).squares, boards[0].squares);  // again
}

TEST_F(ReadBoard, TheImageFilesCameraRefusesAFolderWithoutImages) {
  std::filesystem::create_directories(dir.path() / "empty");
  const std::string config =
      imageFilesConfig(dir, "{ plugin: image_files, folder: " + (dir.path() / "empty").string() +
                                ", calibration: " + calibrationFile() + " }");
  try {
    Robot::load(config);
    FAIL() << "an empty folder was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot.yaml:"));
    EXPECT_THAT(e.what(), HasSubstr("has no image files"));
  }
}

}  // namespace
}  // namespace manip::vision
