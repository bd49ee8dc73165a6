// A sample report document, as the assessment will fill one, for the report's tests and the
// real-browser harness: synthetic tension records of one chain segment in three sea states and
// a design storm (a narrow-band Gaussian process; no simulation), counted with the project's
// rainflow and T-N curves into a fatigue table, two figures drawn by the project's PLplot
// figure writers (a tension time series, the rainflow ranges' exceedance), a short MP4 encoded
// by video/mp4_encoder, a parameters table, and a verdict table of seven checks, two of which
// fail. It says in its summary that it is a test document.
#pragma once

#include <filesystem>

namespace buoysim::test {

struct SampleReport {
  std::filesystem::path html;    // <directory>/report.html
  std::filesystem::path input;   // the stand-in input file whose SHA-256 the provenance gives
  int checks = 0;                // rows of the verdict table
  int failedChecks = 0;
  int figures = 0;               // inline SVG figures
  double videoDuration_s = 0.0;  // of the one embedded video
};

// Writes report.html (and its figures' files under figures/, the video as video.mp4, the
// input file) into directory, which is created.
SampleReport writeSampleReport(const std::filesystem::path& directory);

}  // namespace buoysim::test
