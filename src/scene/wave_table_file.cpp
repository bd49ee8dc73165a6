#include "scene/wave_table_file.hpp"

#include "scene/data_table_file.hpp"

namespace buoysim {

namespace {

const DataTableFormat kSpectrumFormat{{"frequency", "density"}, {"Hz", "m^2/Hz"}, true, false};
const DataTableFormat kRecordFormat{{"time", "elevation"}, {"s", "m"}, false, true};

}  // namespace

void readWaveTableFile(SceneDef& scene, const std::string& sceneSource, ReadLog& log) {
  WaveDef& waves = scene.model.waves;
  if (waves.type != WaveType::Spectrum && waves.type != WaveType::Record) return;
  if (log.failedAt("waves.file") || log.failedAt("waves.type")) return;
  std::optional<DataFile> file = openDataFile(waves.file, sceneSource, "waves.file", log);
  if (!file) return;
  const bool spectrum = waves.type == WaveType::Spectrum;
  std::vector<std::vector<double>> columns;
  readDataTable(*file, {spectrum ? kSpectrumFormat : kRecordFormat}, "waves.file", log, columns);
  if (columns.empty()) return;
  if (spectrum) {
    waves.spectrum.frequency_Hz = std::move(columns[0]);
    waves.spectrum.density_m2_Hz = std::move(columns[1]);
  } else {
    waves.record.time_s = std::move(columns[0]);
    waves.record.elevation_m = std::move(columns[1]);
  }
}

}  // namespace buoysim
