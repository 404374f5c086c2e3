#include "tools/fleetmap/output_files.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "shared/common/errors.hpp"

namespace fleetmap::cli {

void PrepareOutputDir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create output directory: " + ec.message());
  const auto probe = std::filesystem::path(dir) / ".fleetmap_write_probe";
  if (!std::ofstream(probe)) throw InputError(dir, "output directory is not writable");
  std::filesystem::remove(probe, ec);
}

std::string OutputPath(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

void WriteJsonFile(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw InputError(path, "cannot write file");
}

}  // namespace fleetmap::cli
