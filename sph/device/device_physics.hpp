// SPDX-License-Identifier: BSD-3-Clause
// The physics the device pipeline is compiled for, and what else a scene needs to run there. Each
// combination of terms is its own instantiation (solver/physics.hpp), compiled by nvcc once per
// dimension and precision; the pipeline is built for the paper's baseline and the modern preset, the
// two that the validation campaigns run. Adding a combination is a line here, a make_cuda_pipeline_*.cu
// file and two lines in run_on_device.cpp.
#pragma once

#include <optional>
#include <string>
#include <type_traits>

#include "interactions/artificial_viscosity.hpp"
#include "interactions/density_diffusion_fourtakas.hpp"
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

// The modern preset (scenes/*_modern.toml): Monaghan's artificial viscosity and delta-SPH with the
// hydrostatic correction of Fourtakas et al. 2019 join the baseline's terms.
template <int Dim>
using ModernPhysics = Physics<Dim, CubicSpline<Dim>, LaminarViscosityLoShao2002, ArtificialViscosityMonaghan1992,
                              XsphMonaghan1989, DensityDiffusionFourtakas2019>;

template <class PhysicsT>
constexpr bool on_device = std::is_same_v<PhysicsT, BaselinePhysics<PhysicsT::dim>> ||
                           std::is_same_v<PhysicsT, ModernPhysics<PhysicsT::dim>>;

// Why the scene cannot run with opts.device (not the CPU), or nothing when it can: the scene key that
// stands in the way and what the pipeline supports, or a build or machine without CUDA.
std::optional<std::string> device_refusal(const Scene& scene, const RunOptions& opts);

}  // namespace surge
