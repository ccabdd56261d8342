#pragma once
// hamilton: quaternions for robot code. Include this for everything.

#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_map.hpp"
#include "hamilton/interop.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/io.hpp"
