#include "args.h"

#include <cmath>
#include <sstream>

namespace seamster::cli {

Args::Args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
      continue;
    }
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), inlineValue;
    const bool hasInline = name.find('=') != std::string::npos;
    if (hasInline) {
      inlineValue = name.substr(name.find('=') + 1);
      name = name.substr(0, name.find('='));
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : specs)
      if (s.name == name) spec = &s;
    if (!spec) throw UsageError("unknown option --" + name);
    if (!spec->takesValue) {
      if (hasInline) throw UsageError("option --" + name + " takes no value");
      values_[name] = "";
    } else if (hasInline) {
      values_[name] = inlineValue;
    } else {
      if (i + 1 >= argv.size()) throw UsageError("option --" + name + " needs a value");
      values_[name] = argv[++i];
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::valueOr(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

double Args::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double d = std::stod(*v, &used);
    if (used != v->size() || !std::isfinite(d)) throw std::invalid_argument(*v);
    return d;
  } catch (const std::exception&) {
    throw UsageError("option --" + name + " expects a number, got '" + *v + "'");
  }
}

int Args::integer(const std::string& name, int fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const int n = std::stoi(*v, &used);
    if (used != v->size()) throw std::invalid_argument(*v);
    return n;
  } catch (const std::exception&) {
    throw UsageError("option --" + name + " expects a whole number, got '" + *v + "'");
  }
}

std::string usageText(const std::string& name, const std::string& synopsis, const std::string& summary,
                      const std::vector<OptionSpec>& specs) {
  std::ostringstream s;
  s << "Usage: seamster-cli " << name << " " << synopsis << "\n\n" << summary << "\n";
  if (!specs.empty()) s << "\nOptions:\n";
  for (const OptionSpec& o : specs) {
    std::string left = "  --" + o.name + (o.takesValue ? " VALUE" : "");
    if (left.size() < 24) left.resize(24, ' ');
    s << left << " " << o.help << "\n";
  }
  s << "  --help                   show this help\n";
  return s.str();
}

}  // namespace seamster::cli
