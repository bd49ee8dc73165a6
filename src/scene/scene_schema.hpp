// The scene file's format: one field table per section, giving each key, the def member
// it sets and whether it must be written; the model's and the run's tables are in
// core/model/model_schema.hpp. The loader, the --set overrides, the JSON writer and the
// validation all walk these tables, so each key is spelt in exactly one place. The key paths
// are the public contract of scene files and summary.json (documented in scenes/README.md).
#pragma once

#include <array>
#include <concepts>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/model/model_schema.hpp"
#include "scene/scene_def.hpp"

namespace buoysim {

// The words a scene uses for enum values.
inline const char* sceneWord(WaveType type) { return toString(type); }
inline const char* sceneWord(WaveKinematics rule) { return toString(rule); }
inline const char* sceneWord(IntegratorMethod method) { return toString(method); }
inline const char* sceneWord(CurrentProfileType type) { return toString(type); }
inline const char* sceneWord(TopType type) { return toString(type); }
inline const char* sceneWord(AnchorType type) { return toString(type); }
inline const char* sceneWord(BuoyModelType model) { return toString(model); }
inline const char* sceneWord(WindProfileType profile) { return toString(profile); }
inline const char* sceneWord(TopMotionType type) { return toString(type); }
inline const char* sceneWord(DragModel model) { return toString(model); }
inline const char* sceneWord(DampingActs acts) { return toString(acts); }
constexpr const char* sceneWord(SegmentType type) {
  switch (type) {
    case SegmentType::Synthetic: return "synthetic";
    case SegmentType::Chain: return "chain";
    case SegmentType::Wire: return "wire";
  }
  return "unknown";
}
constexpr const char* sceneWord(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Perspective: return "perspective";
    case CameraPreset::Side: return "side";
    case CameraPreset::Top: return "top";
    case CameraPreset::Follow: return "follow";
  }
  return "unknown";
}

constexpr const char* sceneWord(VideoLayout layout) {
  switch (layout) {
    case VideoLayout::Plain: return "plain";
    case VideoLayout::Report: return "report";
  }
  return "unknown";
}

// The values a scene may name, in the order messages list them.
template <class E>
struct EnumValues;
template <>
struct EnumValues<WaveType> {
  static constexpr std::array values{WaveType::Airy, WaveType::Jonswap, WaveType::Spectrum, WaveType::Record,
                                     WaveType::None};
};
template <>
struct EnumValues<WaveKinematics> {
  static constexpr std::array values{WaveKinematics::Wheeler, WaveKinematics::Clamp};
};
template <>
struct EnumValues<CurrentProfileType> {
  static constexpr std::array values{CurrentProfileType::Uniform, CurrentProfileType::Power,
                                     CurrentProfileType::Table};
};
template <>
struct EnumValues<TopType> {
  static constexpr std::array values{TopType::Buoy, TopType::Prescribed};
};
template <>
struct EnumValues<WindProfileType> {
  static constexpr std::array values{WindProfileType::Uniform, WindProfileType::Power};
};
template <>
struct EnumValues<BuoyModelType> {
  static constexpr std::array values{BuoyModelType::Point, BuoyModelType::Spar};
};
template <>
struct EnumValues<AnchorType> {
  static constexpr std::array values{AnchorType::Fixed, AnchorType::Sinker};
};
template <>
struct EnumValues<TopMotionType> {
  static constexpr std::array values{TopMotionType::Sinusoid, TopMotionType::AiryParticle, TopMotionType::Table};
};
template <>
struct EnumValues<DragModel> {
  static constexpr std::array values{DragModel::LoadingFunctions, DragModel::Morison};
};
template <>
struct EnumValues<DampingActs> {
  static constexpr std::array values{DampingActs::WhileTaut, DampingActs::Always};
};
template <>
struct EnumValues<SegmentType> {
  static constexpr std::array values{SegmentType::Synthetic, SegmentType::Chain, SegmentType::Wire};
};
template <>
struct EnumValues<IntegratorMethod> {
  static constexpr std::array values{IntegratorMethod::Dopri5, IntegratorMethod::CashKarp,
                                     IntegratorMethod::Bdf2, IntegratorMethod::GeneralizedAlpha};
};
template <>
struct EnumValues<CameraPreset> {
  static constexpr std::array values{CameraPreset::Perspective, CameraPreset::Side, CameraPreset::Top,
                                     CameraPreset::Follow};
};

template <>
struct EnumValues<VideoLayout> {
  static constexpr std::array values{VideoLayout::Plain, VideoLayout::Report};
};

template <class E>
concept SceneEnum = requires { EnumValues<E>::values; };

template <SceneEnum E>
std::vector<std::string_view> enumWords() {
  std::vector<std::string_view> words;
  for (E value : EnumValues<E>::values) words.emplace_back(sceneWord(value));
  return words;
}

template <class S, class Field>
  requires RecordOf<S, AnalysisDef>
void describe(S& analysis, Field&& field) {
  field("storm_duration_s", analysis.storm_duration_s);
}

template <class S, class Field>
  requires RecordOf<S, VideoDef>
void describe(S& video, Field&& field) {
  field("start_s", video.start_s);
  field("duration_s", video.duration_s);
  field("fps", video.fps);
  field("width", video.width);
  field("height", video.height);
  field("msaa", video.msaa);
  field("mp4", video.mp4);
  field("png", video.png);
  field("crf", video.crf);
  field("preset", video.preset);
  field("title", video.title);
  field("tension_min_N", video.tension_min_N);
  field("tension_max_N", video.tension_max_N);
  field("layout", video.layout);
  field("panel_fraction", video.panel_fraction);
}

