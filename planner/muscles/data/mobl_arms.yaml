# Muscles that move and stabilise the arm in a press, from MoBL-ARMS 4.1.
#
# SOURCE (every number below unless a line says otherwise):
#   MoBL-ARMS Upper Extremity Model, OpenSim 4.1 version (model file MOBL_ARMS_41.osim,
#   <credits> Saul, Murray, Goehler, Daly, Vidt, Crouch), described in
#   K.R. Saul, X. Hu, C.M. Goehler, M.E. Vidt, M. Daly, A. Velisar, W.M. Murray (2015),
#   "Benchmarking of dynamic simulation predictions in two software platforms using an
#   upper limb musculoskeletal model", Comput. Methods Biomech. Biomed. Eng. 18(13):1445-1458,
#   which is built on K.R.S. Holzbaur, W.M. Murray, S.L. Delp (2005), "A model of the upper
#   extremity for simulating musculoskeletal surgery and analyzing neuromuscular control",
#   Ann. Biomed. Eng. 33(6):829-840.
#   Copy read: github.com/pyomeca/biobuddy, examples/models/MOBL_ARMS_41.osim, commit
#   bb86d67a4f5e25709162a4a87dd6332956ce4d65 (2025-09-28).
#   Licence: see README.md beside this file (the .osim carries no licence statement).
#
# WHAT WAS CARRIED OVER, verbatim from the .osim (SI units, the source's body frames):
#   per muscle <max_isometric_force>, <optimal_fiber_length>, <tendon_slack_length>,
#   <pennation_angle_at_optimal>, <max_contraction_velocity>, and the <location> of each
#   fixed <PathPoint> in its <socket_parent_frame> body, in the source's path order;
#   under `girdle`, the joint offsets (<translation> of the joints' parent offset frames),
#   the rotation axes (<axis>), the girdle's coordinate couplers (SimmSpline points) and
#   the <default_value> of the coordinates named there.
# WHAT WAS LEFT OUT (listed per muscle): ConditionalPathPoints and MovingPathPoints (they
#   switch on/off or move with a coordinate, which would make lengths non-smooth or need
#   the source's coordinates) and every wrapping surface (PathWrap). The source's fixed
#   via points stay; no via point was invented. planner/muscles/README.md says what this
#   does to the moment arms (measured in tests/test_muscles_geometry.py and, against the
#   source model's own moment arms, tests/test_muscles_source.py).
#
# BODIES: thorax, clavicle, scapula (our torso; the girdle turns with elevation, `girdle`),
#   humerus (our upper_arm link), ulna and radius (our forearm link, pronation fixed).
# Frames: OpenSim's, x anterior, y superior, z to the right; planner/muscles/frames.py
#   maps them to the planner's torso frame, in one place.

source:
  model: MoBL-ARMS 4.1 (MOBL_ARMS_41.osim)
  papers:
    - Saul et al. 2015, Comput Methods Biomech Biomed Eng 18:1445-1458
    - Holzbaur, Murray & Delp 2005, Ann Biomed Eng 33:829-840
  file: pyomeca/biobuddy@bb86d67a4f5e25709162a4a87dd6332956ce4d65:examples/models/MOBL_ARMS_41.osim

