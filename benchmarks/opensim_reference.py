"""The source model's own moment arms and glenohumeral centre, for
planner/muscles/data/mobl_arms_moment_arms.yaml (not part of plan-lift: needs OpenSim).

Run in a separate environment, never plan-lift's:
    python3 -m venv /tmp/osim-venv && /tmp/osim-venv/bin/pip install opensim numpy
    git show bb86d67a:examples/models/MOBL_ARMS_41.osim > MOBL_ARMS_41.osim   # pyomeca/biobuddy
    /tmp/osim-venv/bin/python benchmarks/opensim_reference.py MOBL_ARMS_41.osim check
    /tmp/osim-venv/bin/python benchmarks/opensim_reference.py MOBL_ARMS_41.osim flexion
    /tmp/osim-venv/bin/python benchmarks/opensim_reference.py MOBL_ARMS_41.osim glenohumeral

As the data file's header says: the named coordinates set (deg), every other one 0,
Model.assemble (the coordinate couplers set the girdle), Muscle.computeMomentArm about
shoulder_elv. `check` reprints entries of the file's coronal-abduction table (the
method's check, 2026-12-20: all four digits the same).
"""
import sys

import numpy as np
import opensim as osim

SHOULDER = ("DELT1", "DELT2", "DELT3", "SUPSP", "INFSP", "SUBSC", "TMIN", "TMAJ", "PECM1",
            "PECM2", "PECM3", "LAT1", "LAT2", "LAT3", "CORB", "TRIlong", "BIClong", "BICshort")


def main(path, mode):
    model = osim.Model(path)
    state = model.initSystem()
    coordinates = model.getCoordinateSet()

    def pose(values_deg):
        for i in range(coordinates.getSize()):
            coordinates.get(i).setValue(state, 0.0, False)
        for name, value in values_deg.items():
            coordinates.get(name).setValue(state, np.radians(value), False)
        model.assemble(state)
        model.realizePosition(state)

    def arm(name):
        return model.getMuscles().get(name).computeMomentArm(state,
                                                             coordinates.get("shoulder_elv"))

    if mode == "check":
        for angle in (15, 30, 60, 90):
            pose({"elv_angle": 0, "shoulder_elv": angle, "elbow_flexion": 17})
            print(angle, [round(arm(n), 4) for n in ("DELT1", "DELT2", "PECM3", "CORB")])
    elif mode == "flexion":
        angles = (30, 60, 90, 120, 150)
        table = {n: [] for n in SHOULDER}
        for angle in angles:
            pose({"elv_angle": 90, "shoulder_elv": angle, "elbow_flexion": 17})
            for n in SHOULDER:
                table[n].append(arm(n))
        print("angles_deg:", list(angles))
        for n, values in table.items():
            print(f"    {n}: [" + ", ".join(f"{x:.4f}" for x in values) + "]")
    elif mode == "glenohumeral":
        humerus = model.getBodySet().get("humerus")
        for angle in (0, 30, 60, 90, 120, 150):
            pose({"elv_angle": 90, "shoulder_elv": angle})
            p = humerus.getPositionInGround(state)
            print(angle, [round(p.get(i), 5) for i in range(3)])
    else:
        raise SystemExit(f"unknown mode {mode!r}: check, flexion or glenohumeral")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
