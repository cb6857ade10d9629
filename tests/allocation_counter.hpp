// Every heap allocation of a test binary, counted: the binary that links allocation_counter.cpp
// has its global operator new replaced (for the tests that prove a hot path allocates nothing).
#pragma once

namespace tov::test {

/// Heap allocations (operator new, any form) made by the process so far.
long heapAllocations();

}  // namespace tov::test
