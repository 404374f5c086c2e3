// Gazebo SDF worlds (http://sdformat.org/spec): each <collision> box of each <link> of each
// <model> becomes one obstacle rectangle. A footprint is the box's x-y size placed by the
// collision <pose>, then the link <pose>, then the model <pose> (and enclosing models' poses);
// poses are "x y z roll pitch yaw" and only x, y, yaw are used; an absent or empty <pose> is
// the identity. `frame`/`relative_to` attributes, <include>d models and non-box geometry
// (planes, meshes, cylinders) are ignored. The KTH floors (Aydemir et al., IROS 2012) are
// written this way: one static <link name="Wall_i"> per wall under one translated model.
#include <tinyxml2.h>

#include "shared/common/errors.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/loader_util.hpp"

namespace fleetmap::world {

namespace {

using tinyxml2::XMLElement;

class SdfReader {
 public:
  explicit SdfReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const XMLElement* e, const std::string& where,
                         const std::string& message) const {
    throw InputError(source_, std::to_string(e->GetLineNum()), "element " + where + ": " + message);
  }

  // The element's <pose> child as a planar pose (identity when absent or empty).
  geometry::Pose2 ReadPose(const XMLElement* parent, const std::string& where) const {
    const XMLElement* pose = parent->FirstChildElement("pose");
    if (pose == nullptr || pose->GetText() == nullptr) return {};
    std::vector<double> v;
    if (!detail::ParseDoubles(pose->GetText(), v))
      Fail(pose, where + "/<pose>",
           "not a list of finite numbers: '" + std::string(pose->GetText()) + "'");
    if (v.empty()) return {};
    if (v.size() != 6)
      Fail(pose, where + "/<pose>",
           "expected 6 numbers (x y z roll pitch yaw), got " + std::to_string(v.size()));
    return {v[0], v[1], v[5]};
  }

  void ReadCollision(const XMLElement* collision, const geometry::Pose2& link_pose,
                     const std::string& where, World& world) const {
    const XMLElement* geometry = collision->FirstChildElement("geometry");
    const XMLElement* box = geometry ? geometry->FirstChildElement("box") : nullptr;
    if (box == nullptr) return;  // planes, meshes, ...: not walls
    const XMLElement* size = box->FirstChildElement("size");
    const std::string size_where = where + "/<geometry>/<box>/<size>";
    if (size == nullptr || size->GetText() == nullptr) Fail(box, size_where, "missing");
    std::vector<double> v;
    if (!detail::ParseDoubles(size->GetText(), v) || v.size() != 3)
      Fail(size, size_where,
           "expected 3 finite numbers, got '" + std::string(size->GetText()) + "'");
    if (v[0] < 0.0 || v[1] < 0.0 || v[2] < 0.0)
      Fail(size, size_where, "negative box size '" + std::string(size->GetText()) + "'");
    if (v[0] == 0.0 || v[1] == 0.0) return;  // no footprint
    const geometry::Pose2 pose = link_pose.Compose(ReadPose(collision, where));
    world.obstacles.push_back(detail::PosedRectangle(pose, v[0], v[1]));
  }

  void ReadModel(const XMLElement* model, const geometry::Pose2& parent,
                 const std::string& parent_where, World& world) const {
    const std::string where = parent_where + Named(model, "model");
    const geometry::Pose2 model_pose = parent.Compose(ReadPose(model, where));
    for (const XMLElement* link = model->FirstChildElement("link"); link != nullptr;
         link = link->NextSiblingElement("link")) {
      const std::string link_where = where + "/" + Named(link, "link");
      const geometry::Pose2 link_pose = model_pose.Compose(ReadPose(link, link_where));
      for (const XMLElement* c = link->FirstChildElement("collision"); c != nullptr;
           c = c->NextSiblingElement("collision"))
        ReadCollision(c, link_pose, link_where + "/" + Named(c, "collision"), world);
    }
    for (const XMLElement* child = model->FirstChildElement("model"); child != nullptr;
         child = child->NextSiblingElement("model"))
      ReadModel(child, model_pose, where + "/", world);
  }

 private:
  static std::string Named(const XMLElement* e, const char* tag) {
    const char* name = e->Attribute("name");
    return "<" + std::string(tag) + (name ? " name=\"" + std::string(name) + "\"" : "") + ">";
  }

  std::string source_;
};

}  // namespace

World LoadGazeboWorld(const std::string& path, const WorldLoadOptions& /*options*/) {
  detail::RequireReadableFile(path);
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(path, std::to_string(doc.ErrorLineNum()),
                     std::string("XML error: ") + doc.ErrorStr());
  const XMLElement* sdf = doc.RootElement();
  if (sdf == nullptr || std::string(sdf->Name()) != "sdf")
    throw InputError(path, "root element is not <sdf>");
  const SdfReader reader(path);
  World world;
  world.name = detail::FileStem(path);
  // Models live in <world> elements (world files) or directly under <sdf> (model files).
  const auto read_models = [&](const XMLElement* parent, const std::string& where) {
    for (const XMLElement* m = parent->FirstChildElement("model"); m != nullptr;
         m = m->NextSiblingElement("model"))
      reader.ReadModel(m, geometry::Pose2{}, where, world);
  };
  read_models(sdf, "<sdf>/");
  for (const XMLElement* w = sdf->FirstChildElement("world"); w != nullptr;
       w = w->NextSiblingElement("world"))
    read_models(w, "<world>/");
  if (world.obstacles.empty())
    throw InputError(path, std::to_string(sdf->GetLineNum()),
                     "no <model>/<link>/<collision> with a <box> found");
  world.bounds = detail::ObstacleBounds(world);
  return world;
}

}  // namespace fleetmap::world
