// The unknowns of the static solvers. With a current of one direction at every depth (or
// none) the equilibrium lies in the vertical plane through the anchor along that direction
// (MODEL.md, "Three dimensions"): two coordinates per node, the distance s along the heading
// and the depth Z, i.e. the 2-D problem rotated. A current whose direction changes with
// depth twists the line out of any plane: then three coordinates per node, X, Y, Z.
// For the heading +X the planar map is exact ((s, 0, Z) and (F_X, F_Z) to the last bit), so a
// scene along +X solves exactly the 2-D statics.
#pragma once

#include "core/model/model.hpp"
#include "core/vec3.hpp"

namespace buoysim {

struct StaticCoordinates {
  bool planar = true;
  Vec3 heading = Vec3::UnitX();  // horizontal unit vector of the plane (planar only)

  int perNode() const { return planar ? 2 : 3; }
  // The point of coordinates q[0 .. perNode).
  Vec3 position(const double* q) const {
    return planar ? Vec3(q[0] * heading.x(), q[0] * heading.y(), q[1]) : Vec3(q[0], q[1], q[2]);
  }
  // The coordinates of a vector (a position or a force): its part in the plane when planar.
  void project(const Vec3& v, double* q) const {
    if (planar) {
      q[0] = v.x() * heading.x() + v.y() * heading.y();
      q[1] = v.z();
    } else {
      q[0] = v.x();
      q[1] = v.y();
      q[2] = v.z();
    }
  }
};

// Planar along the current's one direction (+X in still water), or 3-D.
StaticCoordinates staticCoordinatesFor(const Model& model);

}  // namespace buoysim
