#pragma once
// Test support: counts every heap allocation of the program (all threads), so that a test can
// check that a hot path (a tire force, an impulse solve, the trajectory's right-hand side, one EDR
// correction, one Monte Carlo trial, a sampler step) allocates nothing: compare allocations()
// before and after. The replacement operator new and delete are in allocation_counter.cpp, linked
// (as an object library) into every test program with a source that includes this header.
namespace crashfit::test {

// Heap allocations so far.
long allocations();

}  // namespace crashfit::test
