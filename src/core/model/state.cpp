#include "core/model/state.hpp"

namespace buoysim {

Vec3 State::position_m(const Model& model, int node) const {
  if (node >= model.freeNodeCount()) return model.anchor_m;
  return StateLayout::position(lineState(model, y), node);
}

Vec3 State::velocity_m_s(const Model& model, int node) const {
  if (node >= model.freeNodeCount()) return Vec3::Zero();
  return StateLayout::velocity(lineState(model, y), node);
}

}  // namespace buoysim
