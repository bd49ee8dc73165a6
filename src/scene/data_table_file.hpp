// The data files a scene names (waves.file, top.file): CSV in the project's format — a
// header line, a units line, then rows — with '#' comment lines and blank lines allowed
// anywhere, numbers as strict as the scene's. The path is relative to the scene file's folder.
// Problems are logged at the data file's line and column; a file that cannot be opened at the
// scene's key.
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/read_log.hpp"

namespace buoysim {

// One accepted layout of a table: its column names (the header line) and units.
struct DataTableFormat {
  std::vector<std::string_view> names;
  std::vector<std::string_view> units;
  bool nonNegative = false;   // every column >= 0
  bool constantStep = false;  // the first column at one step
};

// An opened data file and the name messages give it.
struct DataFile {
  std::ifstream stream;
  std::string shown;
};

// Where a data file `given` in the scene at sceneSource is: itself when absolute, else in the
// scene file's folder (an assessment ships these files to Dask workers, study/assessment/).
std::filesystem::path dataFilePath(const std::string& given, const std::string& sceneSource);

// Opens `given` at dataFilePath; logs at keyPath and returns nothing if it cannot.
std::optional<DataFile> openDataFile(const std::string& given, const std::string& sceneSource,
                                     const std::string& keyPath, ReadLog& log);

// Reads the rows of a table of one of `formats` (chosen by the header line's column count;
// all of one count share their names) into columns (one vector per column of the format read).
// The first column strictly increases. Returns false when a problem was logged.
bool readDataTable(DataFile& file, const std::vector<DataTableFormat>& formats, const std::string& keyPath,
                   ReadLog& log, std::vector<std::vector<double>>& columns);

}  // namespace buoysim
