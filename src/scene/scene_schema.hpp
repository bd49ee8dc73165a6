// The scene file's format: one field table per section, giving each key, the def member
// it sets and whether it must be written. The loader, the --set overrides and the JSON
// writer all walk these tables, so each key is spelt in exactly one place. The key paths
// are the public contract of scene files and summary.json (documented in scenes/README.md).
#pragma once

#include <array>
#include <concepts>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "scene/scene_def.hpp"

namespace buoysim {

struct Need {
  enum Kind {
    Optional,  // the def's default applies when the key is absent
    Required,  // the key must be written
    NotUsed    // meaningless for this record (EA of a synthetic rope): writing it is an error
  };
  Kind kind = Optional;
  std::string_view why = {};  // for NotUsed: why the key does not apply
};
inline constexpr Need kOptional{};
inline constexpr Need kRequired{Need::Required};

// A segment's 'type' as written. Chain and wire share the linear law (eq. 3); the word is
// kept (SegmentDef::chain) so that reports and drawings can tell them apart.
enum class SegmentType { Synthetic, Chain, Wire };

// The words a scene uses for enum values.
inline const char* sceneWord(WaveType type) { return toString(type); }
inline const char* sceneWord(WaveKinematics rule) { return toString(rule); }
inline const char* sceneWord(IntegratorMethod method) { return toString(method); }
inline const char* sceneWord(CurrentProfileType type) { return toString(type); }
inline const char* sceneWord(TopType type) { return toString(type); }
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
                                     IntegratorMethod::Bdf2};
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

// The segment's 'type' key sets two members (law and chain); this reference reads and
// writes them as one value. Segment is SegmentDef or const SegmentDef.
template <class Segment>
struct SegmentTypeRef {
  using value_type = SegmentType;
  Segment& segment;

  SegmentType get() const {
    if (segment.law == TensionLaw::Synthetic) return SegmentType::Synthetic;
    return segment.chain ? SegmentType::Chain : SegmentType::Wire;
  }
  void set(SegmentType type) const
    requires(!std::is_const_v<Segment>)
  {
    segment.law = type == SegmentType::Synthetic ? TensionLaw::Synthetic : TensionLaw::Linear;
    segment.chain = type == SegmentType::Chain;
  }
};

// A stand-in for a def member that is read and written through get() and set().
template <class T>
concept FieldProxy = requires(const T& proxy) {
  typename T::value_type;
  proxy.get();
};

// S is the record type, const or not, so one table serves reading and writing.
template <class S, class Record>
concept RecordOf = std::same_as<std::remove_const_t<S>, Record>;

// --- The field tables: field(key, member[, need]) once per key, in documentation order.

template <class S, class Field>
  requires RecordOf<S, WaterDef>
void describe(S& water, Field&& field) {
  field("depth_m", water.depth_m);
  field("density_kg_m3", water.density_kg_m3);
  field("gravity_m_s2", water.gravity_m_s2);
}

template <class S, class Field>
  requires RecordOf<S, WaveDef>
void describe(S& waves, Field&& field) {
  field("type", waves.type);
  // Read after 'type', so a reader knows which keys apply when it gets here.
  const WaveType type = waves.type;
  const bool parametric = type == WaveType::None || type == WaveType::Airy || type == WaveType::Jonswap;
  const bool fromTable = type == WaveType::Spectrum || type == WaveType::Record;
  const bool irregular = type == WaveType::Jonswap || fromTable;
  const bool drawn = type == WaveType::Jonswap || type == WaveType::Spectrum;
  constexpr std::string_view kTableSea = "a 'spectrum' or 'record' sea takes its height and period from its file";
  constexpr std::string_view kRegular = "a regular 'airy' wave has one height, period and direction";
  field("height_m", waves.height_m, parametric ? kOptional : Need{Need::NotUsed, kTableSea});
  field("period_s", waves.period_s, parametric ? kOptional : Need{Need::NotUsed, kTableSea});
  field("peak_enhancement", waves.peak_enhancement,
        type == WaveType::Jonswap ? kOptional : Need{Need::NotUsed, "peak_enhancement (gamma) is for 'type: jonswap'"});
  field("file", waves.file,
        fromTable ? kRequired : Need{Need::NotUsed, "file is for 'type: spectrum' and 'type: record'"});
  field("ramp_s", waves.ramp_s);
  field("direction_deg", waves.direction_deg);
  field("spreading", waves.spreading,
        drawn ? kOptional
              : Need{Need::NotUsed, type == WaveType::Record ? "a record at one point is long-crested" : kRegular});
  field("components", waves.components,
        drawn ? kOptional
              : Need{Need::NotUsed, type == WaveType::Record ? "a record's components are its FFT bins" : kRegular});
  field("frequency_min_Hz", waves.frequency_min_Hz, irregular ? kOptional : Need{Need::NotUsed, kRegular});
  field("frequency_max_Hz", waves.frequency_max_Hz, irregular ? kOptional : Need{Need::NotUsed, kRegular});
  field("seed", waves.seed,
        drawn ? kOptional
              : Need{Need::NotUsed, type == WaveType::Record ? "a record has no random draws" : kRegular});
  field("kinematics", waves.kinematics,
        irregular ? kOptional : Need{Need::NotUsed, "a regular 'airy' wave evaluates its kinematics at max(Z, 0)"});
  field("kinematics_grid", waves.kinematics_grid,
        irregular ? kOptional : Need{Need::NotUsed, "a regular 'airy' wave is one component, summed exactly"});
  field("on_line", waves.on_line);
}

