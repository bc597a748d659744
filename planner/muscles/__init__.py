"""Muscles of the arm as data and as CasADi functions (issue 14, parts 1, 2 and 4).

Layers, data flowing one way:
  catalogue  the data files -> frozen MuscleSet (source frames, SI units)
  frames     source frames -> planner link frames, scaled to a subject
  rhythm     the source's scapulohumeral rhythm: the girdle as CasADi functions of elevation
  curves     DeGroote et al. 2016 force-length / force-velocity / passive curves
  geometry   path lengths, lengthening speeds, moment arms from the symbolic skeleton
  force      rigid-tendon Hill force, joint torques R^T F + reserve
  activation De Groote 2016 activation dynamics (optional: activations are the inputs)
  loads      glenohumeral and elbow joint reaction forces, glenoid stability
  arm        one subject's muscles: the parameter vectors and the built functions
"""
