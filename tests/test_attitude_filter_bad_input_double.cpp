// The double instantiation of test_attitude_filter_bad_input.cpp, in a unit of its own for compile
// time (the test names are the same: FilterBadInput/double.*).
#define HAMILTON_FILTER_SCALAR_TYPES double
#include "test_attitude_filter_bad_input.cpp"  // NOLINT(bugprone-suspicious-include)
