// Frames per second of the renderer and the video writers on the paper's system: render
// only, + readback, + PNG sequence, + MP4 encode as `render` and `run` do it (VideoRecorder:
// the encoder on its own thread while the next frame is drawn), and + MP4 encoded on the
// drawing thread after each frame ("serial", the way before the encoder had a thread), at
// 1280x720 and 1920x1080, with and without 4x MSAA, for the plain layout and the report
// layout (3-D view plus PLplot panels; "render" is not separable there and shows "-").
// Frames come from the real simulation (statics, then the dynamics sampled at 30 frames/s
// from t = 120 s). Prints a table with the machine's load; `--samples DIR` also writes a
// few PNG frames of each camera preset to look at.
#include <fmt/core.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl.hpp"
#include "render/render_settings.hpp"
#include "render/video_recorder.hpp"
#include "machine_load.hpp"
#include "report/report_compositor.hpp"
#include "video/mp4_encoder.hpp"
#include "video/png_sequence_writer.hpp"

namespace {

using namespace buoysim;
using Clock = std::chrono::steady_clock;

ModelDef paperModelDef() {
  ModelDef def;
  def.line.segments.push_back(SegmentDef{});
  def.line.clumps.push_back(ClumpDef{});
  return def;
}

std::vector<Frame> simulateFrames(const Model& model, const StaticsResult& statics, double start_s, int count) {
  SimulationDef simulation;
  simulation.duration_s = start_s + count / 30.0 + 1.0;
  std::vector<double> times;
  for (int k = 0; k < count; ++k) times.push_back(start_s + k / 30.0);
  std::vector<Frame> frames;
  simulate(model, simulation, statics.state, times, [&](const Frame& f) {
    frames.push_back(f);
    return true;
  });
  return frames;
}

enum class Stage { Draw, Readback, Png, Mp4, Mp4Serial };
enum class Layout { Plain, Report };
constexpr double kPanelFraction = 0.4;  // the scenes' default video.panel_fraction

std::unique_ptr<FramePainter> makePainter(const Model& model, const Frame& reference, const std::vector<Frame>& frames,
                                          const RenderSettings& picture, Layout layout) {
  if (layout == Layout::Plain) return std::make_unique<FrameRenderer>(model, picture, "paper", reference);
  ReportPreview preview;
  for (const Frame& frame : frames) preview.add(frame);
  return std::make_unique<ReportCompositor>(model, picture, kPanelFraction, "paper", reference, std::move(preview));
}

double measure(const Model& model, const Frame& reference, const std::vector<Frame>& frames,
               const RenderSettings& picture, Layout layout, Stage stage, const std::filesystem::path& scratch) {
  const std::unique_ptr<FramePainter> painter = makePainter(model, reference, frames, picture, layout);
  auto* renderer = dynamic_cast<FrameRenderer*>(painter.get());
  if (stage == Stage::Draw && renderer == nullptr) return -1.0;  // not separable
  // Warm-up: llvmpipe compiles shader variants on first use.
  for (std::size_t i = 0; i < 3 && i < frames.size(); ++i) painter->render(frames[i]);
  const auto start = Clock::now();
  if (stage == Stage::Draw || stage == Stage::Readback) {
    for (const Frame& frame : frames) {
      if (stage == Stage::Draw) {
        renderer->draw(frame);
        glFinish();
      } else {
        painter->render(frame);
      }
    }
  } else if (stage == Stage::Mp4Serial) {
    Mp4Settings settings;
    settings.width = painter->width();
    settings.height = painter->height();
    Mp4Encoder encoder(scratch / "serial.mp4", settings);
    for (const Frame& frame : frames) encoder.write(painter->render(frame));
    encoder.finish();
  } else {
    RecorderOutputs outputs;
    if (stage == Stage::Png) outputs.pngDirectory = scratch / "frames";
    if (stage == Stage::Mp4) outputs.mp4 = scratch / "bench.mp4";
    VideoRecorder recorder(*painter, outputs);
    for (const Frame& frame : frames) recorder.addFrame(frame);
    recorder.finish();
    std::filesystem::remove_all(scratch / "frames");
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return static_cast<double>(frames.size()) / seconds;
}

void writeSamples(const Model& model, const Frame& reference, const std::vector<Frame>& frames,
                  const std::filesystem::path& directory) {
  const std::pair<const char*, ViewPreset> presets[] = {{"perspective", ViewPreset::Perspective},
                                                        {"side", ViewPreset::Side},
                                                        {"top", ViewPreset::Top},
                                                        {"follow", ViewPreset::Follow}};
  for (const auto& [name, preset] : presets) {
    RenderSettings picture;
    picture.camera.preset = preset;
    FrameRenderer renderer(model, picture, "Driscoll & Nahon (1996) moored buoy", reference);
    RecorderOutputs outputs;
    outputs.pngDirectory = directory / name;
    VideoRecorder recorder(renderer, outputs);
    for (std::size_t i = 0; i < frames.size(); i += frames.size() / 3) recorder.addFrame(frames[i]);
    recorder.finish();
  }
}

}  // namespace

int main(int argc, char** argv) {
  // `--only WxH` and `--layout plain|report` restrict the table (quicker measurements while
  // tuning); `--frames N` draws N frames (default 90) a measurement; `--samples DIR` writes
  // sample frames instead.
  std::string only, onlyLayout, samples;
  int frameCount = 90;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i], value = argv[i + 1];
    if (option == "--only") only = value;
    else if (option == "--layout") onlyLayout = value;
    else if (option == "--frames") frameCount = std::max(1, std::atoi(value.c_str()));
    else if (option == "--samples") samples = value;
    else {
      fmt::print(stderr, "bench_render: unknown option {} (--only WxH, --layout plain|report, --frames N, --samples DIR)\n",
                 option);
      return 2;
    }
  }
  if (!samples.empty()) frameCount = 30;
  const Model model(paperModelDef());
  const StaticsResult statics = solveStatics(model);
  const std::vector<Frame> frames = simulateFrames(model, statics, 120.0, frameCount);
  if (frames.empty()) {
    fmt::print(stderr, "bench_render: the simulation produced no frames\n");
    return 1;
  }
  // One folder per process: benches run side by side on a shared machine.
  const auto scratch = std::filesystem::temp_directory_path() / fmt::format("buoysim_bench_render_{}", ::getpid());
  std::filesystem::create_directories(scratch);
  if (!samples.empty()) {
    writeSamples(model, statics.frame, frames, samples);
    fmt::print("sample frames written to {}\n", samples);
    return 0;
  }
  fmt::print("frames/s over {} frames of the paper scene (t = 120 s on, 30 fps)\n", frames.size());
  fmt::print("load {} at the start\n", bench::loadAverageText());
  fmt::print("{:>10} {:>7} {:>5} {:>8} {:>10} {:>8} {:>8} {:>12}\n", "size", "layout", "msaa", "render", "+readback",
             "+png", "+mp4", "+mp4 serial");
  for (const auto& [width, height] : {std::pair{1280, 720}, {1920, 1080}}) {
    if (!only.empty() && only != fmt::format("{}x{}", width, height)) continue;
    for (const auto& [layout, msaa] : {std::pair{Layout::Plain, 4}, {Layout::Plain, 0}, {Layout::Report, 4}}) {
      if (!onlyLayout.empty() && onlyLayout != (layout == Layout::Plain ? "plain" : "report")) continue;
      RenderSettings picture;
      picture.width_px = width;
      picture.height_px = height;
      picture.msaa = msaa;
      fmt::print("{:>10} {:>7} {:>5}", fmt::format("{}x{}", width, height),
                 layout == Layout::Plain ? "plain" : "report", msaa);
      for (const Stage stage : {Stage::Draw, Stage::Readback, Stage::Png, Stage::Mp4, Stage::Mp4Serial}) {
        const double framesPerSecond = measure(model, statics.frame, frames, picture, layout, stage, scratch);
        const int columnWidth = stage == Stage::Mp4Serial ? 12 : stage == Stage::Readback ? 10 : 8;
        if (framesPerSecond < 0.0)
          fmt::print(" {:>{}}", "-", columnWidth);
        else
          fmt::print(" {:>{}.1f}", framesPerSecond, columnWidth);
        std::fflush(stdout);
      }
      fmt::print("\n");
    }
  }
  fmt::print("load {} at the end\n", bench::loadAverageText());
  std::filesystem::remove_all(scratch);
  return 0;
}
