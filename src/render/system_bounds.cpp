#include "render/system_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/body/spar_frame.hpp"
#include "render/spar_mesh.hpp"
#include "render/system_mesh.hpp"

namespace buoysim {

namespace {

// Room around the anchor node for the drawn anchor block (SystemLook::anchorHalfWidth_m).
constexpr float kAnchorRoom_m = 1.0f;

}  // namespace

SystemBounds boundsOf(std::vector<Eigen::Vector3f> points_m) {
  SystemBounds bounds;
  bounds.min_m = bounds.max_m = points_m.front();
  for (const Eigen::Vector3f& p : points_m) {
    bounds.min_m = bounds.min_m.cwiseMin(p);
    bounds.max_m = bounds.max_m.cwiseMax(p);
  }
  bounds.points_m = std::move(points_m);
  return bounds;
}

SystemBounds systemBounds(const Model& model, const Frame& reference, double waveAmplitude_m,
                          std::span<const Eigen::Vector3f> buoyPositions_m) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < reference.nodeCount(); ++i) points.push_back(nodePosition(reference, i));
  const Eigen::Vector3f anchor = points.back();
  const auto amplitude_m = static_cast<float>(waveAmplitude_m);
  const float reach_m = 0.5f * static_cast<float>(model.buoy.diameter_m) + amplitude_m;
  const float top_m =
      static_cast<float>(model.buoy.height_m + model.buoy.mastHeight_m) + 0.3f + amplitude_m;  // + the lamp
  // By value: the first call's bottom is an element of `points`, which the pushes reallocate.
  const auto addBuoyAt = [&](const Eigen::Vector3f bottom) {
    for (const float dx : {-1.0f, 1.0f}) {
      for (const float dz : {-1.0f, 1.0f}) {
        const Eigen::Vector3f across(dx, 0.0f, dz);
        points.push_back(bottom + reach_m * across - Eigen::Vector3f(0.0f, amplitude_m, 0.0f));
        points.push_back(bottom + reach_m * across + Eigen::Vector3f(0.0f, top_m, 0.0f));
      }
    }
  };
  if (model.hasSpar) {
    // The spar from its keel to its top at the reference's attitude, at the reference's padeye
    // and at each of buoyPositions_m (its padeye there).
    const SparPlacement placement = sparPlacement(model.spar, reference);
    const Eigen::Vector3f padeye = worldPoint(placement.point_m(model.spar.padeye_m));
    const Eigen::Vector3f along = worldPoint(placement.axis()), across = worldPoint(placement.rotation.col(0)),
                          beside = worldPoint(placement.rotation.col(1));
    const double widest_m =
        std::max(0.5 * sparDeck(model.spar).diameter_m, 0.5 * std::sqrt(model.spar.superstructureArea_m2));
    const float sparReach_m = static_cast<float>(widest_m) + amplitude_m;
    const auto addSparAt = [&](const Eigen::Vector3f atPadeye) {
      for (const double s_m : {0.0, sparHeight_m(model.spar)}) {
        const Eigen::Vector3f onAxis = atPadeye + static_cast<float>(s_m - model.spar.padeye_m) * along;
        for (const Eigen::Vector3f& side : {across, Eigen::Vector3f(-across), beside, Eigen::Vector3f(-beside)}) {
          for (const float dy : {-amplitude_m, amplitude_m})
            points.push_back(onAxis + sparReach_m * side + Eigen::Vector3f(0.0f, dy, 0.0f));
        }
      }
    };
    addSparAt(padeye);
    for (const Eigen::Vector3f& at : buoyPositions_m) addSparAt(at);
  } else {
    addBuoyAt(points.front());
    for (const Eigen::Vector3f& bottom : buoyPositions_m) addBuoyAt(bottom);
  }
  for (const float dx : {-1.0f, 1.0f}) {
    for (const float dz : {-1.0f, 1.0f}) {
      points.push_back(anchor + kAnchorRoom_m * Eigen::Vector3f(dx, 1.0f, dz));
    }
  }
  return boundsOf(std::move(points));
}

}  // namespace buoysim
