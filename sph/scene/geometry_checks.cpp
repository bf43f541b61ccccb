// SPDX-License-Identifier: BSD-3-Clause
// Geometry checks: fluid and obstacles inside the tank, no overlaps, features resolved by the spacing.
#include "scene/geometry_checks.hpp"

#include <sstream>

#include "scene/sensor_face.hpp"

namespace surge {

namespace {

constexpr double tol = 1e-12;
const char* axis_name[] = {"x", "y", "z"};

std::string fmt(const Point& p, int d) {
    std::ostringstream s;
    s << "[";
    for (int a = 0; a < d; ++a) s << (a ? ", " : "") << p[a];
    s << "]";
    return s.str();
}

bool overlap(const Point& alo, const Point& ahi, const Point& blo, const Point& bhi, int d) {
    for (int a = 0; a < d; ++a)
        if (ahi[a] <= blo[a] + tol || bhi[a] <= alo[a] + tol) return false;
    return true;
}

}  // namespace

void check_geometry(const TableReader& top, const Scene& s) {
    const int d = s.dimensions;
    const double dx = s.particle_spacing;
    for (int a = 0; a < d; ++a)
        if (s.tank_size[a] < 4 * dx) {
            std::ostringstream m;
            m << "the tank is " << s.tank_size[a] << " m in " << axis_name[a] << ", less than 4 particle spacings ("
              << 4 * dx << " m)";
            top.fail("tank", m.str());
        }

    if (!s.physics.repulsive_wall && s.physics.ghosts == GhostKind::none && !s.physics.pressure_walls)
        top.fail("walls", "no wall model: the fluid would fall through the tank; expected [walls.lennard_jones] "
                          "and/or [walls.ghosts], or [walls.adami_2012]");

    int used_blocks = 0;
    for (std::size_t k = 0; k < s.fluid.size(); ++k) {
        const FluidBlock& b = s.fluid[k];
        const std::string label = "fluid block " + std::to_string(k + 1) + " " + fmt(b.lo, d) + "-" + fmt(b.hi, d);
        for (int a = 0; a < d; ++a) {
            if (b.hi[a] <= b.lo[a]) top.fail("fluid", label + ": max must exceed min in " + axis_name[a]);
            if (b.lo[a] < -tol || b.hi[a] > s.tank_size[a] + tol)
                top.fail("fluid", label + ": reaches outside the tank (0 to " + std::to_string(s.tank_size[a]) +
                                      " m in " + axis_name[a] + ")");
        }
        if (b.needs_spacing && dx > *b.needs_spacing) continue;
        ++used_blocks;
        for (int a = 0; a < d; ++a)
            if (b.hi[a] - b.lo[a] < dx - tol) {
                std::ostringstream m;
                m << label << ": " << b.hi[a] - b.lo[a] << " m thick in " << axis_name[a]
                  << ", thinner than the particle spacing " << dx << " m (set needs_spacing to leave it out at coarse spacings)";
                top.fail("fluid", m.str());
            }
        for (const Obstacle& o : s.obstacles)
            if (overlap(b.lo, b.hi, o.lo, o.hi, d))
                top.fail("fluid", label + ": overlaps obstacle '" + o.name + "'");
        for (std::size_t j = 0; j < k; ++j) {
            const FluidBlock& c = s.fluid[j];
            if ((!c.needs_spacing || dx <= *c.needs_spacing) && overlap(b.lo, b.hi, c.lo, c.hi, d))
                top.fail("fluid", label + ": overlaps fluid block " + std::to_string(j + 1));
        }
    }
    if (used_blocks == 0) top.fail("fluid", "no fluid: expected at least one [[fluid]] block at this spacing");

    for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
        const Obstacle& o = s.obstacles[k];
        const std::string label = "obstacle '" + o.name + "'";
        for (std::size_t j = 0; j < k; ++j)
            if (s.obstacles[j].name == o.name) top.fail("obstacle", label + ": the name is used twice");
        for (int a = 0; a < d; ++a) {
            if (o.hi[a] <= o.lo[a]) top.fail("obstacle", label + ": max must exceed min in " + axis_name[a]);
            if (o.lo[a] < -tol || o.hi[a] > s.tank_size[a] + tol)
                top.fail("obstacle", label + ": reaches outside the tank in " + std::string(axis_name[a]));
            // Its Type I particles sit dx/2 inside each face: the two faces' rows would cross. (A body
            // narrower than the support 2h is allowed, with a start-up warning: a ghost deeper than half
            // its width is nearer the opposite face and dropped, so none comes out the other side.)
            if (o.hi[a] - o.lo[a] < dx - tol) {
                std::ostringstream m;
                m << label << ": " << o.hi[a] - o.lo[a] << " m wide in " << axis_name[a]
                  << ", narrower than one particle spacing " << dx
                  << " m; refine particle_spacing (the spacing is too coarse for this feature)";
                top.fail("obstacle", m.str());
            }
        }
    }

    auto inside_tank = [&](const Point& p) {
        for (int a = 0; a < d; ++a)
            if (p[a] < -tol || p[a] > s.tank_size[a] + tol) return false;
        return true;
    };
    for (const PressureSensorSpec& p : s.measurements.pressure) {
        if (!inside_tank(p.point)) top.fail("measurements", "pressure sensor '" + p.name + "' at " + fmt(p.point, d) + " is outside the tank");
        if (p.reading == PressureReading::wall_force && !sensor_face(s, p)) {
            std::ostringstream m;
            m << "pressure sensor '" << p.name << "' (reading = \"wall_force\") at " << fmt(p.point, d) << ", normal "
              << fmt(p.normal, d) << ": expected a point on a wall face (of the tank, not its open top, or of an "
              << "obstacle) with a normal along an axis into the fluid";
            top.fail("measurements", m.str());
        }
    }
    for (const VelocityProbeSpec& v : s.measurements.velocity)
        if (!inside_tank(v.point)) top.fail("measurements", "velocity probe '" + v.name + "' at " + fmt(v.point, d) + " is outside the tank");
}

}  // namespace surge
