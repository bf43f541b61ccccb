// SPDX-License-Identifier: BSD-3-Clause
// The wall face a wall_force pressure sensor sits on (measure/wall_force_sensor.hpp): the body, the
// axis of its normal and the face's extent, decided once from the scene, for the geometry check and for
// the measurement alike.
#pragma once

#include <optional>

#include "scene/scene.hpp"

namespace surge {

struct SensorFace {
    int body;     // 0: the tank, k + 1: obstacle k (the order of the run's bodies: solver/initial_state.cpp)
    int axis;     // the normal is sign * e_axis
    double sign;  // +1 or -1
    Point lo{}, hi{};  // [m] the face's extent in the other axes (lo[axis], hi[axis]: the face's plane)
};

// The closed face of the tank or of an obstacle that p's point lies on, with p's axis-aligned normal
// pointing into the fluid; none when there is no such face.
std::optional<SensorFace> sensor_face(const Scene& s, const PressureSensorSpec& p);

}  // namespace surge
