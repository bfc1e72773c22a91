// Counts every operator new of the test binary (allocation_counter.cpp replaces it), for the
// no-allocation checks of the recording path.
#pragma once

namespace servo::bridge::testing {

long allocations();

}  // namespace servo::bridge::testing
