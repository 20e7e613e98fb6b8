#include "seamster/core/diagnostics.h"

#include <algorithm>

namespace seamster {

void Diagnostics::error(std::string location, std::string message) {
  items_.push_back({Severity::Error, std::move(location), std::move(message)});
}

void Diagnostics::warning(std::string location, std::string message) {
  items_.push_back({Severity::Warning, std::move(location), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::hasErrors() const {
  return std::any_of(items_.begin(), items_.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

std::string formatDiagnostic(const Diagnostic& d, const std::string& file) {
  std::string line = d.severity == Severity::Error ? "error: " : "warning: ";
  line += file;
  if (!d.location.empty()) line += ": " + d.location;
  line += ": " + d.message;
  return line;
}

}  // namespace seamster
