"""The plan's summary as the terminal shows it: one line per finding."""
from __future__ import annotations

import collections

from planner.report.refinement import earlier_steps, last_step

from .muscle_summary import muscle_lines


def summary(plan, out_dir, n_figures: int) -> str:
    s = plan.settings
    lines = [f"plan-lift: {plan.subject['name']} - {s['exercise']['name']}, Model {plan.model}, "
             f"{plan.inertia} inertia, {s['scheme']} N={s['intervals']}, "
             f"T={s['duration_s']:g} s, grip {s['grip']}"]
    grip = f"{plan.grip_width_cm:.1f} cm ({plan.grip_width_pct:.1f} % of biacromial)"
    if plan.yaw_start_deg is not None:
        grip += f"; shoulder yaw {plan.yaw_start_deg:.1f} deg at start, {plan.yaw_end_deg:.1f} at end"
    lines.append(f"  grip width      {grip}")
    lines.append(f"  bar path        {plan.path_shape}, strays up to {plan.path_deviation_cm:.2f} cm "
                 f"from the straight start-end line, towards the {plan.path_bows_towards}")
    if plan.chest:
        lines.append(chest_line(plan.chest))
    width = max(16, max(len(joint) + 1 for joint in plan.joints))
    for joint in plan.joints:
        lines.append(f"  {joint:<{width}}effort {plan.effort_Nms[joint]:6.3f} N·m·s, peak "
                     f"{plan.peak_torque_Nm[joint]:6.2f} N·m, weight {plan.weights[joint]:g}")
    lines += _strength_lines(plan) + _bar_lines(plan) + _flare_lines(plan) + muscle_lines(plan)
    for curve, unit, label in ((plan.grip_curve, "%", "grip curve"),
                               (plan.flare_curve, "deg", "flare curve")):
        if curve:
            lines.append(_curve_line(curve, unit, label, plan.objective))
    solver = plan.solver
    lines.append(f"  solver          {solver['status']}, {solver['iterations']} iterations, "
                 f"solve {solver['solve_s']:.2f} s ({build_line(solver)})")
    if "starts" in solver:
        held = sum("start_pitch_held" in s for s in solver["starts"])
        lines.append(f"  starts          best of {len(solver['starts'])} initial guesses"
                     + (f" ({held} with the start pitch held on its top)" if held else "")
                     + f"; all starts took {solver['all_starts_solve_s']:.2f} s")
    if "refinement" in solver:
        lines.append("  refined mesh    " + refinement_line(solver["refinement"]))
    lines.append(f"  collocation     max error {plan.max_collocation_error:.1e}")
    for flag in plan.bound_flags:
        lines.append(f"  on a bound      {flag}")
    lines.append(f"  status          {plan.status}" + (
        "" if not plan.warnings else " - " + "; ".join(plan.warnings)))
    lines.append(f"  wrote           {out_dir}/ (plan.json, trajectory.csv, URDF, "
                 f"{n_figures} figures, animation.html)")
    return "\n".join(lines)


def build_line(solver: dict) -> str:
    """What building the arm model and the NLP cost. A process builds each once and every
    later start and curve point reuses them (planner.problems.kind.arm_model), so this
    solve's own build times are ~0 after the first: the first builds are what was paid.
    Plans from before the first-build fields keep their own times."""
    model_s = solver.get("model_first_build_s", solver["model_build_s"])
    nlp_s = solver.get("nlp_first_build_s", solver["nlp_build_s"])
    how = "loaded compiled" if solver.get("nlp_compiled") else "built"
    return f"model built in {model_s:.2f} s, NLP {how} in {nlp_s:.2f} s, once per process"


def _cm(metres: float) -> str:
    """Centimetres to 2 decimals without a "-0.00": the solver meets the chest bound only
    to its tolerance (~1e-8 m), which is not a bar through the chest."""
    return f"{round(100 * metres, 2) + 0.0:.2f}"


