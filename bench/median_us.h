#pragma once
// The median wall time of `runs` calls of f, µs: the benchmarks' calibrations time a case and its
// baseline with it in the same run, so that their ratio, not the machine, is what is reported.
#include <algorithm>
#include <chrono>
#include <vector>

namespace crashfit::bench {

template <class F>
double median_us(F&& f, int runs) {
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(times.begin(), times.begin() + runs / 2, times.end());
  return times[runs / 2];
}

}  // namespace crashfit::bench
