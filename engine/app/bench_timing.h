// Clocks and number formatting shared by the `shaker bench` commands. The machines are shared,
// so benchmarks report CPU time (this thread's, or the process's when work spans threads) beside
// wall time.
#pragma once

#include <string>

namespace shaker::app {

double thread_cpu_seconds();   // CPU time of the calling thread
double process_cpu_seconds();  // CPU time of every thread of the process
double wall_seconds();         // a monotonic clock

// v with `digits` digits after the point ("12.50").
std::string fixed(double v, int digits);

}  // namespace shaker::app
