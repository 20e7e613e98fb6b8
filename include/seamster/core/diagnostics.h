// Problems found in user input, each with where it is (a JSON pointer or file:line:col) and what is wrong.
// Loaders collect every problem they can find instead of stopping at the first, and never return a
// half-built result when there is an error.
#pragma once

#include <string>
#include <vector>

namespace seamster {

enum class Severity { Warning, Error };

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string location;  ///< JSON pointer such as "/panels/2/segments/4", or "line 3, column 7"
  std::string message;   ///< what is wrong, in the pattern maker's words
};

class Diagnostics {
 public:
  void error(std::string location, std::string message);
  void warning(std::string location, std::string message);
  void append(const Diagnostics& other);

  bool hasErrors() const;
  const std::vector<Diagnostic>& items() const { return items_; }
  bool empty() const { return items_.empty(); }

 private:
  std::vector<Diagnostic> items_;
};

/// One line per problem: "error: FILE: /panels/2: message" (the CLI's stderr format).
std::string formatDiagnostic(const Diagnostic& d, const std::string& file);

}  // namespace seamster
