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
    const PhysicsChoice& ph = scene.physics;
    const char* supported = "the device pipeline runs the paper's baseline: [kernel] type = \"cubic_spline\", "
                            "[viscosity] model = \"lo_shao_2002\", [xsph], mirror ghosts and Lennard-Jones walls, "
                            "no artificial viscosity or density diffusion, the Verlet scheme";
    if (ph.pressure_walls) return where + "key 'walls.adami_2012': wall dummies are not in the device pipeline; " + supported;
    if (ph.density_reinitialisation)
        return where + "key 'density_reinitialisation': the Shepard filter is not in the device pipeline; " + supported;
    if (scene.time_stepping.scheme != TimeScheme::verlet)
        return where + "key 'time_stepping.scheme': expected \"verlet\" on the device; " + supported;
    if (ph.kernel != KernelKind::cubic_spline) return where + "key 'kernel.type': " + supported;
    if (ph.viscosity != ViscosityKind::lo_shao_2002) return where + "key 'viscosity.model': " + supported;
    if (ph.artificial_viscosity) return where + "key 'artificial_viscosity': " + supported;
    if (!ph.xsph_epsilon) return where + "key 'xsph': " + supported;
    if (ph.density_diffusion != DensityDiffusionKind::none) return where + "key 'density_diffusion': " + supported;
    std::string why;
    if (opts.device == Device::cuda && !cuda_available(why)) return "--device cuda: " + why;
    return std::nullopt;
}

}  // namespace surge
