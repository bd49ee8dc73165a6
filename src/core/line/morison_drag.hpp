// Morison-type line drag with normal and axial coefficients, the convention of MoorDyn and
// OrcaFlex (issue 13), beside the paper's Folb-Nelligan loading functions (drag.hpp). Per unit
// length, with V the water's velocity relative to the element, V_t = (V.t) t, V_n = V - V_t:
//   normal  1/2 rho C_dn d     |V_n| V_n   (C_dn on the projected area d per unit length)
//   axial   1/2 rho C_dt pi d  |V_t| V_t   (C_dt on the surface area pi d per unit length)
// over the element's stretched length L (as eq. 15-18), half to each node (eq. 19-20).
#pragma once

#include "core/line/drag.hpp"
#include "core/vec3.hpp"

namespace buoysim {

// normalFactor = 1/2 rho C_dn d, axialFactor = 1/2 rho C_dt pi d (kg/m^2).
Vec3 morisonDrag_N(double normalFactor_kg_m2, double axialFactor_kg_m2, double length_m, const Vec3& t,
                   const Vec3& v);

// Its derivatives at fixed L, in the form of elementDragDerivatives (drag.hpp).
ElementDragDerivatives morisonDragDerivatives(double normalFactor_kg_m2, double axialFactor_kg_m2, double length_m,
                                              const Vec3& t, const Vec3& v);

}  // namespace buoysim
