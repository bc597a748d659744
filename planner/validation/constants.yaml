# Cited constants the muscle-driven planner and its joint loads need (issue 14, parts 2,
# 4, 5 and 7). Same conventions as measurements.yaml: a number's key ends with its unit
# (_m, _kg, _s, _ratio, _pct, _count, _factor = dimensionless multiplier, _exponent =
# dimensionless power, _mm_per_kg, ...); every entry says where its numbers were read
# (`read_in`) and whether each is cited, derived (arithmetic given) or ASSUMED.
schema_version: 1
set_by: plan-lift validation data, written 2026-12-15

constants:

  # -------------------------------------------------------------------------------
  - id: barbell
    description: Standard barbell geometry for the bench press.
    status: cited (federation rules as reproduced by third parties) and derived
    values:
      bar_length_max_m: 2.2
      inner_collar_distance_min_m: 1.31
      inner_collar_distance_max_m: 1.32
      grip_diameter_min_m: 0.028
      grip_diameter_max_m: 0.029
      bar_with_collars_kg: 25
      collar_each_kg: 2.5
      bar_kg: 20
      grip_mark_spacing_m: 0.81
      bench_max_hand_spacing_m: 0.81
    derived: bar_kg = bar_with_collars_kg - 2 x collar_each_kg = 25 - 5 = 20 (IPF); the IWF men's bar is stated as 20 kg directly
    sources:
      - key: ipf_rules_reproduced
        citation: International Powerlifting Federation (IPF) Technical Rules, bars and discs (rulebook itself not read)
        read_in: >-
          Ukrainian-language reproduction of the IPF bar rules (ukrbukva.net, 'Hygienic
          requirements ... in powerlifting', page 5): total length not over 2.2 m; distance
          between the collars (sleeves) not over 1.32 m nor under 1.31 m; bar diameter
          28-29 mm; bar with collars 25 kg; two machine or tape marks 81 cm apart.
        gives: [bar_length_max_m, inner_collar_distance_min_m, inner_collar_distance_max_m, grip_diameter_min_m, grip_diameter_max_m, bar_with_collars_kg, grip_mark_spacing_m]
      - key: ipf_bench_rule_reproduced
        citation: IPF Technical Rules, bench press (as reproduced by national bodies)
        read_in: >-
          powerliftingsg.com 'Bench Press' and wcpowerlifting.org.za 'Bench Press Technical
          Rules': "The spacing of the hands shall not exceed 81 cm measured between the
          forefingers (both forefingers must be within the 81 cm marks ...)".
        gives: [bench_max_hand_spacing_m]
      - key: iwf_equipment
        citation: International Weightlifting Federation equipment rules (as summarised by NBC Olympics, 'Weightlifting 101 - equipment', and weightlifting.org.cy)
        read_in: "'For men's competition, the bar is 2.2 meters long and weighs 20 kilograms'; collars 'weighing 2.5 kg each' (nbcolympics.com); 'The men's bar weighs 20 kg' (weightlifting.org.cy)"
        gives: [bar_kg, collar_each_kg]
    notes: >-
      The IPF rulebook PDF was not read; the numbers agree across the independent
      reproductions above. Powerlifting bars are marked at 81 cm (the bench grip limit);
      a weightlifting bar's marks are elsewhere (a blog gives 910 mm; not used).

  # -------------------------------------------------------------------------------
  - id: chest_depth
    description: >-
      Default for the subject field chest_depth_m: the height of the bar's rest position
      on the chest above the glenohumeral (shoulder) joint centre of a supine lifter.
      Built from the ANSUR II anthropometric survey's chest depth (the trunk's
      front-to-back depth), which we measured from the public data, times an ASSUMED
      fraction for where the joint centre sits within that depth.
    status: ANSUR statistics measured by us from the public data; the fraction is ASSUMED
    values:
      male_chest_depth_mean_mm: 253.85
      male_chest_depth_sd_mm: 26.25
      male_subjects_count: 4082
      male_body_mass_mean_kg: 85.52
      male_body_mass_sd_kg: 14.22
      female_chest_depth_mean_mm: 247.40
      female_chest_depth_sd_mm: 27.34
      female_subjects_count: 1986
      female_body_mass_mean_kg: 67.76
      female_body_mass_sd_kg: 10.98
      male_slope_mm_per_kg: 1.5833
      male_intercept_mm: 118.44
      male_fit_rmse_mm: 13.49
      male_fit_r2_ratio: 0.7359
      female_slope_mm_per_kg: 1.9845
      female_intercept_mm: 112.93
      female_fit_rmse_mm: 16.49
      female_fit_r2_ratio: 0.6359
      gh_centre_depth_fraction_ratio: 0.5
      male_default_at_mean_m: 0.127
      female_default_at_mean_m: 0.124
    rule: >-
      chest_depth_m = gh_centre_depth_fraction_ratio x (slope_mm_per_kg x body_mass_kg +
      intercept_mm) / 1000, with the coefficients of the subject's sex. Body mass is the
      predictor because it explains far more of the variance than the alternatives we
      fitted on the same data: R2 0.736 (men) and 0.636 (women) for body mass, against
      0.048 / 0.053 for stature and 0.154 / 0.051 for biacromial breadth.
    derived: >-
      Least-squares fits of chestdepth (mm) on weightkg / 10 (kg; the public file stores
      weight in tenths of a kilogram: its median 84.6 kg matches the self-reported
      Weightlbs median, 83.9 kg) over every row of each file, computed on 2026-12-15 with
      numpy.linalg.lstsq. Defaults at the mean: 0.5 x 253.85 mm = 0.127 m (men), 0.5 x
      247.40 mm = 0.124 m (women).
    assumed: >-
      gh_centre_depth_fraction_ratio = 0.5 is ASSUMED (the joint centre half-way between
      back and chest surface): no source for the supine depth of the glenohumeral centre
      below the chest surface was found in this work. It is the least certain number
      here and should be replaced by a measured value (e.g. from imaging) when found.
      ANSUR's own definition of chest depth was not read (the illustrations PDF could
      not be opened here). A general anthropometry compendium (chest_depth_compendium
      below) defines chest (bust) depth to the front of the chest in men "or breast in
      women"; if ANSUR does the same, the women's value overstates the bar's rest height
      on the sternum.
    sources:
      - key: ansur2_report
        citation: "Gordon CC, Blackwell CL, Bradtmiller B, Parham JL, Barrientos P, Paquette SP, Corner BD, Carson JM, Venezia JC, Rockwell BM, Mucher M, Kristensen S. 2014. 2012 Anthropometric Survey of U.S. Army Personnel: Methods and Summary Statistics. Technical Report NATICK/TR-15/007, U.S. Army Natick Soldier Research, Development and Engineering Center."
        read_in: title page and author list (scribd copy of the report); its summary tables were not read
      - key: ansur2_public_data
        citation: ANSUR II public data files ANSUR_II_MALE_Public.csv and ANSUR_II_FEMALE_Public.csv
        read_in: >-
          GitHub copies: coleharlow12/ANSURDataAnalysis at commit
          c313806694ede58195024eb34dcafc8cefb26eb2 (both files; male sha256
          2c10580d721799cd7d341733e6aa736b34e29979e75dfbd7aeeb3a757e5e7f4f, female sha256
          ed7e800aa97a4d42f8286b988be2fe1883a2e789588169db959864b707d1757a) and
          Aflorez721/Adidas-Data-Challenge at 59dbdc2b99c84d565003b4b4f3a809edf7d27c4d,
          whose female file is byte-identical. Columns used: chestdepth, weightkg,
          Weightlbs, stature, biacromialbreadth. The files are not copied into plan-lift.
        gives: [every number above except gh_centre_depth_fraction_ratio]
      - key: chest_depth_compendium
        citation: "City University of Hong Kong online anthropometry tables (author not shown on the page read; URL path ~meachan), chapter 2, '20. Chest (bust) depth' (personal.cityu.edu.hk/meachan/online anthropometry/Chapter2/Ch2-20.htm); original survey sources of its rows not read"
        read_in: >-
          definition "Maximum horizontal distance from the vertical reference plane to the
          front of the chest in men or breast in women"; British men aged 19-65: 5th, 50th
          and 95th percentiles 215, 250 and 285 mm, SD 22 mm; British women: 210, 250 and
          295 mm. Used only as an independent check on the order of magnitude of the ANSUR
          means (men's median 250 mm vs ANSUR mean 253.85 mm); not used in the rule.
        gives: []

  # -------------------------------------------------------------------------------
  - id: glenoid_stability
    description: >-
      The ratio of shear (tangential) to compressive glenohumeral force at which the
      humeral head dislocates over the glenoid rim; plan-lift's instability_ratio is the
      joint's shear / compression divided by this limit (1 = at the limit).
    status: cited (maximum over directions); direction-specific values not found
    values:
      max_shear_over_compression_ratio: 0.60
      compressive_load_low_N: 50
      compressive_load_high_N: 100
      directions_tested_count: 8
      direction_spacing_deg: 45
      specimens_count: 10
      labrum_excision_reduction_pct: 20
    sources:
      - key: lippitt1993
        citation: "Lippitt et al. 1993 (author list not shown in the stored abstract; the brief names Lippitt & Matsen). Glenohumeral stability from concavity-compression: a quantitative analysis. Journal of Shoulder and Elbow Surgery 2(1):27-35. doi:10.1016/S1058-2746(09)80134-1"
        read_in: >-
          abstract (pubmed 22959294): ten
          fresh-frozen cadaver joints, labrum preserved; 50 N then 100 N compression
          perpendicular to the glenoid; tangential force increased until dislocation in
          eight directions 45 deg apart; "With the labrum intact the humeral head resisted
          tangential forces of up to 60% of the compressive load"; greatest superiorly and
          inferiorly; labrum resection reduced compression stabilisation "by approximately
          20%".
        gives: [max_shear_over_compression_ratio, compressive_load_low_N, compressive_load_high_N, directions_tested_count, direction_spacing_deg, specimens_count, labrum_excision_reduction_pct]
    not_found: >-
      The per-direction ratios (anterior, posterior, superior, inferior ...) of Lippitt et
      al. are in their table, which was not read; Dickerson et al. 2007's direction-wise
      limits were not found in any stored copy. Noteboom et al. 2024 used the RMR solver
      (Belli et al. 2023, PLoS ONE 18:e0295003), whose code (ComputationalBiomechanicsLab/
      rmr-solver, get_glenoid_status.m, read) builds the limit as a cone from the model's
      glenoid-centre, glenoid-edge and humeral-head-centre markers rather than from a
      tabulated ratio.
    assumed: >-
      Using 0.60 in every direction is ASSUMED and is the most permissive reading of
      Lippitt et al. ("up to"; superior and inferior were the strongest), so anterior and
      posterior instability is under-stated until the direction-wise values are found.

  # -------------------------------------------------------------------------------
  - id: effort_exponent
    description: The power p in the muscle-effort cost, sum over muscles of activation^p, integrated over the lift.
    status: choice (ASSUMED), with the sources that bear on it
    values:
      activation_effort_exponent: 2
    reasoning: >-
      p = 2 is OpenSim Moco's default (MocoControlGoal constructs its 'exponent' property
      as 2 and rejects values below 2), which is the tool the issue names as the field's
      reference; the 2001 J Biomech sensitivity study (raikova2001 below) found muscle-force magnitudes predicted by the
      sum of squared and the sum of cubed muscle stresses "similar", while the force
      patterns depended more on model parameters than on the criterion; p = 2 keeps the
      NLP's Hessian simpler. p = 3 (Crowninshield & Brand's endurance criterion) remains
      a one-line alternative and should be reported as a sensitivity run, not tuned.
    sources:
      - key: moco_control_goal
        citation: "OpenSim Moco, MocoControlGoal.cpp (opensim-core, commit 13363db0e314a2b5393995bf5167850d1b8c9043): constructProperty_exponent(2); 'Exponent must be 2 or greater.'"
        read_in: source file read via the code index
      - key: opensim_static_optimization
        citation: OpenSim documentation, 'How Static Optimization Works' (simtk-confluence.stanford.edu)
        read_in: "objective J = sum over muscles of (a_m)^p 'where ... p is a user defined constant'"
      - key: raikova2001
        citation: "Authors not shown in the stored abstract. 2001. Sensitivity of predicted muscle forces to parameters of the optimization-based human leg model revealed by analytical and numerical analyses. Journal of Biomechanics 34(10):1243-1255. doi:10.1016/s0021-9290(01)00097-5"
        read_in: abstract (pubmed 11522304)
      - key: crowninshield1981
        citation: "Crowninshield RD, Brand RA. 1981. A physiologically based criterion of muscle force prediction in locomotion. Journal of Biomechanics 14:793-801 (volume, pages and year as listed in the reference list of 'A mathematical musculoskeletal shoulder model for proactive ergonomic analysis', 2007, pages 389-400, doi:10.1080/10255840701592727 - Dickerson et al. as the brief names it; the author names were not shown on the page read, informahealthcare.com)."
        read_in: >-
          first page (scribd copy): the criterion uses 'the inversely-nonlinear relationship
          of muscle contraction force and the possible contraction duration (i.e.,
          endurance)'; the exponent itself was not on the part read

  # -------------------------------------------------------------------------------
  - id: activation_dynamics
    description: First-order activation dynamics (De Groote et al. 2016) for activation as a state driven by excitation.
    status: cited (through SymPy's implementation, which quotes the publication)
    values:
      activation_time_constant_s: 0.015
      deactivation_time_constant_s: 0.060
      tanh_smoothing_factor: 10
    equation: >-
      da/dt = ((1/2 + a0) / (tau_a (1/2 + 3a/2)) + (1/2 + 3a/2)(1/2 - a0) / tau_d) (e - a),
      a0 = tanh(b (e - a)) / 2
    sources:
      - key: degroote2016
        citation: "De Groote F, Kinney AL, Rao AV, Fregly BJ. 2016. Evaluation of direct collocation optimal control problem formulations for solving the muscle redundancy problem. Annals of Biomedical Engineering 44(10):2922-2936. doi:10.1007/s10439-016-1591-9"
        read_in: abstract (link.springer.com); the constants were read in SymPy's sympy/physics/biomechanics/activation.py (FirstOrderActivationDeGroote2016, commit 2adbb9cb66cdcfb87d0b66536f1418c2d15b8ca2), whose with_defaults docstring says it uses "the three constant values specified in the original publication" tau_a = 0.015, tau_d = 0.060, b = 10
        gives: [activation_time_constant_s, deactivation_time_constant_s, tanh_smoothing_factor]
    not_found: >-
      Winters 1995 ('An improved muscle-reflex actuator for use in large-scale
      neuro-musculoskeletal models', abstract read on discovery.researcher.life) gives no
      time constants in its abstract; its values were not found.

  # -------------------------------------------------------------------------------
  - id: hand_bar_friction
    description: >-
      Static friction between the palm and a metal bar: the hand's force along the bar
      (a squeeze or a pull-apart) can be at most this coefficient times the force pressing
      the hand onto the bar (a friction cone, planner/problems/grip_friction.py; issue 14
      part 7).
    status: cited (mean over five rail materials, knurled steel among them); how it is applied is ASSUMED
    values:
      static_friction_dry_ratio: 1.72
      static_friction_dry_sd_ratio: 0.16
      static_friction_wet_ratio: 1.42
      static_friction_wet_sd_ratio: 0.16
      static_friction_soapy_ratio: 0.46
      static_friction_soapy_sd_ratio: 0.04
      subjects_count: 30
      materials_count: 5
    sources:
      - key: omeara2002
        citation: "O'Meara DM, Smith RM. 2002. Functional handgrip test to determine the coefficient of static friction at the hand/handle interface. Ergonomics 45(10):717-731. doi:10.1080/00140130210159247"
        read_in: >-
          abstract (peeref.com/works/72779725): a functional handgrip on a grabrail with the
          normal grip force determined indirectly; five materials (stainless steel,
          powder-coated steel, chrome, textured aluminium and knurled steel); 30 subjects
          (15 female, 15 male); "Knurled steel produced a significantly larger mean
          coefficient of static friction than chrome, powder-coated steel and stainless
          steel"; soapy hands 0.46 +- 0.04, dry 1.72 +- 0.16, wet 1.42 +- 0.16 (means over
          the materials). The per-material means (knurled steel's own) are in the paper's
          tables, which were not read.
        gives: [static_friction_dry_ratio, static_friction_dry_sd_ratio, static_friction_wet_ratio, static_friction_wet_sd_ratio, static_friction_soapy_ratio, static_friction_soapy_sd_ratio, subjects_count, materials_count]
      - key: omeara2001
        citation: "O'Meara DM, Smith RM. 2001. Static friction properties between human palmar skin and five grabrail materials. Ergonomics 44(11):973-988. doi:10.1080/00140130110074882"
        read_in: >-
          abstract (homemods.info research library; scilit.com): palm slipped over
          chrome, stainless steel, powder-coated steel, textured aluminium and knurled
          steel rails with three-dimensional forces measured; no significant difference
          between dry and wet hands; soapy hands significantly lower. Its numbers were not
          read; cited for the dry/wet finding only.
        gives: []
      - key: buchholz1988
        citation: "Buchholz B, Frederick LJ, Armstrong TJ. 1988. An investigation of human palmar skin friction and the effects of materials, pinch force and moisture. Ergonomics 31(3):317-325. doi:10.1080/00140138808966676"
        read_in: >-
          table on websites.umich.edu/~tja/frictionDataMethods.html (two-finger pinch):
          aluminium 0.38 +- 0.13 (dry and moist combined), sandpaper #320 0.61 +- 0.10.
          Not used in the rule (a pulp pinch on smooth metal, not a palm grip on a knurled
          bar); it is the lower end a sweaty, smooth bar would approach.
        gives: []
    assumed: >-
      Which number and how (ASSUMED, chosen before any plan with it was solved): the dry
      mean 1.72 (lifters dry their hands with chalk; knurled steel was above the mean, so
      the mean is on the safe side). O'Meara & Smith's coefficient is friction over the
      grip's normal force; plan-lift applies it to the force the bar presses on the hand
      across the bar, sqrt(F_x^2 + F_z^2) (torso axes), and leaves out the extra normal
      force of the fingers squeezing the bar (its size is not in the model). That makes
      the cone a lower bound on what a real grip holds: |F_along| <= 1.72 |F_across|.
      Study mode (the study's inertia) leaves the hands' along-bar force unbounded, as
      the study's formulation has no two-arm model.

  # -------------------------------------------------------------------------------
  - id: shoulder_extension_rom
    description: >-
      How far the shoulder can extend (the upper arm behind the trunk's frontal plane),
      the anatomical floor of the chest start's shoulder pitch in product mode (the bar
      on the chest, issue 14 part 7): the study's -22.5 deg start pitch is its own
      choice, not a limit, and it kept wide grips off the chest.
    status: cited (normative values as tabulated by Norkin & White); the mapping to plan-lift's pitch is derived; the choice of the AAOS value is ours
    values:
      extension_aaos_deg: 60
      extension_boone_azen_males_deg: 62
      extension_walker_older_deg: 44
      extension_macedo_magee_females_deg: 70
      extension_ama_min_deg: 50
      pitch_low_deg: -60
    sources:
      - key: norkin_white_table_a1
        citation: "Norkin CC, White DJ. Measurement of Joint Motion: A Guide to Goniometry, 5th ed. F.A. Davis, 2016. Appendix A, Table A.1 'Shoulder, Elbow, Forearm, and Wrist Motion: Mean Values in Degrees' (universal goniometer)"
        read_in: >-
          The table as shown by fadavispt.mhmedical.com (downloadCitation, sectionid
          158980269): row 'Shoulder Complex, Extension': Watanabe et al. (0-2 yr) 78-89,
          Boone and Azen (1-54 yr, n = 109 males) 62, Green and Wolf -, Walker et al.
          (65-85 yr, n = 60) 44, Macedo and Magee (18-59 yr, n = 90 females) 70, AAOS 60,
          AMA >= 50. The same table gives the AAOS rotation limits plan-lift already uses
          (medial 70, lateral 90; urdf/generator.py RANGE_OF_MOTION_RAD). The book's text
          on how each was measured was not read here; its summary guide (same site,
          sectionid 158980282) measures glenohumeral and shoulder-complex extension prone,
          arm by the side, not abducted.
        gives: [extension_aaos_deg, extension_boone_azen_males_deg, extension_walker_older_deg, extension_macedo_magee_females_deg, extension_ama_min_deg]
    derived: >-
      pitch_low_deg = -extension_aaos_deg. Mapping (urdf/generator.py frames: x along the
      body to the feet, z out of the chest; R = Ry(-pitch) Rz(-yaw)): the upper arm points
      along (cos p cos y, -sin y, sin p cos y). At yaw 0 (arm by the side) the pitch is
      the sagittal flexion angle, so pitch -60 deg is the measured 60 deg of extension,
      the pose the normative values were measured in. At a yaw y > 0 the same pitch puts
      the upper arm asin(sin 60 deg x cos y) behind the frontal plane (49 deg at 30 deg
      yaw, 17 deg at 70, 0 at 90) and turns it about its long axis instead (at 90 deg yaw
      the pitch is pure long-axis rotation: -60 deg = 60 deg internal rotation, inside the
      AAOS 70 deg). Model C's own shoulder-rotation joint adds to that rotation; its own
      bound is the AAOS 70 deg, not combined with this one.
    assumed: >-
      ASSUMED: that one bound on the pitch chart stands for the shoulder's extension limit
      in every abduction. Horizontal abduction (the upper arm behind the frontal plane
      with the arm abducted) is not bounded separately: at the yaws where it matters (the
      wide grips, yaw >= 45 deg) this pitch bound keeps it under 38 deg, inside the
      30-45 deg transverse abduction that exrx.net attributes to ACSM (not read at its
      source, so not used as a number). The AAOS value (60) is taken over the
      population means (44-70): it is the commonly used normal value and the same table's
      source as the rotation limits; a stiffer lifter's range is smaller and is not a
      subject field yet. Shoulder-complex values include scapular motion, which a lifter
      lying on the bench partly loses.
