#include "json_reader.h"

#include <cmath>

namespace seamster::detail {

std::string typeName(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

const nlohmann::json* JsonReader::object(const nlohmann::json& j, const std::string& at,
                                         std::initializer_list<const char*> known) {
  if (!j.is_object()) {
    out_.error(at.empty() ? "/" : at, "expected an object, found " + typeName(j));
    return nullptr;
  }
  const std::set<std::string> names(known.begin(), known.end());
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!names.count(it.key())) out_.warning(at + "/" + it.key(), "unknown field, ignored");
  return &j;
}

const nlohmann::json* JsonReader::required(const nlohmann::json& obj, const char* key, const std::string& at) {
  auto it = obj.find(key);
  if (it == obj.end()) {
    out_.error(at + "/" + key, std::string("required field '") + key + "' is missing");
    return nullptr;
  }
  return &*it;
}

const nlohmann::json* JsonReader::optional(const nlohmann::json& obj, const char* key) const {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const nlohmann::json* JsonReader::array(const nlohmann::json& j, const std::string& at) {
  if (!j.is_array()) {
    out_.error(at, "expected an array, found " + typeName(j));
    return nullptr;
  }
  return &j;
}

std::optional<double> JsonReader::number(const nlohmann::json& j, const std::string& at) {
  if (!j.is_number()) {
    out_.error(at, "expected a number, found " + typeName(j));
    return std::nullopt;
  }
  const double v = j.get<double>();
  if (!std::isfinite(v)) {
    out_.error(at, "number is not finite (NaN or infinite)");
    return std::nullopt;
  }
  return v;
}

std::optional<int> JsonReader::integer(const nlohmann::json& j, const std::string& at) {
  if (!j.is_number_integer() && !j.is_number_unsigned()) {
    out_.error(at, "expected a whole number, found " + (j.is_number() ? std::string("a fraction") : typeName(j)));
    return std::nullopt;
  }
  const auto v = j.get<long long>();
  if (v < -1000000 || v > 1000000) {
    out_.error(at, "whole number " + std::to_string(v) + " is out of range");
    return std::nullopt;
  }
  return static_cast<int>(v);
}

std::optional<std::string> JsonReader::string(const nlohmann::json& j, const std::string& at) {
  if (!j.is_string()) {
    out_.error(at, "expected a string, found " + typeName(j));
    return std::nullopt;
  }
  return j.get<std::string>();
}

std::optional<Vec2> JsonReader::vec2(const nlohmann::json& j, const std::string& at) {
  if (!j.is_array() || j.size() != 2) {
    out_.error(at, "expected a point [x, y], found " + (j.is_array() ? "an array of " + std::to_string(j.size()) : typeName(j)));
    return std::nullopt;
  }
  auto x = number(j[0], at + "/0"), y = number(j[1], at + "/1");
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

std::optional<Vec3> JsonReader::vec3(const nlohmann::json& j, const std::string& at) {
  if (!j.is_array() || j.size() != 3) {
    out_.error(at, "expected a vector [x, y, z], found " + (j.is_array() ? "an array of " + std::to_string(j.size()) : typeName(j)));
    return std::nullopt;
  }
  auto x = number(j[0], at + "/0"), y = number(j[1], at + "/1"), z = number(j[2], at + "/2");
  if (!x || !y || !z) return std::nullopt;
  return Vec3(*x, *y, *z);
}

void JsonReader::readNumber(const nlohmann::json& obj, const char* key, const std::string& at, double& target) {
  if (const auto* j = optional(obj, key))
    if (auto v = number(*j, at + "/" + key)) target = *v;
}

void JsonReader::readString(const nlohmann::json& obj, const char* key, const std::string& at, std::string& target) {
  if (const auto* j = optional(obj, key))
    if (auto v = string(*j, at + "/" + key)) target = *v;
}

}  // namespace seamster::detail
