// Angles: pi and the degree conversions, written once. Files and the command line speak degrees
// (`*_deg` keys and columns); everything inside speaks radians.
#pragma once

namespace tov {

inline constexpr double kPi = 3.14159265358979323846;

/// Degrees to radians, computed as deg * pi / 180.
constexpr double degToRad(double deg) { return deg * kPi / 180.0; }

/// Radians to degrees, computed as rad * 180 / pi.
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

/// Degrees per radian, for scaling many angles by one factor (rad * kDegPerRad may differ from
/// radToDeg(rad) in the last bit).
inline constexpr double kDegPerRad = 180.0 / kPi;

}  // namespace tov
