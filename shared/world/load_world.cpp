#include "shared/world/load_world.hpp"

#include "shared/common/errors.hpp"
#include "shared/world/loader_util.hpp"
#include "shared/world/yaml_util.hpp"

namespace fleetmap::world {

World LoadWorld(const std::string& path, const WorldLoadOptions& options) {
  const std::string ext = detail::LowerExtension(path);
  if (ext == ".yaml" || ext == ".yml") {
    // map_server files are YAML too; they are told apart by their `image:` key.
    const YAML::Node root = detail::YamlReader(path).Load();
    if (root.IsMap() && root["image"]) return LoadMapServerWorld(path, options);
    return LoadNativeYamlWorld(path, options);
  }
  if (ext == ".world" || ext == ".sdf") return LoadGazeboWorld(path, options);
  if (ext == ".json") return LoadHouseExpoWorld(path, options);
  detail::RequireReadableFile(path);
  throw InputError(path, "unknown world file extension '" + ext +
                             "' (expected .yaml, .yml, .world, .sdf or .json)");
}

}  // namespace fleetmap::world
