// SPDX-License-Identifier: BSD-3-Clause
#include "device/device_physics.hpp"

#include "device/make_cuda_pipeline.hpp"

namespace surge {

const char* name_of(Device d) { return d == Device::cpu ? "cpu" : d == Device::host ? "host" : "cuda"; }
const char* name_of(Precision p) { return p == Precision::fp64 ? "fp64" : "fp32"; }

std::optional<std::string> device_refusal(const Scene& scene, const RunOptions& opts) {
    if (opts.device == Device::cpu) {
        if (opts.precision != Precision::fp64)
            return std::string("--precision fp32: the CPU engine computes in FP64; FP32 pair arithmetic is a device "
                               "pipeline option (--device cuda or host)");
        return std::nullopt;
    }
    const std::string where = std::string("--device ") + name_of(opts.device) + ": " + scene.file.string() + ": ";
    if (scene.neighbours.pair_evaluation != PairEvaluation::per_particle)
        return where + "key 'neighbours.pair_evaluation': the device pipeline evaluates per particle (one thread per "
                       "particle, no write conflicts); \"once\" is the CPU engine's";
    if (scene.neighbours.search != NeighbourSearch::cells)
        return where + "key 'neighbours.search': the device pipeline searches its cell lists at every pass; "
                       "\"verlet_lists\" is the CPU engine's";
    if (scene.time_stepping.scheme == TimeScheme::two_step_verlet)
        return where + "key 'time_stepping.scheme': the device pipeline runs \"verlet\" and \"predictor_corrector\"; "
                       "\"two_step_verlet\" is the CPU engine's";
    const PhysicsChoice& ph = scene.physics;
    if (ph.shifting)
        return where + "table [shifting]: particle shifting is the CPU engine's; the device pipeline does not shift";
    const char* supported = "the device pipeline runs the paper's baseline ([kernel] type = \"cubic_spline\", [viscosity] "
                            "model = \"lo_shao_2002\", [xsph], no artificial viscosity or density diffusion) and the "
                            "modern preset (the same with [artificial_viscosity] model = \"monaghan_1992\" and "
                            "[density_diffusion] model = \"fourtakas_2019\"), with any walls and density filter";
    if (ph.kernel != KernelKind::cubic_spline) return where + "key 'kernel.type': " + supported;
    if (ph.viscosity != ViscosityKind::lo_shao_2002) return where + "key 'viscosity.model': " + supported;
    if (!ph.xsph_epsilon) return where + "key 'xsph': " + supported;
    const bool modern = ph.artificial_viscosity && ph.density_diffusion == DensityDiffusionKind::fourtakas_2019;
    const bool baseline = !ph.artificial_viscosity && ph.density_diffusion == DensityDiffusionKind::none;
    if (!modern && !baseline)
        return where + (ph.artificial_viscosity ? "keys 'artificial_viscosity' and 'density_diffusion'" : "key 'density_diffusion'") +
               ": " + supported;
    std::string why;
    if (opts.device == Device::cuda && !cuda_available(why)) return "--device cuda: " + why;
    return std::nullopt;
}

}  // namespace surge
