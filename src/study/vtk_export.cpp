#include "study/vtk_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "io/atomic_file.hpp"
#include "io/vtk_xml_writer.hpp"

namespace buoysim::study {

namespace {

constexpr int kHullSides = 24;

// buoysim (X north, Y east, Z down) -> ParaView (x east, y north, z up).
void appendZUp(std::vector<double>& out, double x_m, double y_m, double zDown_m) {
  out.push_back(y_m);
  out.push_back(x_m);
  out.push_back(-zDown_m);
}

std::string indexedName(const char* stem, long index, const char* extension) {
  return fmt::format("{}_{:06d}.{}", stem, index, extension);
}

}  // namespace

VtkExport::VtkExport(const Model& model, std::string name, const Frame& reference, std::filesystem::path directory,
                     VtkExportSettings settings)
    : model_(model), name_(std::move(name)), directory_(std::move(directory)), settings_(settings) {
  const auto [minX, maxX] = std::minmax_element(reference.nodeX_m.begin(), reference.nodeX_m.end());
  const auto [minY, maxY] = std::minmax_element(reference.nodeY_m.begin(), reference.nodeY_m.end());
  // A square patch about the line's plan extent, half as wide again on every side (at least
  // the water depth), so that the buoy stays on it as it moves.
  const double span_m = std::max({*maxX - *minX, *maxY - *minY, model.ocean.depth_m()});
  const double side_m = 2.0 * span_m;
  surfaceX0_m_ = 0.5 * (*minX + *maxX) - 0.5 * side_m;
  surfaceY0_m_ = 0.5 * (*minY + *maxY) - 0.5 * side_m;
  surfaceStep_m_ = side_m / (settings_.surfacePoints - 1);
  for (const char* folder : {"line", "buoy", "surface"}) ensureDirectory(directory_ / folder);
}

void VtkExport::add(const Frame& frame) {
  if (given_++ % settings_.every != 0) return;
  const long index = static_cast<long>(times_s_.size());
  writeLine(frame, directory_ / "line" / indexedName("line", index, "vtp"));
  writeBuoy(frame, directory_ / "buoy" / indexedName("buoy", index, "vtp"));
  writeSurface(frame, directory_ / "surface" / indexedName("surface", index, "vts"));
  times_s_.push_back(frame.time_s);
}

void VtkExport::writeLine(const Frame& frame, const std::filesystem::path& path) {
  const int nodes = frame.nodeCount();
  const int elements = nodes - 1;
  std::vector<double> positions, velocities, utilisation(elements, 0.0);
  // Frames read from another simulator's file may carry no velocities: zero then.
  const bool hasVelocities = frame.nodeVelocityX_m_s.size() == static_cast<std::size_t>(nodes);
  for (int i = 0; i < nodes; ++i) {
    appendZUp(positions, frame.nodeX_m[i], frame.nodeY_m[i], frame.nodeZ_m[i]);
    if (hasVelocities)
      appendZUp(velocities, frame.nodeVelocityX_m_s[i], frame.nodeVelocityY_m_s[i], frame.nodeVelocityZ_m_s[i]);
    else
      appendZUp(velocities, 0.0, 0.0, 0.0);
  }
  for (int e = 0; e < elements; ++e)
    if (model_.law[e] == TensionLaw::Synthetic && model_.breakingStrength_N[e] > 0.0)
      utilisation[e] = frame.elementTension_N[e] / model_.breakingStrength_N[e];
  // One line cell per element, so that each carries its element's tension: together the
  // polyline of the rope.
  std::vector<std::int64_t> connectivity, offsets;
  for (int e = 0; e < elements; ++e) {
    connectivity.insert(connectivity.end(), {e, e + 1});
    offsets.push_back(2 * (e + 1));
  }

  VtkXmlFile file("PolyData");
  const std::string points = file.array("Points", positions, 3);
  const std::string pointData = file.array("position", positions, 3) + file.array("velocity", velocities, 3);
  const std::string cellData = file.array("tension", frame.elementTension_N) +
                               file.array("strain", frame.elementStrain) + file.array("utilisation", utilisation);
  const std::string lines = file.array("connectivity", connectivity) + file.array("offsets", offsets);
  file.write(path, fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfLines=\"{}\">\n<PointData Vectors=\"velocity\">"
                               "{}</PointData>\n<CellData Scalars=\"tension\">{}</CellData>\n<Points>{}</Points>\n"
                               "<Lines>{}</Lines>\n</Piece>",
                               nodes, elements, pointData, cellData, points, lines));
}

