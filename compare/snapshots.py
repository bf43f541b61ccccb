# SPDX-License-Identifier: BSD-3-Clause
"""Side-by-side snapshots at the same times: SPH particles (coloured by pressure) | VOF alpha.

The VOF panel shows alpha.water with its 0.5 contour; the same contour is drawn over the SPH panel
for a direct comparison. Where the VOF case did not write fields at a time, the row holds the SPH
panel alone and the time is listed in `missing` (the report says so).
"""
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

import foam_fields  # noqa: E402
import particles  # noqa: E402


def _triangulation(xy):
    """Delaunay triangulation of cell centres, without triangles spanning unmeshed regions.

    Triangles with an edge longer than 2.5 cell spacings would bridge an obstacle cut out of the
    mesh (or a coarse-fine jump); masking them keeps the contour out of the solid.
    """
    tri = mtri.Triangulation(xy[:, 0], xy[:, 1])
    p = xy[tri.triangles]
    edges = np.linalg.norm(p - np.roll(p, 1, axis=1), axis=2).max(axis=1)
    spacing = np.median(edges)
    tri.set_mask(edges > 2.5 * spacing)
    return tri


def _draw_solids(ax, facts):
    for (x0, y0), (x1, y1) in facts.get("obstacles", []):
        ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color="0.4", zorder=3))


def snapshot_figure(sph, vof, times, path, facts, p_range=None):
    """Write the snapshot PNG; returns (path, times without VOF fields, times used per row).

    sph, vof: Run objects (either may be None). times [s]: wanted times; SPH uses its nearest
    snapshot (its time is printed in the panel title).
    """
    files = sph.particle_files() if sph is not None else []
    case = vof.vof_case() if vof is not None else None
    rows, missing = [], []
    for t in times:
        f, ts = particles.nearest_snapshot(files, t) if files else (None, float("nan"))
        field = foam_fields.read_field_at(case, t) if case is not None else None
        if field is None:
            missing.append(t)
        if f is not None or field is not None:
            rows.append((t, f, ts, field))
    if not rows:
        return None, missing, []
    fig, axes = plt.subplots(len(rows), 2, figsize=(10, 3.6 * len(rows)), squeeze=False)
    tank = facts.get("tank")
    if p_range is None:
        p_range = (0.0, 5000.0)
    for (t, f, ts, field), (ax_s, ax_v) in zip(rows, axes):
        tri = _triangulation(field[0][:, :2]) if field is not None else None
        if f is not None:
            snap = particles.read_particles(f)
            wall = snap["kind"] == particles.WALL_KIND
            x, y = snap["points"][:, 0], snap["points"][:, 1]
            ax_s.scatter(x[wall], y[wall], s=1, c="0.6")
            sc = ax_s.scatter(x[~wall], y[~wall], s=3, c=snap["pressure"][~wall], cmap="viridis",
                              vmin=p_range[0], vmax=p_range[1])
            fig.colorbar(sc, ax=ax_s, label="pressure [Pa]")
            if tri is not None:
                ax_s.tricontour(tri, field[1], levels=[0.5], colors="r", linewidths=1)
            ax_s.set_title(f"{sph.label}, t = {ts:.3f} s" + (f" (+ {vof.label} alpha = 0.5, red)" if tri else ""),
                           fontsize=8)
        else:
            ax_s.set_title("no SPH snapshot", fontsize=8)
        if tri is not None:
            # clip just inside [0, 1]: cells at alpha = 1 (or 1 + 1e-6) would otherwise fall outside the top level
            cf = ax_v.tricontourf(tri, np.clip(field[1], 1e-6, 1 - 1e-6), levels=np.linspace(0, 1, 11), cmap="Blues")
            ax_v.tricontour(tri, field[1], levels=[0.5], colors="r", linewidths=1.2)
            fig.colorbar(cf, ax=ax_v, label="alpha.water [-]")
            ax_v.set_title(f"{vof.label}, t = {t:.3f} s, alpha = 0.5 contour (red)", fontsize=8)
        else:
            ax_v.set_title(f"VOF fields not written at t = {t:.3f} s" if vof else "no VOF run", fontsize=8)
            ax_v.axis("off")
        for ax in (ax_s, ax_v):
            _draw_solids(ax, facts)
            ax.set_aspect("equal")
            if tank:
                ax.set_xlim(0, tank[0])
                ax.set_ylim(0, tank[1])
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path, missing, [r[0] for r in rows]
