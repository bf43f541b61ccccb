// SPDX-License-Identifier: BSD-3-Clause
// The physics the device pipeline is compiled for, and what else a scene needs to run there. Each
// combination of terms is its own instantiation (solver/physics.hpp), compiled by nvcc once per
// dimension and precision; the pipeline is built for the paper's baseline, which the fine and 3D
// validation campaigns run. Adding a combination is one line here and one in make_cuda_pipeline.cu.
#pragma once

#include <optional>
#include <string>
#include <type_traits>

#include "interactions/laminar_viscosity.hpp"
#include "interactions/xsph.hpp"
#include "kernels/cubic_spline.hpp"
#include "scene/scene.hpp"
#include "solver/physics.hpp"
#include "solver/run_options.hpp"

namespace surge {

// Liu, Chang & An 2009: cubic spline, Lo & Shao viscosity, XSPH; no artificial viscosity, no diffusion.
template <int Dim>
using BaselinePhysics = Physics<Dim, CubicSpline<Dim>, LaminarViscosityLoShao2002, Off, XsphMonaghan1989, Off>;

template <class PhysicsT>
constexpr bool on_device = std::is_same_v<PhysicsT, BaselinePhysics<PhysicsT::dim>>;

// Why the scene cannot run with opts.device (not the CPU), or nothing when it can: the scene key that
// stands in the way and what the pipeline supports, or a build or machine without CUDA.
std::optional<std::string> device_refusal(const Scene& scene, const RunOptions& opts);

}  // namespace surge
