// SPDX-License-Identifier: BSD-3-Clause
// Output folder, then the solver of the scene's dimension.
#include "solver/run_scene.hpp"

#include "io/output_folder.hpp"

namespace surge {

RunSummary run_scene(const Scene& scene, const RunOptions& opts) {
    prepare_output_folder(opts.output, opts.overwrite);
    return scene.dimensions == 2 ? run_scene_in<2>(scene, opts) : run_scene_in<3>(scene, opts);
}

}  // namespace surge
