// SPDX-License-Identifier: BSD-3-Clause
// Fluid lattice, hydrostatic initial density, solid bodies and Type I wall particles.
#include "solver/initial_state.hpp"

#include <cmath>

#include "boundaries/dummy_particles.hpp"
#include <sstream>

namespace surge {

namespace {

template <int Dim>
std::string fmt_size(const std::array<int, Dim>& n) {
    std::ostringstream s;
    for (int a = 0; a < Dim; ++a) s << (a ? " x " : "") << n[a];
    return s.str();
}

template <int Dim>
void fill_block(const Scene& s, const FluidBlock& b, const Tait& eos, InitialState<Dim>& st) {
    const double dx = s.particle_spacing;
    const int up = Dim - 1;
    std::array<int, Dim> n;
    std::array<double, Dim> d;  // spacing used per axis [m]
    long total = 1;
    for (int a = 0; a < Dim; ++a) {
        const double L = b.hi[a] - b.lo[a];
        if (b.fill == FluidFill::exact) {
            // n = round(L/dx) at spacing L/n: the block holds exactly its declared volume, so arrival
            // times and loads against a laboratory record do not depend on how dx divides the column.
            n[a] = std::max(1, static_cast<int>(std::lround(L / dx)));
            d[a] = L / n[a];
        } else {
            // Whole spacings that fit: rounding up could push particles into a wall, an obstacle or
            // another block, so the lattice never exceeds the declared block.
            n[a] = std::max(1, static_cast<int>(std::floor(L / dx + 1e-9)));
            d[a] = dx;
        }
        total *= n[a];
    }
    double volume = 1;
    for (int a = 0; a < Dim; ++a) volume *= d[a];
    // Particles sit at cell centres of a lattice starting at the block's lower corner, so the first
    // layer is half a spacing from a wall and the block's volume is n * d per axis.
    for (long flat = 0; flat < total; ++flat) {
        long rest = flat;
        Vec<Dim> x;
        for (int a = 0; a < Dim; ++a) {
            x[a] = b.lo[a] + (static_cast<double>(rest % n[a]) + 0.5) * d[a];
            rest /= n[a];
        }
        const double depth = b.lo[up] + n[up] * d[up] - x[up];
        const double rho = eos.hydrostatic_density(depth, s.gravity);
        st.fluid.push_back(x, rho, rho * volume);
    }
    std::ostringstream note;
    note << "fluid block " << fmt_size<Dim>(n) << " particles";
    if (b.fill == FluidFill::exact) {
        note << ", filled exactly: spacing";
        for (int a = 0; a < Dim; ++a) note << (a ? " x " : " ") << d[a];
        note << " m (particle_spacing " << dx << " m)";
    }
    for (int a = 0; a < Dim; ++a) {
        const double actual = n[a] * d[a], asked = b.hi[a] - b.lo[a];
        if (std::abs(actual - asked) > 1e-9)
            note << "; " << "xyz"[a] << " extent " << actual << " m (asked " << asked << " m: whole spacings that fit)";
    }
    st.notes.push_back(note.str());
}

}  // namespace

template <int Dim>
InitialState<Dim> build_initial_state(const Scene& s, const Tait& eos) {
    InitialState<Dim> st;
    const double dx = s.particle_spacing;
    const int up = Dim - 1;
    for (const FluidBlock& b : s.fluid) {
        if (b.needs_spacing && dx > *b.needs_spacing) {
            std::ostringstream note;
            note << "fluid block at " << b.lo[0] << "-" << b.hi[0] << " m left out: it needs a spacing of "
                 << *b.needs_spacing << " m or finer (particle_spacing = " << dx << " m)";
            st.notes.push_back(note.str());
            continue;
        }
        fill_block(s, b, eos, st);
    }

    SolidBody<Dim> tank;
    tank.name = "tank";
    tank.box = {Vec<Dim>::Zero(), to_vec<Dim>(s.tank_size)};
    tank.fluid_inside = true;
    tank.closed_faces.assign(2 * Dim, true);
    tank.closed_faces[2 * up + 1] = !s.open_top;
    st.bodies.push_back(tank);
    for (const Obstacle& o : s.obstacles) {
        SolidBody<Dim> body;
        body.name = o.name;
        body.box = {to_vec<Dim>(o.lo), to_vec<Dim>(o.hi)};
        body.fluid_inside = false;
        body.closed_faces.assign(2 * Dim, true);
        // A face flush with a tank wall touches no fluid: no mirror plane, no wall particles.
        for (int a = 0; a < Dim; ++a) {
            if (std::abs(o.lo[a]) < 1e-12) body.closed_faces[2 * a] = false;
            if (std::abs(o.hi[a] - s.tank_size[a]) < 1e-12) body.closed_faces[2 * a + 1] = false;
        }
        st.bodies.push_back(body);
    }
    if (s.physics.repulsive_wall) st.walls = make_wall_particles(st.bodies, dx);
    if (s.physics.pressure_walls) {
        // Layers as deep as the kernel support 2h reaches behind each face.
        st.dummies = make_dummy_particles(st.bodies, dx, 2.0 * s.physics.smoothing_length_ratio * dx);
        st.dummy_volume = std::pow(dx, Dim);
    }

    // The grid covers the tank, the ghosts and wall particles behind its walls, and, with an open top,
    // a tank height of splash above it.
    const double margin = 2.0 * s.physics.smoothing_length_ratio * dx + dx;
    st.domain.lo = Vec<Dim>::Constant(-margin);
    st.domain.hi = tank.box.hi.array() + margin;
    if (s.open_top) st.domain.hi[up] += s.tank_size[up];
    return st;
}

template InitialState<2> build_initial_state<2>(const Scene&, const Tait&);
template InitialState<3> build_initial_state<3>(const Scene&, const Tait&);

}  // namespace surge
