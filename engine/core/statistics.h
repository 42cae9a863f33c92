// Order statistics of measured values (benchmark timings, heights over a motion).
#pragma once

#include <vector>

namespace shaker {

// The p-quantile (0..1) of the values, the nearest rank of a sorted copy (deterministic).
// Throws shaker::Error for no values.
double percentile(std::vector<double> values, double p);

}  // namespace shaker
