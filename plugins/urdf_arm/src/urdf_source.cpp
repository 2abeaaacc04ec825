#include "urdf_source.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "manip/types.hpp"
#include "manip/utf8.hpp"
#include "urdf_checks.hpp"

namespace manip::urdf_arm {
namespace {

// urdfdom reports why it rejects a model through console_bridge; keep the messages instead of
// letting them go to the terminal, so the exception can carry them.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

std::mutex parse_mutex;  // console_bridge's handler is process-wide

}  // namespace

UrdfSource::UrdfSource(const std::string& path)
    : path_(path), xml_(std::make_unique<TiXmlDocument>()) {
  std::ifstream in(path);
  std::error_code error;  // a path the system refuses (too long, say) is "not found" too
  if (!std::filesystem::is_regular_file(path, error) || !in)
    throw Error(path + ": robot description not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  // XML text is Unicode, and the link and joint names end up in JSON.
  if (const auto bad = firstInvalidUtf8(xml))
    throw Error(path + ":" + std::to_string(1 + std::count(xml.begin(), xml.begin() + *bad, '\n')) +
                ": the text is not valid UTF-8; save the file as UTF-8");

  xml_->Parse(xml.c_str());
  if (xml_->Error())
    throw Error(path + ":" + std::to_string(xml_->ErrorRow()) +
                ": not valid XML: " + xml_->ErrorDesc());
  if (!xml_->RootElement() || std::string(xml_->RootElement()->Value()) != "robot")
    throw Error(path + ":1: not a URDF: the root element must be <robot>");
  // Before urdfdom: it links a looping graph into a model that every walk up runs around.
  checkUrdfXml(*xml_->RootElement(), path);

  std::lock_guard lock(parse_mutex);
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  model_ = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!model_)
    throw Error(path + ": urdfdom rejected the robot description: " +
                (handler.messages.empty() ? std::string("no reason given") : handler.messages));
}

UrdfSource::~UrdfSource() = default;

std::string UrdfSource::where(const std::string& tag, const std::string& name) const {
  for (const TiXmlElement* element = xml_->RootElement()->FirstChildElement(tag.c_str()); element;
       element = element->NextSiblingElement(tag.c_str())) {
    const char* attribute = element->Attribute("name");
    if (attribute && name == attribute) return path_ + ":" + std::to_string(element->Row()) + ": ";
  }
  return path_ + ": ";
}

}  // namespace manip::urdf_arm
