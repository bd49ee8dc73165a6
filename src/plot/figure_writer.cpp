#include "plot/figure_writer.hpp"

#include <unistd.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/atomic_file.hpp"

namespace buoysim {
namespace {

// PLplot opens its output itself, so images are written under this name and renamed.
std::filesystem::path temporaryImagePath(const std::filesystem::path& finalPath) {
  static std::atomic<unsigned long> counter{0};
  std::filesystem::path temporary = finalPath;
  temporary += ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
               std::to_string(counter.fetch_add(1));
  return temporary;
}

std::filesystem::path tablePath(const FigureOutput& output, const std::string& suffix) {
  const std::string stem = suffix.empty() ? output.name : output.name + "_" + suffix;
  return output.directory / (stem + ".csv");
}

void drawImage(const FigureOutput& output, PlotDevice device, const DrawFigure& draw,
               const std::filesystem::path& finalPath) {
  const std::filesystem::path temporary = temporaryImagePath(finalPath);
  try {
    std::lock_guard lock(plplotMutex());
    std::unique_ptr<PlotStream> stream = PlotStream::openFile(device, temporary, output.style);
    stream->pls().adv(0);
    draw(*stream);
    // Destroying the stream ends it and closes the file.
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, finalPath, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + finalPath.string());
  }
}

}  // namespace

FigureFiles writeFigure(const FigureOutput& output, const DrawFigure& draw,
                        std::span<const NamedTable> tables) {
  if (output.name.empty()) throw std::invalid_argument("writeFigure: empty figure name");
  if (output.name.find('%') != std::string::npos) {
    // PLplot would treat '%' as a family-file pattern.
    throw std::invalid_argument("writeFigure: figure name may not contain '%'");
  }
  if (output.devices.empty()) throw std::invalid_argument("writeFigure: no output device");
  ensureDirectory(output.directory);
  FigureFiles files;
  for (const NamedTable& named : tables) {
    const std::filesystem::path path = tablePath(output, named.suffix);
    named.table.writeAtomically(path);
    files.tables.push_back(path);
  }
  for (PlotDevice device : output.devices) {
    const std::filesystem::path path =
        output.directory / (output.name + "." + std::string(fileExtension(device)));
    drawImage(output, device, draw, path);
    files.images.push_back(path);
  }
  return files;
}

}  // namespace buoysim
