# Paper experiment 2, post-grasp path T2, at the hand-picked scene (bases/exp2_handpicked.yaml),
# with a finer cue for T2's sharp wrist motion (as exp2_T2.yaml).
base: bases/exp2_handpicked.yaml
name: exp2_handpicked_T2
description: "Trajectory 2: 25 cm along y, 15 cm along z, 90 deg about y at the object centre"

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.25, 0.15]   # world frame
  rotation_axis: [0, 1, 0]   # world y, through the object centre
  rotation_deg: 90

haptic:
  cue_tov:
    # 50 samples: T2's wrist motion is sharp; 20 samples would put dH/dx 15-30 % off.
    samples: 50
    # On T2 the intuitive grasp ends within a few degrees of q5's limit, and small deviations
    # cross it: with hard limits there is no cue there at all. Soft limits plus a penalty within
    # 10 deg of each limit give a cue that steers the grasp back into range (beyond the paper).
    joint_limits: soft
    joint_limit_margin_deg: 10
    joint_limit_weight: 10