void VtkExport::writeBuoy(const Frame& frame, const std::filesystem::path& path) {
  // The hull stands upright on node 0 (the paper's buoy does not tilt): a ring of points at
  // its bottom, one at its top, quads for the side and a polygon for each end.
  const double radius_m = 0.5 * model_.buoy.diameter_m;
  const double x_m = frame.nodeX_m.front(), y_m = frame.nodeY_m.front(), bottom_m = frame.nodeZ_m.front();
  std::vector<double> points;
  for (const double z_m : {bottom_m, bottom_m - model_.buoy.height_m})
    for (int k = 0; k < kHullSides; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kHullSides;
      appendZUp(points, x_m + radius_m * std::cos(angle), y_m + radius_m * std::sin(angle), z_m);
    }
  std::vector<std::int64_t> connectivity, offsets;
  for (int k = 0; k < kHullSides; ++k) {
    const int next = (k + 1) % kHullSides;
    connectivity.insert(connectivity.end(), {k, next, kHullSides + next, kHullSides + k});
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  for (const int ring : {0, 1}) {
    for (int k = 0; k < kHullSides; ++k) connectivity.push_back(ring * kHullSides + (ring == 0 ? kHullSides - 1 - k : k));
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  const double draft[] = {frame.buoyDraft_m};
  VtkXmlFile file("PolyData");
  const std::string fieldData = file.array("draft", draft);
  const std::string pointsArray = file.array("Points", points, 3);
  const std::string polys = file.array("connectivity", connectivity) + file.array("offsets", offsets);
  file.write(path, fmt::format("<FieldData>{}</FieldData>\n<Piece NumberOfPoints=\"{}\" NumberOfPolys=\"{}\">\n"
                               "<Points>{}</Points>\n<Polys>{}</Polys>\n</Piece>",
                               fieldData, points.size() / 3, offsets.size(), pointsArray, polys));
}

void VtkExport::writeSurface(const Frame& frame, const std::filesystem::path& path) {
  const int n = settings_.surfacePoints;
  // Single precision: the surface is for the eye, and its files are most of the bytes.
  std::vector<float> points, elevation;
  // eta on the grid in one call (X fastest there), read transposed.
  surfaceElevation_m_.resize(static_cast<std::size_t>(n) * n);
  model_.ocean.elevationGrid_m(surfaceX0_m_, surfaceStep_m_, n, surfaceY0_m_, surfaceStep_m_, n, frame.time_s,
                               surfaceElevation_m_);
  for (int j = 0; j < n; ++j)      // VTK's i runs fastest: i along x (east = buoysim Y)
    for (int i = 0; i < n; ++i) {
      const double x_m = surfaceX0_m_ + j * surfaceStep_m_;
      const double y_m = surfaceY0_m_ + i * surfaceStep_m_;
      const double eta_m = surfaceElevation_m_[static_cast<std::size_t>(i) * n + j];
      points.insert(points.end(), {static_cast<float>(y_m), static_cast<float>(x_m), static_cast<float>(eta_m)});
      elevation.push_back(static_cast<float>(eta_m));
    }
  VtkXmlFile file("StructuredGrid");
  const std::string extent = fmt::format("0 {0} 0 {0} 0 0", n - 1);
  const std::string pointData = file.array("elevation", elevation);
  const std::string pointsArray = file.array("Points", points, 3);
  file.write(path,
             fmt::format("<Piece Extent=\"{}\">\n<PointData Scalars=\"elevation\">{}</PointData>\n<Points>{}</Points>\n"
                         "</Piece>",
                         extent, pointData, pointsArray),
             fmt::format("WholeExtent=\"{}\"", extent));
}

std::filesystem::path VtkExport::finish() {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "<Collection>\n";
  for (std::size_t k = 0; k < times_s_.size(); ++k) {
    const long index = static_cast<long>(k);
    int part = 0;
    for (const std::string& file : {"line/" + indexedName("line", index, "vtp"), "buoy/" + indexedName("buoy", index, "vtp"),
                                   "surface/" + indexedName("surface", index, "vts")})
      text += fmt::format("  <DataSet timestep=\"{}\" part=\"{}\" file=\"{}\"/>\n", times_s_[k], part++,
                          xmlEscaped(file));
  }
  text += "</Collection>\n</VTKFile>\n";
  const std::filesystem::path path = directory_ / (name_ + ".pvd");
  syncFileSystemOf(directory_);  // the frames' files are durable before the file that lists them
  writeFileAtomically(path, text);
  return path;
}

}  // namespace buoysim::study
