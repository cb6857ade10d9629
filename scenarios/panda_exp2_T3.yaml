# exp2_T3.yaml with the Franka Emika Panda (bases/panda_exp2.yaml): the same path and
# cue settings as exp2_T3.yaml.
base: bases/panda_exp2.yaml
name: panda_exp2_T3
description: "Trajectory 3: 5 cm along x, 25 cm along y, 15 cm along z, 90 deg about z at the object centre"

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.05, 0.25, 0.15]   # world frame
  rotation_axis: [0, 0, 1]   # world z, through the object centre
  rotation_deg: 90
