// The moored system of one Frame as meshes in the world frame: buoy hull and mast (or a
// spar at its pose, spar_mesh.hpp), clump weights and the anchor block (lit), the rope tube
// coloured by tension (mostly its own colour, so that it can be read against the colour bar)
// and the buoy's light (self-luminous). Physics positions (X, Y, Z down) map to the world's (x, y, z) =
// (X, -Z, Y): nodePosition is the one place that does it.
#pragma once

#include <Eigen/Core>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "core/vec3.hpp"
#include "render/colormap.hpp"
#include "render/mesh_data.hpp"

namespace buoysim {

// World position of a physics point (X, Y, Z down), metres.
Eigen::Vector3f worldPoint(const Vec3& physics_m);
// World position of node i of a frame.
Eigen::Vector3f nodePosition(const Frame& frame, int node);
// Centre of the buoy's cylinder (node 0 is the middle of its bottom).
Eigen::Vector3f buoyCentre(const Model& model, const Frame& frame);
// Tension drawn at each node: the mean of the elements meeting there.
double nodeTension_N(const Frame& frame, int node);

struct SystemLook {
  float ropeRadius_m = 0.2f;  // drawn radius: thicker than the real rope so that it reads
  float clumpRadius_m = 0.5f;
  float anchorHalfWidth_m = 0.8f;
  bool lightOn = true;        // the buoy's flashing light; a spar's lantern by its character
  int hullRows = 1;           // bands up the hull's side (a crest's line across it runs through their vertices)
  // The top is a fairlead whose motion was prescribed (another simulator's coupled point):
  // a small marker there instead of the buoy.
  bool fairleadTop = false;
};

// A look whose rope is a few pixels wide (metresPerPixel at the rope, in a picture of
// height_px lines), and whose light flashes: the point buoy's 0.5 s every 4 s of simulated
// time, like a mark; a spar's lantern as its character says (buoy.light.character).
SystemLook systemLookFor(const Model& model, float metresPerPixel, int height_px, double time_s);

struct SystemMeshes {
  MeshData solids;
  MeshData rope;
  MeshData glowing;
};

void buildSystemMeshes(const Model& model, const Frame& frame, const TensionScale& scale, const SystemLook& look,
                       SystemMeshes& meshes);

}  // namespace buoysim
