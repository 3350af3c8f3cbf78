// Summary statistics of samples (replan times, per-run metrics over runs).
#pragma once

#include <vector>

namespace swarm::metrics {

// Linear-interpolation quantile (Hyndman & Fan type 7, numpy's default):
// q in [0, 1]; position q (n - 1) in the sorted samples. NaN for no samples.
double quantile(std::vector<double> samples, double q);
double median(std::vector<double> samples);
// Arithmetic mean; NaN for no samples.
double mean(const std::vector<double>& samples);
// Sample standard deviation (n - 1 in the denominator); 0 for one sample,
// NaN for none.
double sample_stddev(const std::vector<double>& samples);

}  // namespace swarm::metrics
