// SPDX-License-Identifier: BSD-3-Clause
// Runs a scene: builds the solver for exactly the physics the scene declares and drives it to end_time.
#pragma once

#include "scene/scene.hpp"
#include "solver/run_options.hpp"

namespace surge {

// Prepares the output folder (refusing a non-empty one unless opts.overwrite), runs, writes results.
// Throws InputError for bad input and InstabilityError when the run had to be stopped.
RunSummary run_scene(const Scene& scene, const RunOptions& opts);

template <int Dim>
RunSummary run_scene_in(const Scene& scene, const RunOptions& opts);

extern template RunSummary run_scene_in<2>(const Scene&, const RunOptions&);
extern template RunSummary run_scene_in<3>(const Scene&, const RunOptions&);

}  // namespace surge
