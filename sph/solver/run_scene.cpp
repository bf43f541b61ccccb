// SPDX-License-Identifier: BSD-3-Clause
// Resources, output folder or checkpoint, then the solver of the scene's dimension.
#include "solver/run_scene.hpp"

#include <optional>

#include "core/error.hpp"
#include "device/device_physics.hpp"
#include "io/output_folder.hpp"
#include "solver/resource_check.hpp"
#include "solver/resume.hpp"

namespace surge {

RunSummary run_scene(const Scene& scene, const RunOptions& opts) {
    if (const auto why = device_refusal(scene, opts)) throw InputError(*why);
    const ResourceEstimate need = check_resources(scene, opts.force);
    std::optional<Checkpoint> resume;
    if (opts.resume) resume = open_resume(scene, opts);
    else prepare_output_folder(opts.output, opts.overwrite);
    if (opts.log)
        *opts.log << "memory: about " << need.bytes / 1e6 << " MB (10^6 B) estimated for " << need.fluid_particles
                  << " fluid particles (" << available_memory_bytes() / 1e9 << " GB available)\n";
    Checkpoint* c = resume ? &*resume : nullptr;
    return scene.dimensions == 2 ? run_scene_in<2>(scene, opts, c) : run_scene_in<3>(scene, opts, c);
}

}  // namespace surge
