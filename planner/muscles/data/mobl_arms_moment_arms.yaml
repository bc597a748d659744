# The source model's own moment arms (m), with all its wrapping surfaces, conditional and
# moving path points and its scapulohumeral rhythm: the reference our simplified paths are
# measured against (tests/test_muscles_source.py).
#
# Computed here with OpenSim 4.6 (PyPI wheel `opensim`, in a separate environment: not a
# dependency of plan-lift) from MOBL_ARMS_41.osim (the file cited in mobl_arms.yaml), as
# Muscle.computeMomentArm(state, coordinate) after setting the coordinates below (all
# others 0; coupled coordinates from the model's couplers) and Model.assemble.
# The numbers are the source model's, not measurements on people.

elbow_flexion:
  # elv_angle 0, shoulder_elv 0, shoulder_rot 0, pro_sup 0; moment arm about elbow_flexion
  angles_deg: [0, 30, 60, 90, 120]
  moment_arm_m:
    BIClong: [0.0112, 0.0233, 0.0372, 0.0458, 0.0441]
    BICshort: [0.0112, 0.0233, 0.0372, 0.0458, 0.0441]
    BRA: [0.0100, 0.0123, 0.0167, 0.0227, 0.0235]
    BRD: [0.0132, 0.0318, 0.0579, 0.0786, 0.0897]
    TRIlong: [-0.0201, -0.0241, -0.0212, -0.0196, -0.0192]
    TRIlat: [-0.0201, -0.0241, -0.0212, -0.0196, -0.0192]
    TRImed: [-0.0201, -0.0241, -0.0212, -0.0196, -0.0192]

shoulder_elv:
  # abduction in the coronal plane: elv_angle 0, shoulder_rot 0, elbow_flexion 17 deg,
  # pro_sup 0; moment arm about shoulder_elv (thoracohumeral elevation)
  angles_deg: [15, 30, 60, 90]
  moment_arm_m:
    DELT1: [-0.0101, -0.0053, 0.0080, 0.0229]
    DELT2: [0.0283, 0.0299, 0.0286, 0.0276]
    DELT3: [0.0184, 0.0161, 0.0038, -0.0130]
    SUPSP: [0.0202, 0.0181, 0.0114, 0.0034]
    INFSP: [0.0022, 0.0011, 0.0004, 0.0008]
    SUBSC: [0.0110, 0.0100, 0.0067, 0.0011]
    TMIN: [-0.0087, -0.0101, -0.0117, -0.0118]
    TMAJ: [-0.0113, -0.0163, -0.0246, -0.0282]
    PECM1: [-0.0251, -0.0183, -0.0032, 0.0110]
    PECM2: [-0.0507, -0.0433, -0.0273, -0.0126]
    PECM3: [-0.0645, -0.0606, -0.0442, -0.0260]
    LAT1: [-0.0029, -0.0096, -0.0187, -0.0219]
    LAT2: [-0.0004, -0.0086, -0.0207, -0.0262]
    LAT3: [-0.0169, -0.0252, -0.0334, -0.0349]
    CORB: [-0.0353, -0.0382, -0.0356, -0.0258]

shoulder_elv_flexion:
  # flexion in the sagittal plane, the press's plane: elv_angle 90 deg, shoulder_rot 0,
  # elbow_flexion 17 deg, pro_sup 0; moment arm about shoulder_elv. Computed 2026-12-20
  # with OpenSim 4.6 (4.6-2026-06-22-85aaf64) on the same file and in the same way as the
  # tables above (coordinates set, others 0, Model.assemble for the couplers,
  # Muscle.computeMomentArm); the script reproduced the shoulder_elv table above to all
  # four digits first (benchmarks/opensim_reference.py, its modes check and flexion).
  angles_deg: [30, 60, 90, 120, 150]
  moment_arm_m:
    DELT1: [0.0437, 0.0420, 0.0252, -0.0032, -0.0235]
    DELT2: [0.0131, 0.0190, 0.0210, 0.0206, 0.0203]
    DELT3: [-0.0241, -0.0178, -0.0118, 0.0094, 0.0225]
    SUPSP: [-0.0031, -0.0014, 0.0008, 0.0022, 0.0022]
    INFSP: [0.0052, 0.0052, 0.0036, 0.0012, -0.0006]
    SUBSC: [-0.0090, -0.0042, 0.0018, 0.0069, 0.0108]
    TMIN: [-0.0005, -0.0014, -0.0012, 0.0005, 0.0034]
    TMAJ: [-0.0326, -0.0346, -0.0297, -0.0198, -0.0207]
    PECM1: [0.0135, -0.0052, -0.0195, -0.0194, -0.0163]
    PECM2: [-0.0111, -0.0356, -0.0410, -0.0423, -0.0320]
    PECM3: [-0.0312, -0.0504, -0.0501, -0.0452, -0.0318]
    LAT1: [-0.0283, -0.0269, -0.0218, -0.0279, -0.0311]
    LAT2: [-0.0318, -0.0304, -0.0250, -0.0254, -0.0350]
    LAT3: [-0.0455, -0.0442, -0.0368, -0.0281, -0.0377]
    CORB: [0.0008, -0.0181, -0.0317, -0.0372, -0.0349]
    TRIlong: [-0.0209, -0.0231, -0.0218, -0.0221, -0.0196]
    BIClong: [0.0068, 0.0073, 0.0089, 0.0098, 0.0061]
    BICshort: [-0.0073, -0.0256, -0.0325, -0.0318, -0.0263]

# The source's glenohumeral centre (humerus origin) in the thorax frame (m), elv_angle
# 90 deg, same OpenSim run (benchmarks/opensim_reference.py glenohumeral): it moves with
# the girdle, 7.0 cm from 0 to 150 deg of elevation (6.0 cm from the 30 deg reference). The planner keeps a fixed centre
# (planner/muscles/rhythm.py); tests/test_muscles_rhythm.py checks our girdle against it.
glenohumeral_in_thorax_m:
  angles_deg: [0, 30, 60, 90, 120, 150]
  position_m: [[-0.01756, -0.00700, 0.17000], [-0.02730, 0.00008, 0.16965],
               [-0.03643, 0.00862, 0.16644], [-0.04488, 0.01838, 0.16018],
               [-0.05254, 0.02902, 0.15080], [-0.05929, 0.04012, 0.13840]]
