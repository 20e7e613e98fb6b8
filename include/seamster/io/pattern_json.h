// Reading and writing pattern documents in Seamster's JSON format (docs/file-format.md, schema in
// resources/schema/pattern-v1.schema.json). Loading never half-loads: either a complete, validated
// document or none, with every problem found and where it is.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "seamster/core/diagnostics.h"
#include "seamster/pattern/document.h"

namespace seamster {

inline constexpr int kPatternFormatVersion = 1;
inline constexpr const char* kPatternFormatName = "seamster-pattern";

struct PatternLoad {
  std::optional<PatternDocument> document;  ///< set only when there is no error
  Diagnostics diagnostics;                  ///< errors and warnings, each with its location
};

/// Parses, migrates to the current version, reads and validates. Never throws.
PatternLoad parsePattern(const std::string& text);
PatternLoad loadPattern(const std::filesystem::path& path);

/// Canonical text: keys sorted, two-space indentation, trailing newline. Byte-identical for equal documents.
std::string serializePattern(const PatternDocument& doc);
/// Atomic save (temporary file, flush, rename) that keeps the previous file as `path.bak`.
/// Returns an empty string on success, otherwise what went wrong; the old file is untouched on failure.
std::string savePattern(const PatternDocument& doc, const std::filesystem::path& path);

}  // namespace seamster
