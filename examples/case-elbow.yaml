# Case 2 of the study: past elbow injury -> elbow weight 5 (3D).
name: case-elbow
body_mass_kg: 62.7
upper_arm_m: 0.27
forearm_m: 0.22
biacromial_m: 0.35
shoulder: none
elbow: injury
