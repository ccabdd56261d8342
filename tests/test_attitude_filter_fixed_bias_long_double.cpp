// The long-double instantiation of test_attitude_filter_fixed_bias.cpp, in a unit of its own for
// compile time (the test names are the same: FilterPieces/long_double.*).
#define HAMILTON_FILTER_SCALAR_TYPES long double
#include "test_attitude_filter_fixed_bias.cpp"  // NOLINT(bugprone-suspicious-include)
