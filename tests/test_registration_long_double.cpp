// The long double instantiation of test_registration.cpp, in a unit of its own for compile time
// (the test names are the same: Registration/long_double.*).
#define HAMILTON_REGISTRATION_SCALAR_TYPES long double
#include "test_registration.cpp"  // NOLINT(bugprone-suspicious-include)
