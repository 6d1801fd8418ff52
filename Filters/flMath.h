// SPDX-License-Identifier: BSD-3-Clause
// The one definition of pi and of the conversions between degrees and
// radians that the algorithms, filters, command-line tool and tests share.
#ifndef flMath_h
#define flMath_h

namespace fl
{

constexpr double Pi = 3.14159265358979323846;

/// The factors, for loops that multiply by them (x * factor rounds
/// differently from x * 180 / pi: keep the form a result was computed with).
constexpr double DegreesPerRadian = 180.0 / Pi;
constexpr double RadiansPerDegree = Pi / 180.0;

/// radians * 180 / pi and degrees * pi / 180, evaluated left to right.
constexpr double toDegrees(double radians)
{
  return radians * 180.0 / Pi;
}
constexpr double toRadians(double degrees)
{
  return degrees * Pi / 180.0;
}

} // namespace fl

#endif
