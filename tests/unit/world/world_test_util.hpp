#pragma once
// Paths of the shipped worlds and test data, and small checks shared by the world tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "shared/geometry/polygon.hpp"

namespace fleetmap::world::testing {

inline std::string WorldPath(const std::string& relative) {
  return std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/" + relative;
}

inline std::string BadWorldPath(const std::string& name) {
  return std::string(FLEETMAP_TEST_DATA_DIR) + "/bad_worlds/" + name;
}

// A fresh folder under the test output directory.
inline std::string OutputDir(const std::string& name) {
  const std::string dir = std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/world/" + name;
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Every ring simple, outers counter-clockwise, holes clockwise.
inline void ExpectValidPolygons(const geometry::MultiPolygon& polygons) {
  int bad = 0;
  for (const geometry::Polygon& p : polygons) {
    bad += !geometry::IsSimple(p.outer) || !geometry::IsCounterClockwise(p.outer);
    for (const geometry::Ring& h : p.holes)
      bad += !geometry::IsSimple(h) || geometry::IsCounterClockwise(h);
  }
  EXPECT_EQ(bad, 0);
}

}  // namespace fleetmap::world::testing
