// A typed walk over a nlohmann::json tree that records every problem with its JSON pointer instead of
// throwing, so one load reports all the mistakes in a file. Internal to io/.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seamster/core/diagnostics.h"
#include "seamster/core/types.h"

namespace seamster::detail {

class JsonReader {
 public:
  explicit JsonReader(Diagnostics& out) : out_(out) {}

  /// The object at `j`, or nullptr (and an error) when `j` is not an object. Unknown keys become warnings.
  const nlohmann::json* object(const nlohmann::json& j, const std::string& at, std::initializer_list<const char*> known);
  /// A member that must exist; nullptr with an error otherwise.
  const nlohmann::json* required(const nlohmann::json& obj, const char* key, const std::string& at);
  const nlohmann::json* optional(const nlohmann::json& obj, const char* key) const;
  const nlohmann::json* array(const nlohmann::json& j, const std::string& at);

  std::optional<double> number(const nlohmann::json& j, const std::string& at);
  std::optional<int> integer(const nlohmann::json& j, const std::string& at);
  std::optional<std::string> string(const nlohmann::json& j, const std::string& at);
  std::optional<Vec2> vec2(const nlohmann::json& j, const std::string& at);
  std::optional<Vec3> vec3(const nlohmann::json& j, const std::string& at);

  /// Reads `obj[key]` into `target` when present (optional member), reporting a type error otherwise.
  void readNumber(const nlohmann::json& obj, const char* key, const std::string& at, double& target);
  void readString(const nlohmann::json& obj, const char* key, const std::string& at, std::string& target);

  Diagnostics& diagnostics() { return out_; }

 private:
  Diagnostics& out_;
};

std::string typeName(const nlohmann::json& j);

}  // namespace seamster::detail
