// SPDX-License-Identifier: BSD-3-Clause
#include "solver/run_on_device.hpp"

#include <memory>
#include <stdexcept>

#include "device/backend_host.hpp"
#include "device/device_simulation.hpp"
#include "device/make_cuda_pipeline.hpp"
#include "device/pipeline.hpp"
#include "solver/run_loop.hpp"

namespace surge {

namespace {

template <class PhysicsT>
std::unique_ptr<StepPipeline<PhysicsT::dim>> make_pipeline(const Simulation<PhysicsT>& host, const RunOptions& opts) {
    if (opts.device == Device::host) {
        if (opts.precision == Precision::fp32) return std::make_unique<Pipeline<PhysicsT, HostBackend, float>>(host);
        return std::make_unique<Pipeline<PhysicsT, HostBackend, double>>(host);
    }
#if defined(SURGE_CUDA)
    return make_cuda_pipeline(host, opts.precision);
#else
    throw std::logic_error("--device cuda in a build without CUDA (device_refusal should have refused it)");
#endif
}

}  // namespace

template <class PhysicsT>
RunSummary run_on_device(Simulation<PhysicsT>&& sim, const Scene& scene, const RunOptions& opts,
                         const RunContext<PhysicsT::dim>& ctx, Checkpoint* resume) {
    DeviceSimulation<PhysicsT> dsim(std::move(sim), [&](const Simulation<PhysicsT>& h) { return make_pipeline(h, opts); });
    if (opts.log) *opts.log << "  device pipeline: " << dsim.backend() << ", pair arithmetic " << name_of(opts.precision) << "\n";
    if (resume) dsim.archive(resume->body);
    return RunLoop<DeviceSimulation<PhysicsT>>(dsim, scene, opts, ctx, resume ? &resume->body : nullptr).run();
}

template RunSummary run_on_device(Simulation<BaselinePhysics<2>>&&, const Scene&, const RunOptions&, const RunContext<2>&,
                                  Checkpoint*);
template RunSummary run_on_device(Simulation<ModernPhysics<2>>&&, const Scene&, const RunOptions&, const RunContext<2>&,
                                  Checkpoint*);
template RunSummary run_on_device(Simulation<BaselinePhysics<3>>&&, const Scene&, const RunOptions&, const RunContext<3>&,
                                  Checkpoint*);
template RunSummary run_on_device(Simulation<ModernPhysics<3>>&&, const Scene&, const RunOptions&, const RunContext<3>&,
                                  Checkpoint*);

}  // namespace surge