# The shoulder girdle and the arm's joint centres. The clavicle and scapula move with the
# thoracohumeral elevation by the source's scapulohumeral rhythm (planner/muscles/rhythm.py):
# its <CoordinateCouplerConstraint>s sternoclavicular_r2_con, sternoclavicular_r3_con,
# acromioclavicular_r1_con, _r2_con and _r3_con (independent coordinate shoulder_elv,
# scale_factor 1), each a two-point <SimmSpline> through (0, 0), so linear: the `*_rhythm`
# entries carry each spline's <x> and <y> verbatim (rad), in the joint's rotation order.
# Four of the five splines end at 150 deg (2.61799 rad); sternoclavicular_r3's ends at
# 180 deg (3.14159). (unrotscap_* and unrothum_* are coupled to the negatives of the same
# splines: they undo the clavicle's and scapula's rotations, so the scapula turns from the
# thorax's orientation and the humerus's orientation is the shoulder coordinates' alone.)
# The pose the source's own <default_value>s hold (the rhythm at its default
# shoulder_elv = 0.523598785852187 rad, 30 deg) is the reference pose: source sizes and the
# glenoid frame are taken there.
girdle:
  # sternoclavicular joint: clavicle frame origin in the thorax frame
  sternoclavicular_in_thorax_m: [0.006325, 0.00693, 0.025465]
  # body-fixed rotation sequence (rotation1, rotation2, rotation3 of the CustomJoint)
  sternoclavicular_axes: [[0.0153, 0.9892987, -0.14509996], [-0.99447254, 0.0, -0.10499695], [-0.10387335, 0.14590438, 0.98383039]]
  # rotation1 <- sternoclavicular_r2, rotation2 <- sternoclavicular_r3 (rotation3 is Constant 0)
  sternoclavicular_rhythm:
    - {coordinate: sternoclavicular_r2, x: [0.0, 2.61799], y: [0.0, -0.633555]}
    - {coordinate: sternoclavicular_r3, x: [0.0, 3.14159], y: [0.0, 0.322013]}
  # unrotscap (undoes the clavicle's rotation) then acromioclavicular: scapula origin in the clavicle frame
  acromioclavicular_in_clavicle_m: [-0.01433, 0.02007, 0.135535]
  acromioclavicular_axes: [[0.15709493, 0.94726859, -0.27929088], [-0.75408404, 0.29759402, 0.58548703], [0.63769985, 0.11859997, 0.76109982]]
  # rotation1 <- acromioclavicular_r2, rotation2 <- _r3, rotation3 <- _r1
  acromioclavicular_rhythm:
    - {coordinate: acromioclavicular_r2, x: [0.0, 2.61799], y: [0.0, -0.128282]}
    - {coordinate: acromioclavicular_r3, x: [0.0, 2.61799], y: [0.0, 1.03673]}
    - {coordinate: acromioclavicular_r1, x: [0.0, 2.61799], y: [0.0, 0.466003]}
  # shoulder_elv's <default_value> (rad): the reference pose
  reference_elevation_rad: 0.523598785852187
  # the humerus's long axis: shoulder0's rotation1 <axis> (elv_angle; shoulder2's
  # shoulder_rot has the same), in the thorax's orientation at the zero pose
  humerus_long_axis: [0.0048, 0.99908918, 0.04240001]
  # glenohumeral joint centre (origin of the humerus frame) in the scapula frame
  glenohumeral_in_scapula_m: [-0.00955, -0.034, 0.009]
  # elbow joint centre (ulna frame origin) in the humerus frame; elbow flexion axis
  elbow_in_humerus_m: [0.0061, -0.2904, -0.0123]
  elbow_axis: [0.04940001, 0.03660001, 0.99810825]
  # radioulnar joint (radius frame origin) in the ulna frame; pronation-supination axis
  radius_in_ulna_m: [0.0004, -0.011503, 0.019999]
  pronation_axis: [-0.01716099, 0.99266564, -0.11966796]
  # ASSUMED: pronation held at the source's default_value (-2e-08 rad, i.e. 0: the source's
  # neutral forearm); a bench grip is pronated, which shortens the biceps' elbow moment arm.
  pronation_rad: 0.0
  # radiocarpal (wrist) joint centre in the radius frame: the forearm's far end
  wrist_in_radius_m: [0.018, -0.242, 0.025]
  # mass of the source's humerus body (kg): sets the source's body mass for force scaling
  humerus_mass_kg: 1.99757

