#pragma once
// The one place where the units that people use at the edges (configs and
// reports: kRPM, RPM, degrees, N·m/kRPM) are converted to and from SI.
// Everything inside the algorithms is SI: rad, rad/s, A, N·m, s.

namespace servo::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerSecPerRpm = 2.0 * kPi / 60.0;
inline constexpr double kRadPerSecPerKrpm = 1000.0 * kRadPerSecPerRpm;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }
constexpr double rpm_to_rad_per_s(double rpm) { return rpm * kRadPerSecPerRpm; }
constexpr double rad_per_s_to_rpm(double w) { return w / kRadPerSecPerRpm; }
// A viscous friction quoted in N·m/kRPM becomes N·m·s/rad.
constexpr double nm_per_krpm_to_si(double b) { return b / kRadPerSecPerKrpm; }

}  // namespace servo::units
