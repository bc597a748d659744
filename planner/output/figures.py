"""Figures of a plan (matplotlib, headless). Functions return figures; the CLI saves them."""
from __future__ import annotations

import functools

import numpy as np


# Every figure is drawn at the resolution it is saved at: the layout (tight_layout) and
# the PNG then share one Agg renderer, whose text metrics matplotlib caches, instead of
# laying every label out again at another dpi. Measured on case-elbow's 8 figures, fonts
# loaded: 2.96 s of CPU before; this, no bbox_inches="tight" and zlib level 1 together
# 2.17 s; with png_bytes' check for ink outside the figure 2.25-2.6 s.
PNG_DPI = 120
# zlib level 1 instead of Pillow's 6: a third of the encoding time for PNGs ~8 % larger
# (case-elbow's 8 figures: 570 -> 616 kB).
PNG_COMPRESS_LEVEL = 1


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["figure.dpi"] = PNG_DPI
    import matplotlib.pyplot as plt
    return plt


# Paths are in the world frame: x horizontal (towards the feet when lying), z up.
# (x points to the feet on a bench, forward from the chest when upright)
AXIS_LABELS = {0: "x, horizontal (cm)", 1: "y, lateral (cm)", 2: "z, up (cm)"}
PROJECTIONS = (("side view (x-z)", 0, 2), ("top view (x-y)", 0, 1), ("front view (y-z)", 1, 2))

# Joint names as a lifter reads them (the study's names stay in plan.json and the CSV).
JOINT_WORDS = {"shoulder_yaw": "shoulder, arm in/out (yaw)",
               "shoulder_pitch": "shoulder, arm up/down (pitch)",
               "shoulder_rotation": "shoulder, upper-arm rotation",
               "elbow": "elbow", "wrist": "wrist"}


def joint_words(joint: str) -> str:
    """'right_shoulder_yaw' -> 'right shoulder, arm in/out (yaw)'."""
    for side in ("right_", "left_"):
        if joint.startswith(side):
            return side[:-1] + " " + JOINT_WORDS.get(joint[len(side):], joint[len(side):])
    return JOINT_WORDS.get(joint, joint)


def _title(plan) -> str:
    exercise = plan.settings.get("exercise", {}).get("name", "flat-bench")
    protected = [part for part in ("shoulder", "elbow") if plan.subject.get(part, "none") != "none"]
    care = f"protecting the {' and '.join(protected)}" if protected else "no joint protected"
    return (f"{plan.subject['name']}, {exercise}, {care} (Model {plan.model}; joint weights "
            + ", ".join(f"{w:g}" for w in plan.weights.values()) + ")")


def bar_path_3d(plan):
    plt = pyplot()
    fig = plt.figure(figsize=(7.5, 7))
    ax = fig.add_subplot(projection="3d")
    path = 100 * plan.hand_path_m
    ax.plot(*path.T, color="C0", lw=2, label="bar (hand) path")
    for knot, label, color in ((0, "start pose", "C2"), (-1, "end pose", "C3")):
        arm = 100 * plan.skeleton_m[knot]
        ax.plot(*arm.T, "-o", color=color, lw=3, ms=4, label=label)
    ax.scatter([0], [0], [0], color="k", s=30, label="shoulder")
    points = np.vstack([path, 100 * plan.skeleton_m.reshape(-1, 3)])
    span = np.ptp(points, axis=0)
    ax.set_box_aspect(np.maximum(span, 1.0))   # equal scale on all axes
    for axis, setter in enumerate((ax.set_xlabel, ax.set_ylabel, ax.set_zlabel)):
        setter(AXIS_LABELS[axis])
    ax.view_init(elev=20, azim=-60)
    ax.set_title(f"Bar path in 3D\n{_title(plan)}")
    ax.legend(loc="upper left", fontsize=8)
    return fig


def bar_path_projections(plan):
    label = f"{plan.subject['name']} ({plan.path_shape}, {plan.path_deviation_cm:.1f} cm)"
    return path_projections([(label, plan)], _title(plan))


