#pragma once
// Netpbm greymap (PGM) reading: binary P5 and plain P2, 8 or 16 bits, '#' comments in the
// header (netpbm.sourceforge.net/doc/pgm.html). Used by the map_server loader; internal to
// shared/world. Malformed files throw fleetmap::InputError naming the file and the fault.
#include <cstdint>
#include <string>
#include <vector>

namespace fleetmap::world::detail {

// Row 0 is the top row of the picture, as in the file.
struct GrayImage {
  int width = 0;
  int height = 0;
  int max_value = 255;
  std::vector<std::uint16_t> pixels;  // row-major, width * height values in [0, max_value]

  std::uint16_t At(int row, int col) const {
    return pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(col)];
  }
};

GrayImage ReadPgm(const std::string& path);

}  // namespace fleetmap::world::detail
