// Every heap allocation of the clip test binary is counted (allocation_counter.cc replaces the
// global operator new), to show that clip evaluation makes none.
#pragma once

namespace shaker::test {

// Allocations since the binary started.
long allocation_count();

}  // namespace shaker::test