def chest_line(chest: dict) -> str:
    start = ("starts on it" if chest["contact"] == "start" else
             f"starts {100 * chest['start_bar_above_chest_m']:.1f} cm above it")
    return (f"  chest           chest_depth_m {chest['chest_depth_m']:.3f} m above the shoulder "
            f"joints; the bar {start}, lowest {_cm(chest['lowest_bar_above_chest_m'])} cm "
            "above it")


def refinement_line(refinement: dict) -> str:
    r = refinement
    # A first of two steps (planner.solve.refine.MAX_REFINE_STEPS) that did not solve.
    fine = "".join(f"{step}; " for step in earlier_steps(r, 1)) + (
        f"{last_step(r, 1)}, solve {r['fine_solve_s']:.1f} s (NLP build {r['fine_build_s']:.1f} s)")
    if r["kept"] != "refined":
        fine += f"; the plan on {r['from_intervals']} intervals is kept"
    return f"{r['reason']}; {fine}"


def _strength_lines(plan) -> list:
    section = plan.strength
    if not section:
        return []
    load = plan.subject.get("bar_load_kg", 0.0)
    peaks = ", ".join(f"{j} {section['peak_pct_capacity'][j]:.0f} % of "
                      f"{section['capacity_Nm'][j]:.0f} N·m" for j in plan.joints)
    stick = section["sticking"]
    return [f"  load            {load:g} kg bar; torque bound: {section['torque_bound']}",
            f"  peak torque     {peaks}",
            f"  sticking region {stick['joint']} at {stick['pct_capacity']:.0f} % of its strength, "
            f"t={stick['time_s']:.2f} s ({stick['lift_pct']:.0f} % of the lift, bar "
            f"{stick['bar_height_cm']:.1f} cm above the start)"]


def _bar_lines(plan) -> list:
    """A two-arm plan's push of each hand along the bar: its mean and its peak (the
    largest in size, with its sign; + outward, - a squeeze inward). Plans written before
    the hands could push along the bar have none."""
    lateral = (plan.bar or {}).get("lateral_force_N")
    if not lateral:
        return []
    parts = []
    for side, values in lateral.items():
        peak = max(values, key=abs)
        parts.append(f"{side} {sum(values) / len(values):+.1f} N mean, {peak:+.1f} N peak")
    return [f"  along the bar   {'; '.join(parts)} (each hand's push, + outward)"]


def _flare_lines(plan) -> list:
    from planner.report.quantities import flare_sections
    lines = []
    for side, flare in flare_sections(plan.flare).items():
        at = flare["at_sticking_deg"]
        lines.append(f"  elbow flare     {side + ': ' if side else ''}{flare['start_deg']:.1f} deg "
                     "at start" + (" (tucked, < 45 deg)" if flare["tucked_at_start"]
                                   else " (flared, >= 45 deg)")
                     + (f", {at:.1f} deg at the sticking point" if at is not None else ""))
    return lines


def _curve_line(curve, unit, label, plan_objective: float) -> str:
    counts = collections.Counter(point["status"] for point in curve["points"])
    tally = ", ".join(f"{n} {status}" for status, n in counts.items())
    if curve["best"] is None:
        return f"  {label:<16}no grid point solved ({tally})"
    band = f"{100 * curve['band_fraction']:g} %"
    # The plan's own grip joins the grid when no grid point is near it (planner.solve.curves).
    own = any(p.get("added_at_plan_grip") and p[curve["variable"]] == curve["best"]
              for p in curve["points"])
    best = "best point: the plan's own grip," if own else "best grid point"
    line = (f"  {label:<16}{best} {curve['best']:.4g} {unit}; within {band} of it: "
            f"{curve['band'][0]:.4g}-{curve['band'][1]:.4g} {unit} ({tally}; "
            f"{curve['solve_s']:.1f} s)")
    if plan_objective < curve["best_objective"] * (1.0 - curve["band_fraction"]):
        line += (f"; the plan itself (objective {plan_objective:.1f}) is more than {band} "
                 f"better than every grid point ({curve['best_objective']:.1f})")
    return line
