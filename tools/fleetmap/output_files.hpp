#pragma once
// Output files of the `fleetmap` verbs: the output directory is created and probed before any
// work starts (so a bad --out fails at once, naming the path), and JSON is written in one
// place. Errors are fleetmap::InputError naming the path.
#include <nlohmann/json.hpp>

#include <string>

namespace fleetmap::cli {

// Creates `dir` if missing and checks that a file can be written in it.
void PrepareOutputDir(const std::string& dir);
// `dir`/`name` as a string.
std::string OutputPath(const std::string& dir, const std::string& name);
// Writes `j` indented by 2, with a final newline.
void WriteJsonFile(const std::string& path, const nlohmann::json& j);

}  // namespace fleetmap::cli
