// SPDX-License-Identifier: BSD-3-Clause
#include "scene/sensor_face.hpp"

#include <cmath>

namespace surge {

namespace {

constexpr double on_plane = 1e-9;  // [m] how far from a face's plane a point may lie and still be on it

}  // namespace

std::optional<SensorFace> sensor_face(const Scene& s, const PressureSensorSpec& p) {
    const int d = s.dimensions;
    int axis = -1;
    for (int a = 0; a < d; ++a)
        if (std::abs(std::abs(p.normal[a]) - 1.0) < 1e-9) axis = a;
    if (axis < 0) return std::nullopt;
    for (int a = 0; a < d; ++a)
        if (a != axis && std::abs(p.normal[a]) > 1e-9) return std::nullopt;
    const double sign = p.normal[axis] > 0 ? 1.0 : -1.0;

    // The face at `plane` on `axis`, spanning [lo, hi] in the other axes: is p's point on it?
    auto on_face = [&](double plane, const Point& lo, const Point& hi) {
        if (std::abs(p.point[axis] - plane) > on_plane) return false;
        for (int b = 0; b < d; ++b)
            if (b != axis && (p.point[b] < lo[b] - on_plane || p.point[b] > hi[b] + on_plane)) return false;
        return true;
    };
    auto face = [&](int body, double plane, Point lo, Point hi) {
        lo[axis] = hi[axis] = plane;
        return SensorFace{body, axis, sign, lo, hi};
    };
    const Point origin{};
    // The tank: its normal points inwards, so +e_axis lies on the low face. The open top is no wall.
    const bool open = s.open_top && axis == d - 1 && sign < 0;
    const double wall = sign > 0 ? 0.0 : s.tank_size[axis];
    if (!open && on_face(wall, origin, s.tank_size)) return face(0, wall, origin, s.tank_size);
    for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
        const Obstacle& o = s.obstacles[k];
        const double plane = sign > 0 ? o.hi[axis] : o.lo[axis];
        const bool flush = std::abs(plane - (sign > 0 ? s.tank_size[axis] : 0.0)) < 1e-12;  // on a tank wall: no fluid
        if (!flush && on_face(plane, o.lo, o.hi)) return face(static_cast<int>(k) + 1, plane, o.lo, o.hi);
    }
    return std::nullopt;
}

}  // namespace surge
