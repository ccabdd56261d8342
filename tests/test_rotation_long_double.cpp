// The long double instantiation of test_rotation.cpp, in a unit of its own for compile time
// (the test names are the same: Rotation/long_double.*).
#define HAMILTON_ROTATION_SCALAR_TYPES long double
#define HAMILTON_NO_UNIT_CHECK  // as test_rotation.cpp: the headers are parsed with it
#include "test_rotation.cpp"  // NOLINT(bugprone-suspicious-include)
