# exp2_T1.yaml with the Franka Emika Panda (bases/panda_exp2.yaml): the same path and
# cue settings as exp2_T1.yaml.
base: bases/panda_exp2.yaml
name: panda_exp2_T1
description: "Trajectory 1: pure translation of 35 cm along y and 15 cm along z"

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.35, 0.15]   # world frame
