// Units and shared constants (docs/design.md §1): m = a = v0 = 1; T is the kinetic energy per
// particle.
#pragma once
#include <numbers>

namespace granflux {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDiameter = 1.0;
// Hexagonal close packing of disks, pi / (2 sqrt 3).
inline constexpr double kClosePacking = 0.9068996821171089;

inline constexpr double area_fraction(double n) { return kPi * n * kDiameter * kDiameter / 4.0; }
inline constexpr double number_density(double phi) {
  return 4.0 * phi / (kPi * kDiameter * kDiameter);
}

}  // namespace granflux
