// Files that are never half-written: write a temporary file beside the target, flush it to disk, then
// rename it over the target in one step. A crash or a failure at any point leaves the old file intact.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace seamster {

struct AtomicWriteOptions {
  bool keepBackup = true;  ///< copy the previous file to `path.bak` before replacing it
  /// The final step; replaceable so tests can simulate a failure there. Returns 0 on success like rename(2).
  std::function<int(const std::filesystem::path& from, const std::filesystem::path& to)> rename;
};

/// Returns an empty string on success, otherwise a message naming the step that failed.
std::string writeFileAtomically(const std::filesystem::path& path, const std::string& bytes,
                                const AtomicWriteOptions& options = {});

/// Reads a whole file; returns false with a message when it cannot.
bool readFile(const std::filesystem::path& path, std::string& bytes, std::string& error);

}  // namespace seamster
