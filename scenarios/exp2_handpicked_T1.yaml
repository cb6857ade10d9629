# Paper experiment 2, post-grasp path T1, at the hand-picked scene (bases/exp2_handpicked.yaml).
base: bases/exp2_handpicked.yaml
name: exp2_handpicked_T1
description: "Trajectory 1: pure translation of 35 cm along y and 15 cm along z"

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.35, 0.15]   # world frame
