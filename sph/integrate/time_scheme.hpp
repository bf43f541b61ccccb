// SPDX-License-Identifier: BSD-3-Clause
// The time integration schemes a scene can choose ([time_stepping] scheme); each is written out,
// with its equations and references, in solver/simulation.hpp.
#pragma once

namespace surge {

enum class TimeScheme {
    predictor_corrector,  // Monaghan 1989 (explicit midpoint); the former default
    verlet,               // kick-drift-kick Stormer-Verlet, symplectic
    two_step_verlet,      // two-step Verlet (Verlet 1967; DualSPHysics' default): one rate evaluation per step
};

struct TimeSchemeChoice {
    TimeScheme kind = TimeScheme::predictor_corrector;
    int euler_every = 40;  // two_step_verlet: a first-order step every N steps [-] (DualSPHysics' VerletSteps)
};

}  // namespace surge
