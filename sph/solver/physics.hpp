// SPDX-License-Identifier: BSD-3-Clause
// The set of physics a scene asked for, as types: one instantiation per combination, chosen once when
// the solver is built (solver/build_solver.cpp). A term the scene leaves out is `Off` and costs nothing.
#pragma once

#include <type_traits>

#include "eos/tait.hpp"
#include "interactions/continuity.hpp"
#include "interactions/lennard_jones_wall.hpp"
#include "interactions/pair.hpp"
#include "interactions/pressure_gradient.hpp"

namespace surge {

template <int Dim, class KernelT, class ViscosityT, class ArtificialViscosityT, class XsphT, class DensityDiffusionT>
struct Physics {
    static constexpr int dim = Dim;
    static constexpr bool needs_W = !std::is_same_v<XsphT, Off>;
    using Kernel = KernelT;

    KernelT kernel;
    ViscosityT viscosity;
    ArtificialViscosityT artificial_viscosity;
    XsphT xsph;
    DensityDiffusionT density_diffusion;
    Tait eos;
    LennardJonesWall wall_force;
    Vec<Dim> gravity;  // [m/s^2]

    // Everything one neighbour j adds to particle i.
    template <class T>
    SURGE_HD void pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        ContinuityDensity{}.pair(acc, q);
        SymmetricPressureGradient{}.pair(acc, q);
        viscosity.pair(acc, q);
        artificial_viscosity.pair(acc, q);
        xsph.pair(acc, q);
        density_diffusion.pair(acc, q);
    }

    // Only the terms of the density and drift rates (d rho/dt, XSPH): all that the Verlet half state
    // is evaluated for. Same terms in the same order as pair(), so those rates come out bit-identical.
    template <class T>
    SURGE_HD void density_pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        ContinuityDensity{}.pair(acc, q);
        xsph.pair(acc, q);
        density_diffusion.pair(acc, q);
    }
};

}  // namespace surge
