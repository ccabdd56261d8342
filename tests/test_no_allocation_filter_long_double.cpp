// The long double instantiation of test_no_allocation_filter.cpp, in a unit of its own for compile time
// (the test names are the same: NoAllocation/long_double.*).
#define HAMILTON_NO_ALLOCATION_SCALAR_TYPES long double
#include "test_no_allocation_filter.cpp"  // NOLINT(bugprone-suspicious-include)