template <class S, class Field>
  requires RecordOf<S, CameraDef>
void describe(S& camera, Field&& field) {
  field("preset", camera.preset);
  field("azimuth_deg", camera.azimuth_deg);
  field("elevation_deg", camera.elevation_deg);
  field("distance_m", camera.distance_m);
  field("fov_deg", camera.fov_deg);
  field("target_x_m", camera.target_x_m);
  field("target_z_m", camera.target_z_m);
  field("auto_target", camera.auto_target);
}

// The whole file. The model's sections sit at the top level, beside the run's.
template <class S, class Field>
  requires RecordOf<S, SceneDef>
void describe(S& scene, Field&& field) {
  field("name", scene.name, kRequired);
  field("description", scene.description);
  describe(scene.model, field);  // water, waves, current, seabed, anchor, top, buoy, line
  field(kSimulationKey, scene.simulation);
  field("analysis", scene.analysis);
  field("video", scene.video);
  field("camera", scene.camera);
}

// --- Units, for `buoysim check`. A key names its unit by its suffix (depth_m,
// stiffness_N_m); the keys without one are listed with theirs. An empty unit marks a
// word, switch or text; "-" a dimensionless number.

struct KeyUnit {
  std::string_view key;  // a suffix in kUnitSuffixes, a whole key in kUnitsOfPlainKeys
  std::string_view unit;
};

// Longest first, so that "_kg_m3" wins over "_m3" and "_m_s" over "_s".
inline constexpr std::array kUnitSuffixes{
    KeyUnit{"_Pa_s_m", "Pa s/m"}, KeyUnit{"_Pa_m", "Pa/m"},
    KeyUnit{"_kg_m3", "kg/m^3"}, KeyUnit{"_m_s2", "m/s^2"}, KeyUnit{"_kg_m", "kg/m"}, KeyUnit{"_m_s", "m/s"},
    KeyUnit{"_Hz", "Hz"},
    KeyUnit{"_N_m", "N/m"},      KeyUnit{"_deg", "deg"},    KeyUnit{"_Ns", "N s"},    KeyUnit{"_m2", "m^2"},
    KeyUnit{"_kg", "kg"},        KeyUnit{"_N", "N"},        KeyUnit{"_m", "m"},       KeyUnit{"_s", "s"},
};

inline constexpr std::array kUnitsOfPlainKeys{
    KeyUnit{"name", ""},          KeyUnit{"description", ""},      KeyUnit{"type", ""},
    KeyUnit{"method", ""},        KeyUnit{"preset", ""},           KeyUnit{"title", ""},
    KeyUnit{"element_tensions", ""}, KeyUnit{"mp4", ""},           KeyUnit{"png", ""},
    KeyUnit{"auto_target", ""},   KeyUnit{"drag_x", "-"},          KeyUnit{"drag_z", "-"},
    KeyUnit{"specific_gravity", "-"}, KeyUnit{"drag_normal", "-"}, KeyUnit{"added_mass", "-"},
    KeyUnit{"drag", "-"},         KeyUnit{"rtol", "-"},            KeyUnit{"atol", "m, m/s"},
    KeyUnit{"elements", "count"}, KeyUnit{"fps", "1/s"},           KeyUnit{"width", "px"},
    KeyUnit{"height", "px"},      KeyUnit{"msaa", "samples"},      KeyUnit{"crf", "-"},
    KeyUnit{"layout", ""},        KeyUnit{"panel_fraction", "-"},  KeyUnit{"profile", ""},
    KeyUnit{"power_exponent", "-"}, KeyUnit{"friction", "-"},  KeyUnit{"damping_ratio", "-"},
    KeyUnit{"peak_enhancement", "-"}, KeyUnit{"file", ""},       KeyUnit{"spreading", "-"},
    KeyUnit{"components", "count"}, KeyUnit{"seed", ""},         KeyUnit{"kinematics", ""},
    KeyUnit{"on_line", ""},       KeyUnit{"kinematics_grid", ""},  KeyUnit{"motion", ""},           KeyUnit{"drag_model", ""},   KeyUnit{"damping_acts", ""},
    KeyUnit{"drag_axial", "-"},   KeyUnit{"added_mass_normal", "-"}, KeyUnit{"added_mass_axial", "-"},
    KeyUnit{"model", ""},         KeyUnit{"character", ""},        KeyUnit{"standard", ""},
    KeyUnit{"M", "-"},            KeyUnit{"K", "-"},

};

// The unit of a leaf key (its last path step); nothing for a key neither list knows.
constexpr std::optional<std::string_view> unitOfKey(std::string_view key) {
  for (const KeyUnit& plain : kUnitsOfPlainKeys)
    if (plain.key == key) return plain.unit;
  for (const KeyUnit& suffix : kUnitSuffixes)
    if (key.size() > suffix.key.size() && key.ends_with(suffix.key)) return suffix.unit;
  return std::nullopt;
}
static_assert(unitOfKey("density_kg_m3") == "kg/m^3" && unitOfKey("speed_m_s") == "m/s" &&
              unitOfKey("mass_per_length_kg_m") == "kg/m" && unitOfKey("length_m") == "m");

}  // namespace buoysim
