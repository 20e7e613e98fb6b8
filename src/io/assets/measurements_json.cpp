#include "seamster/io/measurements_json.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "seamster/io/atomic_file.h"

namespace seamster {
namespace {

constexpr double kMaxSizeMm = 3000.0;  // nothing on a person is 3 m long

}  // namespace

std::optional<Measurements> parseMeasurements(const std::string& text, Diagnostics& diag) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded()) {
    diag.error("", "not valid JSON");
    return std::nullopt;
  }
  if (!doc.is_object() || !doc.contains("measurements_mm") || !doc["measurements_mm"].is_object()) {
    diag.error("/measurements_mm", "missing: expected an object of sizes in millimetres");
    return std::nullopt;
  }
  const nlohmann::json& sizes = doc["measurements_mm"];
  Measurements m;
  for (const NamedSize& size : kNamedSizes) {
    const std::string location = std::string("/measurements_mm/") + size.key;
    if (!sizes.contains(size.key)) {
      diag.error(location, "missing");
      continue;
    }
    const nlohmann::json& value = sizes[size.key];
    if (!value.is_number()) {
      diag.error(location, "must be a number of millimetres");
      continue;
    }
    const double mm = value.get<double>();
    if (!std::isfinite(mm) || mm <= 0.0 || mm > kMaxSizeMm) {
      diag.error(location, "must be between 0 and 3000 mm, got " + value.dump());
      continue;
    }
    m.*size.value = mm;
  }
  for (const auto& [key, unused] : sizes.items()) {
    bool known = false;
    for (const NamedSize& size : kNamedSizes) known = known || key == size.key;
    if (!known) diag.warning("/measurements_mm/" + key, "unknown size, ignored");
  }
  if (diag.hasErrors()) return std::nullopt;
  return m;
}

std::optional<Measurements> loadMeasurements(const std::filesystem::path& path, Diagnostics& diag) {
  std::string text, error;
  if (!readFile(path, text, error)) {
    diag.error("", error);
    return std::nullopt;
  }
  return parseMeasurements(text, diag);
}

std::string serializeMeasurements(const Measurements& m) {
  nlohmann::json sizes = nlohmann::json::object();
  for (const NamedSize& size : kNamedSizes) sizes[size.key] = std::round(m.*size.value * 10.0) / 10.0;
  return nlohmann::json{{"measurements_mm", sizes}}.dump(2) + "\n";
}

std::string serializeMeasurementReport(const BodyMeasurement& measurement, LengthUnit unit, bool unitDetected) {
  nlohmann::json report = nlohmann::json::parse(serializeMeasurements(measurement.sizes));
  report["unit"] = std::string(unitSymbol(unit));
  report["unit_detected"] = unitDetected;
  const BodyLandmarks& lm = measurement.landmarks;
  const auto mm = [](double metres) { return std::round(metres * 1e4) / 10.0; };
  report["levels_mm"] = {{"crotch", mm(lm.crotchHeight)}, {"hip", mm(lm.hipHeight)},
                         {"waist", mm(lm.waistHeight)},   {"bust", mm(lm.bustHeight)},
                         {"neck_base", mm(lm.neckBaseHeight)}, {"height", mm(lm.height)}};
  const auto point = [&](const Vec3& p) { return nlohmann::json::array({mm(p.x()), mm(p.y()), mm(p.z())}); };
  report["landmarks_mm"] = {
      {"crotch", point(lm.crotch)},          {"neck_centre", point(lm.neckCentre)},
      {"nape", point(lm.nape)},              {"armpit_left", point(lm.armpitLeft)},
      {"armpit_right", point(lm.armpitRight)}, {"shoulder_left", point(lm.shoulderLeft)},
      {"shoulder_right", point(lm.shoulderRight)}, {"bust_point_left", point(lm.bustPointLeft)},
      {"bust_point_right", point(lm.bustPointRight)}, {"wrist_left", point(lm.wristLeft)},
      {"wrist_right", point(lm.wristRight)}, {"ankle_left", point(lm.ankleLeft)},
      {"ankle_right", point(lm.ankleRight)}};
  return report.dump(2) + "\n";
}

}  // namespace seamster
