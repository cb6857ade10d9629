# Execution of post-grasp path T1 in MuJoCo (bases/execute.yaml).
base: bases/execute.yaml
name: execute_T1
description: "Trajectory 1: pure translation of 35 cm along y and 15 cm along z"

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.35, 0.15]   # world frame
