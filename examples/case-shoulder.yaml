# Case 1 of the study: shoulder discomfort -> shoulder weights 5 (3D).
name: case-shoulder
body_mass_kg: 74.5
upper_arm_m: 0.31
forearm_m: 0.27
biacromial_m: 0.47
shoulder: pain      # none | pain | injury
elbow: none         # none | pain | injury
