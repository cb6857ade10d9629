# Execution of post-grasp path T2 in MuJoCo (bases/execute.yaml).
base: bases/execute.yaml
name: execute_T2
description: "Trajectory 2: 25 cm along y, 15 cm along z, 90 deg about y at the object centre"

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.25, 0.15]   # world frame
  rotation_axis: [0, 1, 0]   # world y, through the object centre
  rotation_deg: 90

# On T2 the intuitive grasp leaves q5's range (tovsim eval scenarios/exp2_T2.yaml says so), so
# this execution scenario uses a grasp tilted 27 deg about the object's y axis, which is feasible
# but passes close to the wrist singularity.
grasp: [0, 0, 0, 0.23344536385590547, 0, 0.9723699203976766, 0]