template <class S, class Field>
  requires RecordOf<S, CurrentRowDef>
void describe(S& row, Field&& field) {
  field("depth_m", row.depth_m, kRequired);
  field("speed_m_s", row.speed_m_s, kRequired);
  field("direction_deg", row.direction_deg, kRequired);
}

template <class S, class Field>
  requires RecordOf<S, CurrentDef>
void describe(S& current, Field&& field) {
  field("profile", current.profile);
  // Read after 'profile', so a reader knows which keys apply when it gets here.
  const bool table = current.profile == CurrentProfileType::Table;
  constexpr std::string_view kTableOwn = "a 'table' profile takes speed and direction from its rows";
  field("speed_m_s", current.speed_m_s, table ? Need{Need::NotUsed, kTableOwn} : kOptional);
  field("direction_deg", current.direction_deg, table ? Need{Need::NotUsed, kTableOwn} : kOptional);
  field("power_exponent", current.power_exponent,
        current.profile == CurrentProfileType::Power
            ? kOptional
            : Need{Need::NotUsed, "power_exponent is for 'profile: power'"});
  field("table", current.table,
        table ? kRequired : Need{Need::NotUsed, "table is for 'profile: table'"});
}

template <class S, class Field>
  requires RecordOf<S, SeabedDef>
void describe(S& seabed, Field&& field) {
  field("stiffness_N_m", seabed.stiffness_N_m);
  field("friction", seabed.friction);
  field("friction_velocity_m_s", seabed.friction_velocity_m_s);
}

template <class S, class Field>
  requires RecordOf<S, BuoyDef>
void describe(S& buoy, Field&& field) {
  field("mass_kg", buoy.mass_kg);
  field("diameter_m", buoy.diameter_m);
  field("height_m", buoy.height_m);
  field("drag_x", buoy.drag_x);
  field("drag_z", buoy.drag_z);
  field("added_mass_kg", buoy.added_mass_kg);
  field("mast_height_m", buoy.mast_height_m);
}

template <class S, class Field>
  requires RecordOf<S, AxisSinusoidDef>
void describe(S& axis, Field&& field) {
  field("amplitude_m", axis.amplitude_m);
  field("period_s", axis.period_s);
  field("phase_deg", axis.phase_deg);
}

template <class S, class Field>
  requires RecordOf<S, TopDef>
void describe(S& top, Field&& field) {
  field("type", top.type);
  // Read after 'type' and 'motion', so a reader knows which keys apply when it gets here.
  const bool prescribed = top.type == TopType::Prescribed;
  constexpr std::string_view kBuoyTop = "a 'buoy' top moves freely; the motion keys are for 'type: prescribed'";
  const auto forMotion = [&](bool applies, std::string_view why) {
    if (!prescribed) return Need{Need::NotUsed, kBuoyTop};
    return applies ? kOptional : Need{Need::NotUsed, why};
  };
  field("motion", top.motion, prescribed ? kOptional : Need{Need::NotUsed, kBuoyTop});
  const TopMotionType motion = top.motion;
  const bool table = motion == TopMotionType::Table;
  const bool sinusoid = motion == TopMotionType::Sinusoid;
  constexpr std::string_view kTableMean = "a 'table' motion takes its positions from its file";
  field("mean_x_m", top.mean_x_m, forMotion(!table, kTableMean));
  field("mean_y_m", top.mean_y_m, forMotion(!table, kTableMean));
  field("mean_z_m", top.mean_z_m, forMotion(!table, kTableMean));
  constexpr std::string_view kAxes = "x, y and z are the axes of a 'sinusoid' motion";
  field("x", top.x, forMotion(sinusoid, kAxes));
  field("y", top.y, forMotion(sinusoid, kAxes));
  field("z", top.z, forMotion(sinusoid, kAxes));
  field("file", top.file, prescribed && table ? kRequired : forMotion(false, "file is for 'motion: table'"));
  field("ramp_s", top.ramp_s,
        forMotion(motion != TopMotionType::AiryParticle,
                  "an 'airy_particle' top follows the water, ramped in with the waves (waves.ramp_s)"));
}

template <class S, class Field>
  requires RecordOf<S, SegmentDef>
