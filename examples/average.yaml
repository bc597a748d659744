# The study's average subject (its default anthropometry).
name: average
body_mass_kg: 67.8
upper_arm_m: 0.3012
forearm_m: 0.2342
biacromial_m: 0.35306
hand_m: 0.0586
shoulder: none
elbow: none
