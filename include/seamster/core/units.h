// Unit conversions at the one boundary between pattern space (millimetres) and simulation (SI).
#pragma once

namespace seamster::units {

inline constexpr double kMetresPerMillimetre = 1e-3;
inline constexpr double kMillimetresPerMetre = 1e3;
inline constexpr double kSquareMillimetresPerSquareCentimetre = 100.0;
inline constexpr double kKilogramsPerGram = 1e-3;

constexpr double mmToM(double mm) { return mm * kMetresPerMillimetre; }
constexpr double mToMm(double m) { return m * kMillimetresPerMetre; }
/// Areal density: grams per square metre to kilograms per square metre.
constexpr double gsmToKgPerM2(double gsm) { return gsm * kKilogramsPerGram; }

}  // namespace seamster::units
