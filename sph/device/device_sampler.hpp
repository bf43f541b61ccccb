// SPDX-License-Identifier: BSD-3-Clause
// A scene's measurements (measure/sample_plan.hpp) read where the state is, with the functions the host
// reads them with: a thread per point measurement (pressure, gauge, velocity), a reduction over the
// fluid for the surge front (a maximum) and for each body's force (a sum). Only the values come back.
#pragma once

#include <limits>
#include <vector>

#include "core/arithmetic.hpp"
#include "device/lambda.hpp"
#include "measure/sample_plan.hpp"

namespace surge {

template <class Backend, int Dim>
struct DeviceSampler {
    template <class U>
    using Buf = typename Backend::template Buffer<U>;

    Buf<PressureSensor<Dim>> pressure;
    Buf<WaterGauge<Dim>> gauges;
    Buf<VelocityProbe<Dim>> probes;
    Buf<double> values;
    typename Backend::Workspace ws;

    // The plan's values, laid out as sample_values() lays them out; wall_body[j] is wall particle j's body.
    template <class PhysicsT>
    void sample(const PhysicsT& phys, const SamplePlan<Dim>& plan, const FluidView<Dim>& f, const Neighbourhood<Dim>& nb,
                const Index* wall_body, std::vector<double>& out) {
        const auto kernel = phys.kernel;
        const Index n = f.n;
        out.clear();
        if (plan.front) {
            const SurgeFrontParams p = *plan.front;
            constexpr double none = -std::numeric_limits<double>::infinity();
            out.push_back(front_or_nan(Backend::reduce(
                n, none, SURGE_LAMBDA(Index i) { return front_candidate(f, p, i, none); },
                SURGE_LAMBDA(double a, double b) { return a < b ? b : a; }, ws)));
        }
        read_points(plan.pressure, pressure, out, SURGE_LAMBDA(const PressureSensor<Dim>& q) {
            if (q.wall_force >= 0) return 0.0;  // read below, as a reduction
            return q.on_face ? q.read_on_face(kernel, nb.sources, nb.source_cells) : q.read(kernel, f);
        });
        const std::size_t first = out.size() - plan.pressure.size();
        for (std::size_t k = 0; k < plan.pressure.size(); ++k)  // the sensors that read the wall's force
            if (const int w = plan.pressure[k].wall_force; w >= 0) {
                const WallForceSensor<Dim>& s = plan.wall_force[w];
                out[first + k] = s.pressure(force_of(phys, f, nb, wall_body, s.force, s.weight));
            }
        for (const BodyForce<Dim>& body : plan.forces) {
            const Vec<Dim> F = force_of(phys, f, nb, wall_body, body, Unweighted{});
            for (int a = 0; a < Dim; ++a) out.push_back(F[a]);
        }
        read_points(plan.gauges, gauges, out, SURGE_LAMBDA(const WaterGauge<Dim>& g) { return g.read(kernel, f); });
        read_points(plan.velocity, probes, out, SURGE_LAMBDA(const VelocityProbe<Dim>& v) { return v.read(kernel, f); });
    }

    // The force on `body`, each fluid particle's contribution weighted (BodyForce::read): a reduction over the fluid.
    template <class PhysicsT, class Weight>
    Vec<Dim> force_of(const PhysicsT& phys, const FluidView<Dim>& f, const Neighbourhood<Dim>& nb, const Index* wall_body,
                      const BodyForce<Dim>& body, const Weight& weight) {
        using Force = SmallVec<Dim, double>;  // a plain aggregate, as a device reduction wants
        const Force F = Backend::reduce(
            f.n, Force::Zero(),
            SURGE_LAMBDA(Index i) {
                const Vec<Dim> c = weight(f.x[i], body.contribution(phys, f, nb, wall_body, i));
                Force r;
                for (int a = 0; a < Dim; ++a) r[a] = c[a];
                return r;
            },
            SURGE_LAMBDA(Force a, const Force& b) { return a += b; }, ws);
        Vec<Dim> v;
        for (int a = 0; a < Dim; ++a) v[a] = F[a];
        return v;
    }

    // One value per point measurement, a thread each, appended to out.
    template <class Point, class Read>
    void read_points(const std::vector<Point>& points, Buf<Point>& on_device, std::vector<double>& out, Read read) {
        const Index n = static_cast<Index>(points.size());
        if (n == 0) return;
        Backend::upload(on_device, points);
        values.resize(n);
        const Point* q = Backend::data(on_device);
        double* value = Backend::data(values);
        Backend::for_each(n, SURGE_LAMBDA(Index k) { value[k] = read(q[k]); });
        std::vector<double> host;
        Backend::download(host, values, n);
        out.insert(out.end(), host.begin(), host.end());
    }
};

}  // namespace surge
