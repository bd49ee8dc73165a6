// The statistics engineers ask of an irregular-sea run (MODEL.md "Irregular seas"): the
// mean zero-up-crossing period, the tension peaks between up-crossings, the Rayleigh most
// probable maximum of a storm, and the Gumbel fit of per-seed maxima.
#pragma once

#include <span>
#include <vector>

namespace buoysim {

// Up-crossings of the signal's mean, x[i] < mean <= x[i + 1].
struct Upcrossings {
  int count = 0;
  double meanPeriod_s = 0.0;  // T_z: (last crossing - first crossing) / (count - 1); 0 below 2 crossings
  std::vector<double> peaks;  // the largest sample between consecutive up-crossings
};
Upcrossings meanUpcrossings(std::span<const double> samples, double sampleInterval_s);

// mean + sigma sqrt(2 ln(T_s / T_z)) (Rayleigh peaks, narrow band); the mean when T_z is 0
// or T_s <= T_z (a storm no longer than one wave).
double rayleighMostProbableMaximum(double mean, double standardDeviation, double zeroUpcrossingPeriod_s,
                                   double stormDuration_s);

// P(peak > x) = exp(-(x - mean)^2 / (2 sigma^2)) for x >= mean, 1 below.
double rayleighExceedance(double x, double mean, double standardDeviation);

// Gumbel F(x) = exp(-exp(-(x - mu) / beta)) fitted by moments to a sample (n - 1 std):
// beta = s sqrt(6) / pi, mu = mean - 0.5772 beta. Its mode mu is the MPM; the 90 % value
// mu - beta ln(-ln 0.9). One sample gives beta = 0.
struct GumbelFit {
  int samples = 0;
  double location = 0.0;  // mu
  double scale = 0.0;     // beta
  double mostProbable() const { return location; }
  double quantile(double probability) const;
};
GumbelFit fitGumbelByMoments(std::span<const double> maxima);

}  // namespace buoysim
