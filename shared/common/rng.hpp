#pragma once
// Seeded random number generation. Every random choice in fleetmap draws from an Rng built
// from an explicit seed, so that the same seed gives the same run bit for bit (issue 3, sec. 4).
#include <cstdint>
#include <random>

namespace fleetmap {

using Rng = std::mt19937_64;

// A generator for one component, derived from a run seed and a stream id, so that adding
// draws in one component does not change the numbers another component sees.
inline Rng MakeRng(std::uint64_t seed, std::uint64_t stream = 0) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  return Rng(seq);
}

}  // namespace fleetmap
