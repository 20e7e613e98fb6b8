// Loading a scene for the solver benchmarks: a pattern from patterns/, meshed at a given edge length,
// with the default mannequin (bodies/mannequin_size38.obj) as its collider when the scene has a body.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "seamster/body/distance_field.h"
#include "seamster/io/body_import.h"
#include "seamster/io/pattern_json.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/sim/body_collider.h"
#include "seamster/sim/garment_setup.h"

namespace seamster::bench {

inline sim::SimSetup loadScene(const std::string& pattern, double edge_mm, bool withBody) {
  const PatternLoad load = loadPattern(std::string(SEAMSTER_PATTERNS) + "/" + pattern);
  if (!load.document) throw std::runtime_error("cannot load " + pattern);
  MeshOptions options;
  options.edgeLength_mm = edge_mm;
  sim::SimSetup setup = sim::makeGarmentSetup(*load.document, meshPattern(*load.document, options));
  if (withBody) {
    const std::filesystem::path body = std::filesystem::path(SEAMSTER_BODIES) / "mannequin_size38.obj";
    BodyLoad b = loadBody(body);
    if (!b.body) throw std::runtime_error("cannot load the body " + body.string());
    setup.colliders.push_back(sim::makeBodyCollider(std::make_shared<const DistanceField>(DistanceField::build(b.body->mesh))));
  }
  return setup;
}

}  // namespace seamster::bench
