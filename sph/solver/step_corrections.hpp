// SPDX-License-Identifier: BSD-3-Clause
// What a scene may add to the time step beside the rates, each absent unless it asks for it (then one
// test a step): the Shepard density filter and particle shifting.
#pragma once

#include <optional>

#include "solver/density_reinitialisation.hpp"
#include "solver/particle_shifting.hpp"

namespace surge {

struct StepCorrections {
    std::optional<ShepardDensityFilter> density_filter;
    std::optional<ParticleShiftingLind2012> shifting;
};

}  // namespace surge
