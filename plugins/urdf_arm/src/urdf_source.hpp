// Reading a URDF with urdfdom while keeping the line numbers that urdfdom forgets: the same
// text is parsed once more with TinyXML, which urdfdom itself is built on, to locate elements.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>
#include <memory>
#include <string>

class TiXmlDocument;

namespace manip::urdf_arm {

class UrdfSource {
 public:
  // Throws manip::Error "file:line: ..." for a missing file, bad XML or a model urdfdom rejects.
  explicit UrdfSource(const std::string& path);
  ~UrdfSource();

  const urdf::ModelInterface& model() const { return *model_; }
  const std::string& path() const { return path_; }
  // "file:line: " of <tag name="name">, or "file: " when it cannot be found.
  std::string where(const std::string& tag, const std::string& name) const;

 private:
  std::string path_;
  std::unique_ptr<TiXmlDocument> xml_;
  urdf::ModelInterfaceSharedPtr model_;
};

}  // namespace manip::urdf_arm
