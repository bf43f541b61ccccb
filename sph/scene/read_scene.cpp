// SPDX-License-Identifier: BSD-3-Clause
// The scene schema: which keys exist, their units and defaults (documented in scenes/README.md).
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "scene/geometry_checks.hpp"
#include "scene/table_reader.hpp"

namespace surge {

namespace {

void require(bool ok, TableReader& r, std::string_view key, const std::string& expected) {
    if (!ok) r.fail(key, expected);
}

void read_geometry(TableReader& top, Scene& s) {
    const int d = s.dimensions;
    auto tank = top.table("tank");
    if (!tank) top.fail("tank", "missing; expected a [tank] table with size = [...] in m");
    s.tank_size = tank->point("size", d, "m");
    for (int a = 0; a < d; ++a) require(s.tank_size[a] > 0, *tank, "size", "expected positive sizes [m]");
    s.open_top = tank->boolean_or("open_top", true);
    tank->finish();

    for (TableReader& f : top.tables("fluid")) {
        FluidBlock b;
        b.lo = f.point("min", d, "m");
        b.hi = f.point("max", d, "m");
        b.needs_spacing = f.optional_number("needs_spacing", "m");
        b.fill = f.word_or("fill", {"whole_spacings", "exact"}, "whole_spacings") == "exact" ? FluidFill::exact
                                                                                            : FluidFill::whole_spacings;
        f.finish();
        s.fluid.push_back(b);
    }
    for (TableReader& o : top.tables("obstacle")) {
        Obstacle b;
        b.name = o.text_or("name", "obstacle" + std::to_string(s.obstacles.size() + 1));
        b.lo = o.point("min", d, "m");
        b.hi = o.point("max", d, "m");
        o.finish();
        s.obstacles.push_back(b);
    }
}

void read_physics(TableReader& top, Scene& s) {
    PhysicsChoice& ph = s.physics;
    if (auto w = top.table("water")) {
        s.density = w->number_or("density", "kg/m^3", s.density);
        s.kinematic_viscosity = w->number_or("kinematic_viscosity", "m^2/s", s.kinematic_viscosity);
        require(s.density > 0, *w, "density", "expected a positive density [kg/m^3]");
        require(s.kinematic_viscosity >= 0, *w, "kinematic_viscosity", "expected >= 0 [m^2/s]");
        w->finish();
    }
    s.gravity = top.number_or("gravity", "m/s^2", s.gravity);
    require(s.gravity >= 0, top, "gravity", "expected >= 0 [m/s^2] (it acts downwards)");

    if (auto k = top.table("kernel")) {
        ph.kernel = k->word_or("type", {"cubic_spline", "wendland_c2"}, "cubic_spline") == "wendland_c2"
                        ? KernelKind::wendland_c2
                        : KernelKind::cubic_spline;
        ph.smoothing_length_ratio = k->number_or("smoothing_length_ratio", "-", ph.smoothing_length_ratio);
        require(ph.smoothing_length_ratio > 0, *k, "smoothing_length_ratio", "expected h/dx > 0");
        k->finish();
    }
    if (auto e = top.table("equation_of_state")) {
        e->word_or("type", {"tait"}, "tait");
        ph.gamma = e->number_or("gamma", "-", ph.gamma);
        ph.sound_speed = e->optional_number("sound_speed", "m/s");
        ph.negative_pressure = e->word_or("negative_pressure", {"tait", "zero"}, "tait") == "tait";
        require(ph.gamma >= 1, *e, "gamma", "expected gamma >= 1");
        require(!ph.sound_speed || *ph.sound_speed > 0, *e, "sound_speed", "expected > 0 [m/s]");
        e->finish();
    }
    if (auto f = top.table("free_surface")) {
        ph.free_surface_ratio = f->number_or("density_ratio", "-", 0.95);
        require(ph.free_surface_ratio > 0 && ph.free_surface_ratio < 1, *f, "density_ratio", "expected 0 < beta < 1");
        f->finish();
    }
    if (auto v = top.table("viscosity")) {
        v->word_or("model", {"lo_shao_2002"}, "lo_shao_2002");
        ph.viscosity = ViscosityKind::lo_shao_2002;
        v->finish();
    }
    if (auto av = top.table("artificial_viscosity")) {
        av->word_or("model", {"monaghan_1992"}, "monaghan_1992");
        ArtificialViscosityParams p;
        p.alpha = av->number("alpha", "-");
        p.beta = av->number_or("beta", "-", 0.0);
        require(p.alpha >= 0, *av, "alpha", "expected >= 0");
        require(p.beta >= 0, *av, "beta", "expected >= 0");
        ph.artificial_viscosity = p;
        av->finish();
    }
    if (auto x = top.table("xsph")) {
        ph.xsph_epsilon = x->number_or("epsilon", "-", 0.5);
        require(*ph.xsph_epsilon >= 0 && *ph.xsph_epsilon <= 1, *x, "epsilon", "expected 0 <= epsilon <= 1");
        ph.xsph_fluid_only = x->word_or("neighbours", {"all", "fluid"}, "all") == "fluid";
        if (*ph.xsph_epsilon == 0) ph.xsph_epsilon.reset();  // 0: off, and computed not at all
        x->finish();
    }
    if (auto dd = top.table("density_diffusion")) {
        ph.density_diffusion =
            dd->word_or("model", {"molteni_colagrossi_2009", "fourtakas_2019"}, "molteni_colagrossi_2009") == "fourtakas_2019"
                ? DensityDiffusionKind::fourtakas_2019
                : DensityDiffusionKind::molteni_colagrossi_2009;
        ph.density_diffusion_delta = dd->number_or("delta", "-", 0.1);
        require(*ph.density_diffusion_delta > 0 && *ph.density_diffusion_delta <= 1, *dd, "delta", "expected 0 < delta <= 1");
        dd->finish();
    }
    if (auto r = top.table("density_reinitialisation")) {
        r->word_or("model", {"shepard"}, "shepard");
        DensityReinitialisation dr;
        dr.every = r->integer_or("every", dr.every);
        dr.hydrostatic_correction = r->boolean_or("hydrostatic_correction", dr.hydrostatic_correction);
        require(dr.every >= 1, *r, "every", "expected a number of steps >= 1");
        ph.density_reinitialisation = dr;
        r->finish();
    }
    if (auto sh = top.table("shifting")) {
        sh->word_or("model", {"lind_2012"}, "lind_2012");
        ShiftingParams p;
        const int d = s.dimensions;
        p.coefficient = sh->number_or("coefficient", "-", p.coefficient);
        p.free_surface_threshold = sh->number_or("free_surface_threshold", "-", d == 2 ? 1.5 : 2.75);
        p.max_shift = sh->number_or("max_shift", "-", p.max_shift);
        require(p.coefficient > 0, *sh, "coefficient", "expected A > 0 (D = A h |v| dt)");
        require(p.free_surface_threshold > 0 && p.free_surface_threshold < d, *sh, "free_surface_threshold",
                "expected 0 < threshold < " + std::to_string(d) + " (div r is the dimension count in the bulk)");
        require(p.max_shift > 0 && p.max_shift <= 0.5, *sh, "max_shift", "expected 0 < max_shift <= 0.5, a fraction of dx");
        ph.shifting = p;
        sh->finish();
    }
    if (auto w = top.table("walls")) {
        if (auto lj = w->table("lennard_jones")) {
            ph.repulsive_wall = true;
            ph.wall_r0 = lj->optional_number("cutoff", "m");
            ph.wall_strength = lj->optional_number("strength", "m^2/s^2");
            require(!ph.wall_r0 || *ph.wall_r0 > 0, *lj, "cutoff", "expected > 0 [m]");
            require(!ph.wall_strength || *ph.wall_strength > 0, *lj, "strength", "expected > 0 [m^2/s^2]");
            lj->finish();
        }
        if (auto a = w->table("adami_2012")) {
            ph.pressure_walls = true;
            a->finish();
            if (w->has("ghosts"))
                w->fail("adami_2012", "the generalised wall of Adami et al. 2012 replaces the mirrored ghosts; "
                                      "expected [walls.adami_2012] or [walls.ghosts], not both");
        }
        if (auto g = w->table("ghosts")) {
            ph.ghosts = g->word_or("velocity", {"mirrored", "opposite"}, "mirrored") == "opposite"
                            ? GhostKind::opposite_velocity
                            : GhostKind::mirrored_velocity;
            g->finish();
        }
        w->finish();
    }
    if (auto t = top.table("time_stepping")) {
        const std::string scheme = t->word_or("scheme", {"predictor_corrector", "verlet", "two_step_verlet"}, "verlet");
        s.time_stepping.scheme = scheme == "verlet"            ? TimeScheme::verlet
                                 : scheme == "two_step_verlet" ? TimeScheme::two_step_verlet
                                                               : TimeScheme::predictor_corrector;
        if (t->has("euler_every") && s.time_stepping.scheme != TimeScheme::two_step_verlet)
            t->fail("euler_every", "only with scheme = \"two_step_verlet\" (the other schemes take no first-order steps)");
        s.time_stepping.euler_every = t->integer_or("euler_every", s.time_stepping.euler_every);
        require(s.time_stepping.euler_every >= 1, *t, "euler_every", "expected a number of steps >= 1");
        s.time_stepping.courant = t->number_or("courant", "-", s.time_stepping.courant);
        s.time_stepping.force = t->number_or("force", "-", s.time_stepping.force);
        s.time_stepping.viscous = t->number_or("viscous", "-", s.time_stepping.viscous);
        require(s.time_stepping.courant > 0 && s.time_stepping.courant <= 1, *t, "courant", "expected 0 < courant <= 1");
        require(s.time_stepping.force > 0 && s.time_stepping.force <= 1, *t, "force", "expected 0 < force <= 1");
        require(s.time_stepping.viscous > 0 && s.time_stepping.viscous <= 1, *t, "viscous", "expected 0 < viscous <= 1");
        t->finish();
    }
    if (auto nb = top.table("neighbours")) {
        s.neighbours.pair_evaluation = nb->word_or("pair_evaluation", {"per_particle", "once"}, "per_particle") == "once"
                                           ? PairEvaluation::once
                                           : PairEvaluation::per_particle;
        s.neighbours.search = nb->word_or("search", {"cells", "verlet_lists"}, "cells") == "verlet_lists"
                                  ? NeighbourSearch::verlet_lists
                                  : NeighbourSearch::cells;
        if (nb->has("skin") && s.neighbours.search != NeighbourSearch::verlet_lists)
            nb->fail("skin", "only with search = \"verlet_lists\" (the cell search has no lists to keep)");
        s.neighbours.skin = nb->number_or("skin", "-", s.neighbours.skin);
        require(s.neighbours.skin > 0 && s.neighbours.skin <= 1, *nb, "skin",
                "expected 0 < skin <= 1, a fraction of the support radius 2h");
        nb->finish();
    }
}

void read_measurements(TableReader& top, Scene& s) {
    auto m = top.table("measurements");
    if (!m) return;
    const int d = s.dimensions;
    MeasurementSpec& ms = s.measurements;
    ms.sampling_interval = m->number_or("sampling_interval", "s", 0.0);
    require(ms.sampling_interval >= 0, *m, "sampling_interval", "expected >= 0 [s] (0: every step)");
    if (auto f = m->table("surge_front")) {
        SurgeFrontSpec sf;
        sf.height = f->number("height", "m");
        sf.min_neighbours = f->integer_or("min_neighbours", sf.min_neighbours);
        require(sf.height > 0, *f, "height", "expected > 0 [m]");
        require(sf.min_neighbours >= 0, *f, "min_neighbours", "expected >= 0");
        f->finish();
        ms.surge_front = sf;
    }
    for (TableReader& p : m->tables("pressure")) {
        PressureSensorSpec ps;
        ps.name = p.text_or("name", "P" + std::to_string(ms.pressure.size() + 1));
        ps.point = p.point("point", d, "m");
        ps.normal = p.point("normal", d, "-");
        double n2 = 0;
        for (int a = 0; a < d; ++a) n2 += ps.normal[a] * ps.normal[a];
        require(std::abs(n2 - 1.0) < 1e-6, p, "normal", "expected a unit vector pointing into the fluid");
        if (p.word_or("reading", {"kernel", "wall_force"}, "kernel") == "wall_force") ps.reading = PressureReading::wall_force;
        p.finish();
        ms.pressure.push_back(ps);
    }
    for (TableReader& f : m->tables("force")) {
        std::string body = f.text_or("body", "");
        bool known = false;
        for (const Obstacle& o : s.obstacles) known = known || o.name == body;
        require(known, f, "body", "expected the name of an [[obstacle]], got \"" + body + "\"");
        f.finish();
        ms.force_bodies.push_back(body);
    }
    for (TableReader& g : m->tables("gauge")) {
        GaugeSpec gs;
        gs.name = g.text_or("name", "H" + std::to_string(ms.gauges.size() + 1));
        const Point xy = g.point("position", d - 1, "m");
        for (int a = 0; a < d - 1; ++a) gs.position[a] = xy[a];
        g.finish();
        ms.gauges.push_back(gs);
    }
    for (TableReader& v : m->tables("velocity")) {
        VelocityProbeSpec vs;
        vs.point = v.point("point", d, "m");
        const std::string c = v.word_or("component", {"x", "y", "z"}, "x");
        vs.component = c == "x" ? 0 : (c == "y" ? 1 : 2);
        require(vs.component < d, v, "component", "expected a component of a " + std::to_string(d) + "D vector");
        vs.name = v.text_or("name", std::string("u") + c);
        v.finish();
        ms.velocity.push_back(vs);
    }
    m->finish();
}

}  // namespace

Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(file.string() + ": " + (std::filesystem::exists(file, ec) ? "not a file" : "no such scene file"));
    toml::table doc;
    try {
        doc = toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        throw InputError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                         std::string(e.description()));
    }
    for (const std::string& o : overrides) apply_override(doc, o);

    Scene s;
    {
        toml::table canon = doc;
        canon.erase("end_time");
        std::ostringstream text;
        text << canon;
        s.canonical = text.str();
    }
    s.file = file;
    s.name = file.stem().string();
    TableReader top(doc, "", file.string());
    s.description = top.text_or("description", "");
    s.dimensions = top.integer_or("dimensions", 2);
    require(s.dimensions == 2 || s.dimensions == 3, top, "dimensions", "expected 2 or 3");
    s.particle_spacing = top.number("particle_spacing", "m");
    require(s.particle_spacing > 0, top, "particle_spacing", "expected > 0 [m]");
    s.end_time = top.number("end_time", "s");
    require(s.end_time > 0, top, "end_time", "expected > 0 [s]");
    s.output_interval = top.number_or("output_interval", "s", s.end_time / 50);
    require(s.output_interval > 0, top, "output_interval", "expected > 0 [s]");

    read_geometry(top, s);
    read_physics(top, s);
    read_measurements(top, s);
    top.finish();
    check_geometry(top, s);
    return s;
}

double initial_depth(const Scene& s) {
    const int up = s.dimensions - 1;
    double H = 0;
    for (const FluidBlock& b : s.fluid)
        if (!b.needs_spacing || s.particle_spacing <= *b.needs_spacing) H = std::max(H, b.hi[up]);
    return H;
}

}  // namespace surge
