// The contract tests of test_contracts.cpp (bodies in support/contract_cases.hpp) for long
// double, in a unit of their own so that the two compile in parallel.

// Some cases pass non-unit quaternions to rotate/rotate_points on purpose.
#define HAMILTON_NO_UNIT_CHECK 1

#include "contract_cases.hpp"

namespace hamilton {
namespace {

using ContractScalars = ::testing::Types<long double>;
INSTANTIATE_TYPED_TEST_SUITE_P(Scalars, ContractTest, ContractScalars, test::ScalarNames);

}  // namespace
}  // namespace hamilton
