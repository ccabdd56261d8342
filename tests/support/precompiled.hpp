#pragma once
// The precompiled header of hamilton's tests (tests/CMakeLists.txt, HAMILTON_TEST_PCH): what
// nearly every test translation unit parses, parsed once per build instead of once per file.
// Every public header is still compiled alone by the header check (cmake/HamiltonHeaderCheck.cmake).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/hamilton.hpp"
#include "test_support.hpp"
