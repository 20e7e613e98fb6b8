// Body measurements as JSON: {"measurements_mm": {"bust_girth": 998.4, ...}} with the keys of
// body/measurements.h. Written by `seamster-cli measure --report`, read by `--measurements m.json`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "seamster/body/body.h"
#include "seamster/body/measure.h"
#include "seamster/body/measurements.h"
#include "seamster/core/diagnostics.h"

namespace seamster {

/// Parses the "measurements_mm" object; every one of the eight sizes must be there, positive and
/// below 3 m. Errors carry the JSON pointer of the offending value. Never throws.
std::optional<Measurements> parseMeasurements(const std::string& text, Diagnostics& diag);
std::optional<Measurements> loadMeasurements(const std::filesystem::path& path, Diagnostics& diag);

/// {"measurements_mm": {...}}, keys sorted, two-space indentation, values in mm to 0.1 mm.
std::string serializeMeasurements(const Measurements& m);

/// The report of `seamster-cli measure`: unit_detected, unit, measurements_mm, levels_mm (heights of
/// the girths) and landmarks_mm (points as [x, y, z]).
std::string serializeMeasurementReport(const BodyMeasurement& measurement, LengthUnit unit, bool unitDetected);

/// The eight sizes' keys and values in the order of the thesis (§3.2), for tables and reports.
struct NamedSize {
  const char* key;
  double Measurements::*value;
};
inline constexpr NamedSize kNamedSizes[] = {
    {"bust_girth", &Measurements::bust_girth},
    {"waist_girth", &Measurements::waist_girth},
    {"hip_girth", &Measurements::hip_girth},
    {"neck_base_girth", &Measurements::neck_base_girth},
    {"back_waist_length", &Measurements::back_waist_length},
    {"inside_leg_length", &Measurements::inside_leg_length},
    {"arm_length", &Measurements::arm_length},
    {"height", &Measurements::height},
};

}  // namespace seamster
