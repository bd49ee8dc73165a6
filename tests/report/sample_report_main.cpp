// sample_report DIR: writes the sample report (sample_report.hpp) into DIR and, beside it,
// manifest.json with what the browser harness must find in it (checks, figures, the video's
// duration). tests/report/test_report_browser.py runs it.
#include <cstdio>
#include <exception>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "sample_report.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: sample_report DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path directory = argv[1];
    const buoysim::test::SampleReport sample = buoysim::test::writeSampleReport(directory);
    const nlohmann::json manifest{{"report", sample.html.string()},     {"checks", sample.checks},
                                  {"failed_checks", sample.failedChecks}, {"figures", sample.figures},
                                  {"video_duration_s", sample.videoDuration_s}};
    buoysim::writeFileAtomically(directory / "manifest.json", manifest.dump(2) + "\n");
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "sample_report: %s\n", error.what());
    return 1;
  }
}
