#include "pattern_migration.h"

#include <functional>
#include <vector>

#include "seamster/io/pattern_json.h"

namespace seamster::detail {

namespace {

using MigrationStep = std::function<void(nlohmann::json&)>;

// steps()[k] migrates version k+1 to version k+2.
const std::vector<MigrationStep>& steps() {
  static const std::vector<MigrationStep> chain;
  static_assert(kPatternFormatVersion == 1, "add the migration step for the new version here");
  return chain;
}

}  // namespace

bool migratePattern(nlohmann::json& j, int fromVersion, Diagnostics& out) {
  if (fromVersion > kPatternFormatVersion) {
    out.error("/version", "file is format version " + std::to_string(fromVersion) +
                              ", newer than this Seamster understands (" + std::to_string(kPatternFormatVersion) +
                              "); open it with a newer Seamster");
    return false;
  }
  if (fromVersion < 1) {
    out.error("/version", "unknown format version " + std::to_string(fromVersion) + " (versions start at 1)");
    return false;
  }
  for (int v = fromVersion; v < kPatternFormatVersion; ++v) {
    steps()[static_cast<std::size_t>(v - 1)](j);
    j["version"] = v + 1;
  }
  return true;
}

}  // namespace seamster::detail
