// The documented contracts at the ends of the range and for bad input, pinned where a fuzzing
// campaign found the code and the headers disagreeing: the AttitudeLoop start and policy at any
// norm, signs and directions next to π and −1, exact end points, scale-freedom of the functions
// that read a rotation out of a quaternion (every finite non-zero scale, by powers of two up to
// the ends of the exponent range), and what NaN/Inf/zero give.

// The bodies are in support/contract_cases.hpp (shared with test_contracts_long_double.cpp,
// which holds the long-double instantiation, the costliest third, so that both compile in parallel).

// Some cases pass non-unit quaternions to rotate/rotate_points on purpose.
#define HAMILTON_NO_UNIT_CHECK 1

#include "contract_cases.hpp"

namespace hamilton {
namespace {

using ContractScalars = ::testing::Types<float, double>;
INSTANTIATE_TYPED_TEST_SUITE_P(Scalars, ContractTest, ContractScalars, test::ScalarNames);

}  // namespace
}  // namespace hamilton
