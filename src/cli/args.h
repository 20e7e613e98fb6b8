// A small command-line parser for seamster-cli subcommands: positional arguments, --flags and
// --options with values, with usage errors reported as exceptions the dispatcher turns into exit code 2.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace seamster::cli {

/// Exit codes: 0 success, 1 invalid input, 2 usage error.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInvalidInput = 1;
inline constexpr int kExitUsage = 2;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;  ///< without the leading dashes
  bool takesValue = true;
  std::string help;
};

class Args {
 public:
  /// Parses argv after the subcommand name. "--help" is always accepted.
  Args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs);

  bool help() const { return help_; }
  bool flag(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::string valueOr(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;  ///< throws UsageError when not a number
  int integer(const std::string& name, int fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  bool help_ = false;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

/// "Usage: seamster-cli NAME SYNOPSIS" followed by the options' help lines.
std::string usageText(const std::string& name, const std::string& synopsis, const std::string& summary,
                      const std::vector<OptionSpec>& specs);

}  // namespace seamster::cli
