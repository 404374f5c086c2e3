#include "shared/world/raster_contours.hpp"

#include <array>
#include <cstdint>

namespace fleetmap::world::detail {

namespace {

// Directions of boundary edges between grid corners; corner (r, c) is the top-left corner of
// pixel (r, c). kUp decreases r (increases y).
enum Dir : std::uint8_t { kRight = 0, kUp = 1, kLeft = 2, kDown = 3 };
constexpr std::array<int, 4> kDr{0, -1, 0, 1};
constexpr std::array<int, 4> kDc{1, 0, -1, 0};

class Tracer {
 public:
  Tracer(const std::vector<bool>& mask, int width, int height)
      : mask_(mask),
        w_(width),
        h_(height),
        out_(static_cast<std::size_t>(width + 1) * static_cast<std::size_t>(height + 1), 0) {
    for (int r = 0; r < h_; ++r)
      for (int c = 0; c < w_; ++c) {
        if (!Set(r, c)) continue;
        // Counter-clockwise around the pixel, only where the neighbour is clear.
        if (!Set(r + 1, c)) Mark(r + 1, c, kRight);
        if (!Set(r, c + 1)) Mark(r + 1, c + 1, kUp);
        if (!Set(r - 1, c)) Mark(r, c + 1, kLeft);
        if (!Set(r, c - 1)) Mark(r, c, kDown);
      }
    all_ = out_;
  }

  std::vector<geometry::Ring> Trace(double cell) {
    std::vector<geometry::Ring> rings;
    for (int r = 0; r <= h_; ++r)
      for (int c = 0; c <= w_; ++c)
        while (out_[Index(r, c)] != 0) rings.push_back(TraceFrom(r, c, cell));
    return rings;
  }

 private:
  bool Set(int r, int c) const {
    return r >= 0 && c >= 0 && r < h_ && c < w_ &&
           mask_[static_cast<std::size_t>(r) * static_cast<std::size_t>(w_) +
                 static_cast<std::size_t>(c)];
  }
  std::size_t Index(int r, int c) const {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(w_ + 1) +
           static_cast<std::size_t>(c);
  }
  void Mark(int r, int c, Dir d) { out_[Index(r, c)] |= static_cast<std::uint8_t>(1u << d); }

  // The edge that follows an edge arriving in direction `incoming`: at a corner with two
  // outgoing edges (diagonal pixels) turn left, i.e. keep going around the same set pixel.
  // Decided on the original edge set, so successors form a permutation whose cycles are rings.
  Dir Next(std::size_t index, Dir incoming) const {
    const std::uint8_t bits = all_[index];
    const Dir left = static_cast<Dir>((incoming + 1) % 4);
    if (bits & (1u << left)) return left;
    for (int d = 0; d < 4; ++d)
      if (bits & (1u << d)) return static_cast<Dir>(d);
    return incoming;  // unreachable: every corner entered has an edge leaving it
  }

  geometry::Ring TraceFrom(int r0, int c0, double cell) {
    std::vector<std::array<int, 2>> corners;
    std::vector<Dir> dirs;
    int r = r0, c = c0;
    Dir dir = kRight;
    while ((out_[Index(r, c)] & (1u << dir)) == 0) dir = static_cast<Dir>(dir + 1);
    const Dir start_dir = dir;
    while (true) {
      corners.push_back({r, c});
      dirs.push_back(dir);
      out_[Index(r, c)] &= static_cast<std::uint8_t>(~(1u << dir));
      r += kDr[dir];
      c += kDc[dir];
      dir = Next(Index(r, c), dir);
      if (r == r0 && c == c0 && dir == start_dir) break;
    }
    geometry::Ring ring;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      if (dirs[(i + dirs.size() - 1) % dirs.size()] == dirs[i]) continue;  // collinear
      ring.emplace_back(corners[i][1] * cell, (h_ - corners[i][0]) * cell);
    }
    return ring;
  }

  const std::vector<bool>& mask_;
  int w_;
  int h_;
  std::vector<std::uint8_t> out_;  // bit d set: an untraced boundary edge leaves in dir d
  std::vector<std::uint8_t> all_;  // every boundary edge, traced or not
};

}  // namespace

std::vector<geometry::Ring> TraceContours(const std::vector<bool>& mask, int width, int height,
                                          double cell) {
  return Tracer(mask, width, height).Trace(cell);
}

}  // namespace fleetmap::world::detail
