#pragma once
// Test support: the Monte Carlo study the report and shard tests run on the IPTM scenario
// (tests/support/iptm.h): both corridors (the readings as recorded, and the paper's), 2 threads.
#include <cstdint>

#include "uncertainty/monte_carlo.h"

namespace crashfit::test {

inline uncertainty::McConfig two_corridor_study(std::uint64_t trials) {
  uncertainty::McConfig c;
  c.trials = trials;
  c.threads = 2;
  c.corridors = {scenario::CorridorSpec{}, scenario::paper_corridor()};
  return c;
}

}  // namespace crashfit::test