def path_projections(series, title: str):
    """Side, top and front projections of several (label, plan) bar paths."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.8))
    for ax, (name, i, j) in zip(axes, PROJECTIONS):
        for n, (label, p) in enumerate(series):
            path = 100 * p.hand_path_m
            ax.plot(path[:, i], path[:, j], color=f"C{n}", lw=2, label=label)
            ax.plot(path[[0, -1], i], path[[0, -1], j], "--", color=f"C{n}", lw=1, alpha=0.6)
            ax.plot(path[0, i], path[0, j], "o", color=f"C{n}", ms=5)
        ax.plot(0, 0, "k+", ms=10)
        ax.set_xlabel(AXIS_LABELS[i])
        ax.set_ylabel(AXIS_LABELS[j])
        ax.set_title(name)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle(f"Bar path projections (dashed: straight start-end line, o: start, "
                 f"+: shoulder)\n{title}")
    fig.tight_layout()
    return fig


def torque_overlay(series, title: str, joints=None):
    """One panel per joint, one line per (label, plan): torque profiles of a sweep."""
    plt = pyplot()
    joints = joints or series[0][1].joints
    fig, axes = plt.subplots(1, len(joints), figsize=(5 * len(joints), 4.2), squeeze=False)
    for ax, joint in zip(axes[0], joints):
        for n, (label, p) in enumerate(series):
            j = p.joints.index(joint)
            ax.plot(p.time_s, p.tau_Nm[:, j], color=f"C{n}", lw=1.8,
                    label=f"{label}: {p.effort_Nms[joint]:.2f} N·m·s")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_title(joint)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("torque (N·m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Joint torques (legend: effort)\n{title}")
    fig.tight_layout()
    return fig


def scatter_line(xs, ys, labels, xlabel: str, ylabel: str, title: str):
    """A small trend plot (e.g. grip width against brachial index)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ax.plot(xs, ys, "o-", lw=2)
    for x, y, label in zip(xs, ys, labels):
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(4, 6), fontsize=8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def _per_joint_series(plan, values, labels, ylabel, title):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for j, label in enumerate(labels):
        ax.plot(plan.time_s, values[:, j], lw=2, label=label)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(f"{title}\n{_title(plan)}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9)
    fig.tight_layout()
    return fig


def joint_angles(plan):
    return _per_joint_series(plan, np.degrees(plan.q_rad), [joint_words(j) for j in plan.joints],
                             "joint angle (deg)",
                             "Joint angles")


def torques(plan):
    labels = [f"{joint_words(joint)} (effort {plan.effort_Nms[joint]:.2f} N·m·s, "
              f"weight {plan.weights[joint]:g})" for joint in plan.joints]
    return _per_joint_series(plan, plan.tau_Nm, labels, "joint torque (N·m)", "Joint torques")


def collocation_error(plan):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4))
    mid = 0.5 * (plan.time_s[:-1] + plan.time_s[1:])
    ax.semilogy(mid, np.maximum(plan.collocation_errors, 1e-16), ".-", lw=1)
    ax.axhline(plan.max_collocation_error, color="C3", ls="--",
               label=f"max {plan.max_collocation_error:.1e}")
    ax.set_xlabel("time (s), interval midpoint")
    ax.set_ylabel("max |defect| per interval (rad, rad/s)")
    ax.set_title(f"Collocation error, re-evaluated with Pinocchio\n{_title(plan)}")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    return fig


def torque_capacity(plan):
    """|torque| as % of each joint's strength, with the sticking point marked."""
    section = plan.strength
    capacity = np.array([section["capacity_Nm"][j] for j in plan.joints])
    pct = 100.0 * np.abs(plan.tau_Nm) / capacity
    labels = [f"{joint_words(j)} (strength {section['capacity_Nm'][j]:.0f} N·m, peak "
              f"{section['peak_pct_capacity'][j]:.0f} %)" for j in plan.joints]
    fig = _per_joint_series(plan, pct, labels, "|torque| (% of joint strength)",
                            f"Torque vs strength (bound: {section['torque_bound']})")
    stick = section["sticking"]
    ax = fig.axes[0]
    ax.axvline(stick["time_s"], color="k", ls=":", lw=1)
    ax.annotate(f"sticking: {stick['joint']} {stick['pct_capacity']:.0f} % at "
                f"{stick['time_s']:.2f} s", (stick["time_s"], stick["pct_capacity"]),
                textcoords="offset points", xytext=(6, -12), fontsize=8)
    return fig


