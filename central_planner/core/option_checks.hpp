#pragma once
// Range checks shared by the planner's Validate(options) functions: each throws
// std::invalid_argument naming the owner and the field, e.g.
// "utility: scale_s must be finite and >= 0, got -1.000000".
#include <cmath>
#include <stdexcept>
#include <string>

namespace fleetmap::planner {

inline void RequireNonNegative(const char* owner, double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string(owner) + ": " + name +
                                " must be finite and >= 0, got " + std::to_string(value));
  }
}

inline void RequireFraction(const char* owner, double value, const char* name) {
  if (!(value >= 0.0 && value <= 1.0)) {
    throw std::invalid_argument(std::string(owner) + ": " + name + " must be in [0, 1], got " +
                                std::to_string(value));
  }
}

}  // namespace fleetmap::planner
