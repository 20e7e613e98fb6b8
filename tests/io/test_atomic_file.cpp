// A write that fails at its last step leaves the previous file exactly as it was, and no litter.
#include <gtest/gtest.h>

#include <filesystem>

#include "seamster/io/atomic_file.h"

using namespace seamster;

TEST(AtomicFile, FailedRenameLeavesTheOldFileIntact) {
  const auto dir = std::filesystem::temp_directory_path() / "seamster_test_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto file = dir / "doc.json";
  ASSERT_EQ(writeFileAtomically(file, "old contents\n", {false, {}}), "");

  AtomicWriteOptions failing;
  failing.keepBackup = false;
  failing.rename = [](const std::filesystem::path&, const std::filesystem::path&) {
    errno = EIO;
    return -1;
  };
  const std::string error = writeFileAtomically(file, "new contents that must not appear\n", failing);
  EXPECT_NE(error.find("cannot replace"), std::string::npos) << error;

  std::string bytes, readError;
  ASSERT_TRUE(readFile(file, bytes, readError));
  EXPECT_EQ(bytes, "old contents\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1) << "the temporary file was not cleaned up";
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, UnwritableDirectoryIsReported) {
  EXPECT_NE(writeFileAtomically("/nonexistent-dir/doc.json", "x"), "");
}
