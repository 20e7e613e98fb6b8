// What the sewing controller and the 3D view need from a document: its mesh at the chosen particle
// distance, the solver setup built from it (garment_setup.h: positions from each panel's placement
// around the body, SI units) and the body it is sewn onto (the document's scene body, else the default
// size-38 mannequin). Built on the GUI thread; the body's distance field is built by the worker.
#pragma once

#include <QString>
#include <memory>
#include <optional>
#include <string>

#include "seamster/core/diagnostics.h"
#include "seamster/mesh/garment_mesh.h"
#include "seamster/pattern/document.h"
#include "seamster/sim/sim_setup.h"

namespace seamster::app {

/// What a user chooses in the Sewing dock between runs; each run gets a setup built from these.
struct SewingParameters {
  double edge_mm = 20.0;  ///< particle distance: the target mesh edge length (thesis §3.3.3)
  sim::IntegratorKind method = sim::IntegratorKind::ImplicitEuler;
  sim::SewingMethod sewing = sim::SewingMethod::FiveSpring;
  double rampFrames = 45.0;  ///< frames over which the sewing stiffness grows to full (§4.6.1)
  std::string fabric;        ///< a preset for every panel (fabric_presets.h); empty: the pattern's own fabrics
};

struct SewingScene {
  GarmentMesh mesh;
  sim::SimSetup setup;
  std::shared_ptr<const TriMesh> body;  ///< metres; null when sewn without a body
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.hasErrors() && mesh.vertexCount() > 0; }
};

/// The body file a document asks for: its scene body beside the document, or the default mannequin for
/// "default" or none given; empty for "none".
QString bodyPathFor(const PatternDocument& doc, const QString& documentPath);
/// The shipped default mannequin, bodies/mannequin_size38.obj next to the executable or in the source tree.
QString defaultBodyPath();

/// Meshes the document at the parameters' particle distance and builds the solver setup with their method,
/// sewing springs, ramp and fabric (the method's default step settings). `body` is taken as is (the caller
/// loads it once, see loadBodyMesh). An unknown fabric preset is an error.
SewingScene makeSewingScene(const PatternDocument& doc, const SewingParameters& parameters,
                            std::shared_ptr<const TriMesh> body);

/// Loads and prepares a body file; null with the messages in `diag` when it cannot be used.
std::shared_ptr<const TriMesh> loadBodyMesh(const QString& path, Diagnostics& diag);

}  // namespace seamster::app