void describe(S& segment, Field&& field) {
  field("name", segment.name);
  field("type", SegmentTypeRef<S>{segment}, kRequired);
  // Read after 'type', so a reader has already set the law when it gets here.
  const bool linear = segment.law == TensionLaw::Linear;
  field("length_m", segment.length_m, kRequired);
  field("diameter_m", segment.diameter_m);
  field("mass_per_length_kg_m", segment.mass_per_length_kg_m);
  field("specific_gravity", segment.specific_gravity);
  field("breaking_strength_N", segment.breaking_strength_N,
        linear ? Need{Need::NotUsed, "B_s is for synthetic segments; chain and wire use axial_stiffness_N"}
               : kOptional);
  field("axial_stiffness_N", segment.axial_stiffness_N,
        linear ? kRequired
               : Need{Need::NotUsed, "EA is for chain and wire segments; a synthetic rope's "
                                     "stiffness follows from breaking_strength_N"});
  field("drag_model", segment.drag_model);
  const bool morison = segment.drag_model == DragModel::Morison;
  constexpr std::string_view kMorisonOnly = "it is a coefficient of 'drag_model: morison'";
  field("drag_normal", segment.drag_normal);
  field("drag_axial", segment.drag_axial, morison ? kOptional : Need{Need::NotUsed, kMorisonOnly});
  field("added_mass", segment.added_mass,
        morison ? Need{Need::NotUsed, "a 'morison' segment takes added_mass_normal and added_mass_axial"}
                : kOptional);
  field("added_mass_normal", segment.added_mass_normal, morison ? kOptional : Need{Need::NotUsed, kMorisonOnly});
  field("added_mass_axial", segment.added_mass_axial, morison ? kOptional : Need{Need::NotUsed, kMorisonOnly});
  field("damping_Ns", segment.damping_Ns);
  field("damping_acts", segment.damping_acts);
}

template <class S, class Field>
  requires RecordOf<S, ClumpDef>
void describe(S& clump, Field&& field) {
  field("at_m", clump.at_m, kRequired);
  field("mass_kg", clump.mass_kg, kRequired);
  field("specific_gravity", clump.specific_gravity);
  field("drag", clump.drag);
  field("area_m2", clump.area_m2);
}

template <class S, class Field>
  requires RecordOf<S, LineDef>
void describe(S& line, Field&& field) {
  field("elements", line.elements);
  field("segments", line.segments, kRequired);
  field("clumps", line.clumps);
}

template <class S, class Field>
  requires RecordOf<S, IntegratorDef>
void describe(S& integrator, Field&& field) {
  field("method", integrator.method);
  field("rtol", integrator.rtol);
  field("atol", integrator.atol);
  field("max_step_s", integrator.max_step_s);
  field("min_step_s", integrator.min_step_s);
}

template <class S, class Field>
  requires RecordOf<S, SimulationDef>
void describe(S& simulation, Field&& field) {
  field("duration_s", simulation.duration_s);
  field("output_dt_s", simulation.output_dt_s);
  field("analysis_start_s", simulation.analysis_start_s);
  field("element_tensions", simulation.element_tensions);
  field("integrator", simulation.integrator);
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
  field("water", scene.model.water);
  field("waves", scene.model.waves);
  field("current", scene.model.current);
  field("seabed", scene.model.seabed);
  field("top", scene.model.top);
  field("buoy", scene.model.buoy,
        scene.model.top.type == TopType::Prescribed
            ? Need{Need::NotUsed, "a prescribed top (top.type: prescribed) has no buoy"}
            : kOptional);
  field("line", scene.model.line, kRequired);
  field("simulation", scene.simulation);
  field("analysis", scene.analysis);
  field("video", scene.video);
  field("camera", scene.camera);
}

// --- What kind of thing a member is, for the code that walks the tables.

struct IgnoreFields {
  template <class T>
  void operator()(std::string_view, T&&, Need = kOptional) const {}
};

template <class T>
concept SceneRecord = requires(T& record) { describe(record, IgnoreFields{}); };

template <class T>
struct IsRecordList : std::false_type {};
template <class Record>
struct IsRecordList<std::vector<Record>> : std::bool_constant<SceneRecord<Record>> {};
template <class T>
concept SceneList = IsRecordList<std::remove_const_t<T>>::value;

// The keys a record accepts, in table order.
template <SceneRecord Record>
std::vector<std::string_view> keysOf() {
  Record record{};
  std::vector<std::string_view> keys;
  describe(record, [&keys](std::string_view key, auto&&, Need = kOptional) { keys.push_back(key); });
  return keys;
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
    KeyUnit{"power_exponent", "-"}, KeyUnit{"friction", "-"},
    KeyUnit{"peak_enhancement", "-"}, KeyUnit{"file", ""},       KeyUnit{"spreading", "-"},
    KeyUnit{"components", "count"}, KeyUnit{"seed", ""},         KeyUnit{"kinematics", ""},
    KeyUnit{"on_line", ""},       KeyUnit{"kinematics_grid", ""},  KeyUnit{"motion", ""},           KeyUnit{"drag_model", ""},   KeyUnit{"damping_acts", ""},
    KeyUnit{"drag_axial", "-"},   KeyUnit{"added_mass_normal", "-"}, KeyUnit{"added_mass_axial", "-"},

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
