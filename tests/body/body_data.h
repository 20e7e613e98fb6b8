// Paths of the shared bodies (made outside this project), and loading them once per test program.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "seamster/io/body_import.h"

namespace seamster::test {

inline std::filesystem::path sharedBody(const std::string& relative) {
  return std::filesystem::path(SEAMSTER_SHARED_DATA) / "bodies" / relative;
}

/// The GarmentCode average body (metres, already in the body conventions), loaded once.
inline const TriMesh* meanAllBody() {
  static const BodyLoad load = loadBody(sharedBody("garmentcode/mean_all.obj"));
  return load.body ? &load.body->mesh : nullptr;
}

}  // namespace seamster::test

#define SEAMSTER_REQUIRE_MEAN_ALL(var)                                                             \
  const ::seamster::TriMesh* var = ::seamster::test::meanAllBody();                                \
  if (!var) GTEST_SKIP() << "shared body missing: " << ::seamster::test::sharedBody("garmentcode/mean_all.obj")