muscles:
  DELT1:
    name: deltoid, anterior (clavicular) part
    max_isometric_force_N: 1218.9
    optimal_fiber_length_m: 0.0976
    tendon_slack_length_m: 0.093
    pennation_angle_rad: 0.38397244
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.00896, -0.11883, 0.00585], source: DELT1-P1}
      - {body: humerus, point_m: [0.01623, -0.11033, 0.00412], source: DELT1-P2}
      - {body: scapula, point_m: [0.04347, -0.03202, 0.00499], source: DELT1-P3}
      - {body: clavicle, point_m: [-0.014, 0.01106, 0.08021], source: DELT1-P4}
    omitted_wrapping: [delt2hum, DELT1hh]
  DELT2:
    name: deltoid, middle (acromial) part
    max_isometric_force_N: 1103.5
    optimal_fiber_length_m: 0.1078
    tendon_slack_length_m: 0.1095
    pennation_angle_rad: 0.26179939
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.00461, -0.13611, 0.0056], source: DELT2-P1}
      - {body: scapula, point_m: [5e-05, 0.00294, 0.02233], source: DELT2-P3}
      - {body: scapula, point_m: [-0.01078, -0.00034, 0.0062], source: DELT2-P4}
    omitted_points: [MovingPathPoint on humerus]
    omitted_wrapping: [Deltoid2, delt2hum, DELT_TMAJ_LAT_PEC_CORBhh]
  DELT3:
    name: deltoid, posterior (spinal) part
    max_isometric_force_N: 201.6
    optimal_fiber_length_m: 0.1367
    tendon_slack_length_m: 0.038
    pennation_angle_rad: 0.31415927
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: scapula, point_m: [-0.05573, 0.00122, -0.02512], source: DELT3-P1}
      - {body: scapula, point_m: [-0.07247, -0.03285, 0.01233], source: DELT3-P2}
      - {body: humerus, point_m: [0.00206, -0.07602, 0.01045], source: DELT3-P3}
    omitted_wrapping: [Delt3, delt3hum, DELT_TMAJ_LAT_PEC_CORBhh]
  SUPSP:
    name: supraspinatus
    max_isometric_force_N: 499.2
    optimal_fiber_length_m: 0.0682
    tendon_slack_length_m: 0.0395
    pennation_angle_rad: 0.12217305
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.00256, 0.01063, 0.02593], source: SUPSP-P1}
      - {body: scapula, point_m: [-0.01918, 0.00127, -0.01271], source: SUPSP-P2}
      - {body: scapula, point_m: [-0.044, -0.01512, -0.05855], source: SUPSP-P3}
    omitted_wrapping: [SUPSP]
  INFSP:
    name: infraspinatus
    max_isometric_force_N: 1075.8
    optimal_fiber_length_m: 0.0755
    tendon_slack_length_m: 0.0308
    pennation_angle_rad: 0.3316126
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [-0.00887, 0.00484, 0.02448], source: INFSP-P1}
      - {body: scapula, point_m: [-0.07382, -0.05476, -0.04781], source: INFSP-P2}
    omitted_wrapping: [INFSP, infsp_new]
  SUBSC:
    name: subscapularis
    max_isometric_force_N: 1306.9
    optimal_fiber_length_m: 0.0873
    tendon_slack_length_m: 0.033
    pennation_angle_rad: 0.34906585
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.01403, 0.0084, -0.01331], source: SUBSC-P1}
      - {body: scapula, point_m: [-0.01831, -0.05223, -0.02457], source: SUBSC-P2}
      - {body: scapula, point_m: [-0.07246, -0.03943, -0.06475], source: SUBSC-P3}
    omitted_wrapping: [SUBSCAP]
  TMIN:
    name: teres minor
    max_isometric_force_N: 269.5
    optimal_fiber_length_m: 0.0741
    tendon_slack_length_m: 0.0713
    pennation_angle_rad: 0.41887902
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [-0.00127, -0.01259, 0.022], source: TMIN-P1}
      - {body: scapula, point_m: [-0.09473, -0.07991, -0.04737], source: TMIN-P2}
      - {body: scapula, point_m: [-0.09643, -0.08121, -0.05298], source: TMIN-P3}
    omitted_wrapping: [TMIN, INFSP_and_TMIN_hum_head, TMINhum]
  TMAJ:
    name: teres major
    max_isometric_force_N: 144.0
    optimal_fiber_length_m: 0.1624
    tendon_slack_length_m: 0.02
    pennation_angle_rad: 0.27925268
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.00998, -0.05419, -0.00568], source: TMAJ-P1}
      - {body: scapula, point_m: [-0.10264, -0.10319, -0.05829], source: TMAJ-P2}
      - {body: scapula, point_m: [-0.10489, -0.10895, -0.07117], source: TMAJ-P3}
    omitted_points: [ConditionalPathPoint on humerus, ConditionalPathPoint on humerus]
    omitted_wrapping: [TMAJ_LAThum, LAT_TMAJhh, LAT_TMAJ2hh]
  PECM1:
    name: pectoralis major, clavicular part
    max_isometric_force_N: 444.3
    optimal_fiber_length_m: 0.1442
    tendon_slack_length_m: 0.0028
    pennation_angle_rad: 0.29670597
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.01169, -0.04191, 0.0078], source: PECM1-P1}
      - {body: clavicle, point_m: [0.00321, -0.00013, 0.05113], source: PECM1-P2}
    omitted_points: [MovingPathPoint on humerus, MovingPathPoint on thorax]
    omitted_wrapping: [Thorax, PEC12hum, PEC1hh]
  PECM2:
    name: pectoralis major, sternal part
    max_isometric_force_N: 658.3
    optimal_fiber_length_m: 0.1385
    tendon_slack_length_m: 0.089
    pennation_angle_rad: 0.4537856
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.01274, -0.04289, 0.00785], source: PECM2-P1}
      - {body: thorax, point_m: [0.03091, -0.03922, 0.09705], source: PECM2-P4}
      - {body: thorax, point_m: [0.02769, -0.04498, 0.02271], source: PECM2-P5}
    omitted_points: [MovingPathPoint on humerus, MovingPathPoint on thorax]
    omitted_wrapping: [Thorax, PEC12hum, TMAJ_LAT_PEC_CORBhh, PEC23hh]
  PECM3:
    name: pectoralis major, costal (lower sternal) part
    max_isometric_force_N: 498.1
    optimal_fiber_length_m: 0.1385
    tendon_slack_length_m: 0.132
    pennation_angle_rad: 0.43633231
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.01269, -0.04375, 0.0075], source: PECM3-P1}
      - {body: thorax, point_m: [0.0525, -0.08417, 0.08935], source: PECM3-P4}
      - {body: thorax, point_m: [0.05724, -0.11654, 0.03787], source: PECM3-P5}
    omitted_points: [MovingPathPoint on humerus, MovingPathPoint on thorax]
    omitted_wrapping: [Thorax, PEC3hum, PEC23hh]
  LAT1:
    name: latissimus dorsi, thoracic part
    max_isometric_force_N: 290.5
    optimal_fiber_length_m: 0.254
    tendon_slack_length_m: 0.12
    pennation_angle_rad: 0.43633231
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.0105, -0.03415, -0.00653], source: LAT1-P1}
      - {body: thorax, point_m: [-0.11828, -0.10118, 0.03316], source: LAT1-P4}
      - {body: thorax, point_m: [-0.09578, -0.11724, 0.00882], source: LAT1-P5}
    omitted_points: [ConditionalPathPoint on humerus, ConditionalPathPoint on humerus, MovingPathPoint on scapula, MovingPathPoint on scapula]
    omitted_wrapping: [TMAJ_LAThum, LAT_TMAJhh, LAT_TMAJ2hh]
  LAT2:
    name: latissimus dorsi, lumbar part
    max_isometric_force_N: 317.5
    optimal_fiber_length_m: 0.2324
    tendon_slack_length_m: 0.1765
    pennation_angle_rad: 0.33161256
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.00968, -0.04071, -0.00611], source: LAT2-P1}
      - {body: thorax, point_m: [-0.10992, -0.16908, 0.02878], source: LAT2-P4}
      - {body: thorax, point_m: [-0.07186, -0.18818, 0.00815], source: LAT2-P5}
    omitted_points: [ConditionalPathPoint on humerus, ConditionalPathPoint on humerus, MovingPathPoint on scapula, MovingPathPoint on scapula]
    omitted_wrapping: [TMAJ_LAThum, LAT_TMAJhh, LAT_TMAJ2hh]
  LAT3:
    name: latissimus dorsi, iliac part
    max_isometric_force_N: 189.0
    optimal_fiber_length_m: 0.2789
    tendon_slack_length_m: 0.1403
    pennation_angle_rad: 0.36651914
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.01208, -0.03922, -0.00416], source: LAT3-P1}
      - {body: thorax, point_m: [-0.11157, -0.19387, 0.05532], source: LAT3-P4}
      - {body: thorax, point_m: [-0.07117, -0.24858, 0.00907], source: LAT3-P5}
    omitted_points: [ConditionalPathPoint on humerus, ConditionalPathPoint on humerus, MovingPathPoint on scapula, MovingPathPoint on scapula]
    omitted_wrapping: [TMAJ_LAThum, LAT_TMAJhh, LAT_TMAJ2hh]
  CORB:
    name: coracobrachialis
    max_isometric_force_N: 208.2
    optimal_fiber_length_m: 0.0932
    tendon_slack_length_m: 0.097
    pennation_angle_rad: 0.4712389
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: scapula, point_m: [0.0125, -0.04127, -0.02652], source: CORB-P1}
      - {body: scapula, point_m: [0.00483, -0.06958, -0.01563], source: CORB-P2}
      - {body: humerus, point_m: [0.00743, -0.15048, -0.00782], source: CORB-P3}
    omitted_wrapping: [CORBhum, TMAJ_LAT_PEC_CORBhh]
  TRIlong:
    name: triceps brachii, long head
    max_isometric_force_N: 771.8
    optimal_fiber_length_m: 0.134
    tendon_slack_length_m: 0.143
    pennation_angle_rad: 0.20943951
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: scapula, point_m: [-0.04565, -0.04073, -0.01377], source: TRIlong-P1}
      - {body: humerus, point_m: [-0.02714, -0.11441, -0.00664], source: TRIlong-P2}
      - {body: humerus, point_m: [-0.03184, -0.22637, -0.01217], source: TRIlong-P3}
      - {body: humerus, point_m: [-0.01743, -0.26757, -0.01208], source: TRIlong-P4}
      - {body: ulna, point_m: [-0.0219, 0.01046, -0.00078], source: TRIlong-P5}
    omitted_wrapping: [TRI, TRIlonghh, TRIlongglen]
  TRIlat:
    name: triceps brachii, lateral head
    max_isometric_force_N: 717.5
    optimal_fiber_length_m: 0.1138
    tendon_slack_length_m: 0.098
    pennation_angle_rad: 0.15707963
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [-0.00599, -0.12646, 0.00428], source: TRIlat-P1}
      - {body: humerus, point_m: [-0.02344, -0.14528, 0.00928], source: TRIlat-P2}
      - {body: humerus, point_m: [-0.03184, -0.22637, -0.01217], source: TRIlat-P3}
      - {body: humerus, point_m: [-0.01743, -0.26757, -0.01208], source: TRIlat-P4}
      - {body: ulna, point_m: [-0.0219, 0.01046, -0.00078], source: TRIlat-P5}
    omitted_wrapping: [TRI]
  TRImed:
    name: triceps brachii, medial head
    max_isometric_force_N: 717.5
    optimal_fiber_length_m: 0.1138
    tendon_slack_length_m: 0.0908
    pennation_angle_rad: 0.15707963
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [-0.00838, -0.13695, -0.00906], source: TRImed-P1}
      - {body: humerus, point_m: [-0.02601, -0.15139, -0.0108], source: TRImed-P2}
      - {body: humerus, point_m: [-0.03184, -0.22637, -0.01217], source: TRImed-P3}
      - {body: humerus, point_m: [-0.01743, -0.26757, -0.01208], source: TRImed-P4}
      - {body: ulna, point_m: [-0.0219, 0.01046, -0.00078], source: TRImed-P5}
    omitted_wrapping: [TRI]
  BIClong:
    name: biceps brachii, long head
    max_isometric_force_N: 525.1
    optimal_fiber_length_m: 0.1157
    tendon_slack_length_m: 0.2723
    pennation_angle_rad: 0.0
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: scapula, point_m: [-0.03123, -0.02353, -0.01305], source: BIClong-P1}
      - {body: scapula, point_m: [-0.02094, -0.01309, -0.00461], source: BIClong-P2}
      - {body: humerus, point_m: [0.02131, 0.01793, 0.01028], source: BIClong-P3}
      - {body: humerus, point_m: [0.02378, -0.00511, 0.01201], source: BIClong-P4}
      - {body: humerus, point_m: [0.01345, -0.02827, 0.00136], source: BIClong-P5}
      - {body: humerus, point_m: [0.01068, -0.07736, -0.00165], source: BIClong-P6}
      - {body: humerus, point_m: [0.01703, -0.12125, 0.00024], source: BIClong-P7}
      - {body: humerus, point_m: [0.0228, -0.1754, -0.0063], source: BIClong-P8}
      - {body: radius, point_m: [-0.002, -0.0375, -0.002], source: BIClong-P11}
    omitted_points: [MovingPathPoint on radius]
    omitted_wrapping: [Elbow_BIC_BRD, BIClong]
  BICshort:
    name: biceps brachii, short head
    max_isometric_force_N: 316.8
    optimal_fiber_length_m: 0.1321
    tendon_slack_length_m: 0.1923
    pennation_angle_rad: 0.0
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: scapula, point_m: [0.01268, -0.03931, -0.02625], source: BICshort-P1}
      - {body: scapula, point_m: [0.00093, -0.06704, -0.01593], source: BICshort-P2}
      - {body: humerus, point_m: [0.01117, -0.07576, -0.01101], source: BICshort-P3}
      - {body: humerus, point_m: [0.01703, -0.12125, -0.01079], source: BICshort-P4}
      - {body: humerus, point_m: [0.0228, -0.1754, -0.0063], source: BICshort-P5}
      - {body: radius, point_m: [-0.002, -0.0375, -0.002], source: BICshort-P8}
    omitted_points: [MovingPathPoint on radius]
    omitted_wrapping: [Elbow_BIC_BRD]
  BRA:
    name: brachialis
    max_isometric_force_N: 1177.37
    optimal_fiber_length_m: 0.0858
    tendon_slack_length_m: 0.0535
    pennation_angle_rad: 0.0
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [0.0068, -0.1739, -0.0036], source: BRA-P1}
      - {body: ulna, point_m: [-0.0032, -0.0239, 0.0009], source: BRA-P4}
    omitted_points: [ConditionalPathPoint on humerus, ConditionalPathPoint on ulna]
  BRD:
    name: brachioradialis
    max_isometric_force_N: 276.0
    optimal_fiber_length_m: 0.1726
    tendon_slack_length_m: 0.133
    pennation_angle_rad: 0.0
    max_contraction_velocity_lopt_per_s: 10.0
    path:
      - {body: humerus, point_m: [-0.0098, -0.19963, 0.00223], source: BRD-P1}
      - {body: radius, point_m: [0.03577, -0.12742, 0.02315], source: BRD-P2}
      - {body: radius, point_m: [0.0419, -0.221, 0.0224], source: BRD-P3}
    omitted_wrapping: [Elbow_BIC_BRD]
