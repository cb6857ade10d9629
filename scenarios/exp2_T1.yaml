# Paper experiment 2, post-grasp path T1 (Ghalamzan et al., IROS 2017, section VI-B): the scene,
# people and cues of bases/exp2.yaml on this path.
base: bases/exp2.yaml
name: exp2_T1
description: "Trajectory 1: pure translation of 35 cm along y and 15 cm along z"

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.35, 0.15]   # world frame