def elbow_flare(plan):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4))
    from ..report.quantities import flare_sections
    for side, section in flare_sections(plan.flare).items():
        flare = np.array([np.nan if f is None else f for f in section["flare_deg"]], float)
        ax.plot(plan.time_s, flare, lw=2, label=f"{side} elbow flare".strip())
    ax.axhline(45.0, color="C3", ls="--", lw=1, label="45 deg: tucked below")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("elbow flare (deg)")
    ax.set_title(f"Elbow flare (gaps: upper arm > 60 deg out of the bench plane)\n{_title(plan)}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9)
    fig.tight_layout()
    return fig


def plan_curve_point(plan, curve: dict):
    """(x, objective) of the plan itself on one of its cost curves, or None: the free
    plan usually sits between grid points (or beyond them, on a bound), and leaving it
    off makes the best grid point look like the answer."""
    if curve["variable"] == "grip_pct":
        return plan.grip_width_pct, plan.objective
    from .plan import flare_sections
    sections = flare_sections(plan.flare)
    if curve["variable"] == "flare_deg" and list(sections) == [""]:
        return sections[""]["start_deg"], plan.objective
    return None


def cost_curve(plan, curve: dict, xlabel: str, title: str):
    """Objective and each joint's effort against the fixed variable, with the plan's own
    point; the band within 2 % of the best grid point shaded."""
    plt = pyplot()
    key = curve["variable"]
    points = [p for p in curve["points"] if p["status"] == "solved"]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    xs = [p[key] for p in points]
    top.plot(xs, [p["objective"] for p in points], "o-", lw=2, color="k",
             label="the same lift with this value held fixed")
    failed = [p for p in curve["points"] if p["status"] != "solved"]
    if failed:
        low = min([p["objective"] for p in points] + [plan.objective])
        top.plot([p[key] for p in failed], [low] * len(failed), "x", color="C3", ms=9,
                 label="cannot be done (not posable or not solved)")
    if curve.get("band"):
        for ax in (top, bottom):
            ax.axvspan(*curve["band"], color="C2", alpha=0.15)
        top.axvline(curve["best"], color="C2", lw=1,
                    label=f"best fixed value {curve['best']:.4g}; shaded: within "
                          f"{100 * curve['band_fraction']:g} % of it")
    own = plan_curve_point(plan, curve)
    if own is not None:
        unit = " %" if key == "grip_pct" else " deg"
        top.plot(*own, "*", color="C1", ms=16, mec="k", zorder=5,
                 label=f"your plan: {own[0]:.0f}{unit}, cost {own[1]:.1f}")
        for ax in (top, bottom):
            ax.axvline(own[0], color="C1", lw=1, ls="--")
    top.set_ylabel("cost (weighted joint effort;\nlower is easier on the joints)")
    top.legend(fontsize=8)
    for n, joint in enumerate(plan.joints):
        bottom.plot(xs, [p["effort_Nms"][joint] for p in points], "o-", color=f"C{n + 4}",
                    label=joint_words(joint))
        if own is not None:
            bottom.plot(own[0], plan.effort_Nms[joint], "*", color=f"C{n + 4}", ms=12, mec="k")
    bottom.set_ylabel("effort of each joint (N·m·s)")
    bottom.set_xlabel(xlabel)
    bottom.legend(fontsize=8, title="stars: your plan", title_fontsize=8)
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    if key == "grip_pct":            # a lifter measures the grip in cm, not in %
        width_cm = 100.0 * plan.subject["biacromial_m"]
        cm = top.secondary_xaxis("top", functions=(lambda pct: pct * width_cm / 100.0,
                                                   lambda c: 100.0 * c / width_cm))
        cm.set_xlabel("grip width between the hands (cm)", fontsize=8)
    top.set_title(f"{title}\n{_title(plan)}", fontsize=10)
    fig.tight_layout()
    return fig


PLAN_FIGURES = {"bar_path_3d": bar_path_3d, "bar_path_projections": bar_path_projections,
                "joint_angles": joint_angles, "torques": torques,
                "collocation_error": collocation_error}


def plan_figures(plan) -> dict:
    """name -> matplotlib figure, for every figure one plan has data for."""
    return {name: make() for name, make in plan_figure_makers(plan).items()}


def plan_figure_makers(plan) -> dict:
    """name -> a callable without arguments that draws that figure of `plan` (each one on
    its own, so that they can be drawn on several cores)."""
    makers = {name: functools.partial(make, plan) for name, make in PLAN_FIGURES.items()}
    if plan.strength:
        makers["torque_capacity"] = functools.partial(torque_capacity, plan)
    if plan.flare:
        makers["elbow_flare"] = functools.partial(elbow_flare, plan)
    if plan.grip_curve:
        makers["grip_curve"] = functools.partial(
            cost_curve, plan, plan.grip_curve, "grip width (% of shoulder width, biacromial)",
            "What another grip width would cost you")
    if plan.flare_curve:
        makers["flare_curve"] = functools.partial(
            cost_curve, plan, plan.flare_curve,
            "elbow flare at the start (deg; 0 = elbows at your sides)",
            "What another elbow flare would cost you")
    if plan.joint_loads:
        makers["joint_loads"] = functools.partial(_joint_loads_figure, plan)
    return makers


def _joint_loads_figure(plan):
    from .load_figures import joint_loads_figure
    return joint_loads_figure(plan, pyplot())


def drawn_png(make) -> bytes:
    """PNG bytes of the figure `make()` draws: one task for planner.solve.parallel."""
    return png_bytes(make())


def png_bytes(fig, dpi: int = PNG_DPI) -> bytes:
    """The figure as PNG. Cropped to its ink (bbox_inches="tight", which lays every text
    out twice more) only where tight_layout cannot have placed everything: a 3D axes
    (whose margins it leaves), or anything sticking out of the figure (a title longer than
    the figure is wide)."""
    import io
    fig.set_dpi(dpi)
    crop = any(ax.name == "3d" for ax in fig.axes) or sticks_out(fig)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL},
                bbox_inches="tight" if crop else None)
    pyplot().close(fig)
    return buffer.getvalue()


def sticks_out(fig) -> bool:
    """Whether any of the figure's ink lies outside it (by more than a pixel)."""
    ink = fig.get_tightbbox(fig.canvas.get_renderer()).transformed(fig.dpi_scale_trans)
    edge = fig.bbox
    return (ink.x0 < edge.x0 - 1 or ink.y0 < edge.y0 - 1 or ink.x1 > edge.x1 + 1
            or ink.y1 > edge.y1 + 1)
