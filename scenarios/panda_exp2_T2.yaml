# exp2_T2.yaml with the Franka Emika Panda (bases/panda_exp2.yaml): the same path and
# cue settings as exp2_T2.yaml.
base: bases/panda_exp2.yaml
name: panda_exp2_T2
description: "Trajectory 2: 25 cm along y, 15 cm along z, -90 deg about y at the object centre"

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.25, 0.15]   # world frame
  rotation_axis: [0, 1, 0]   # world y, through the object centre
  # The paper gives no sign; the sweep's criterion picks -90 with the placement (exp2_handpicked_T2.yaml
  # keeps +90).
  rotation_deg: -90

haptic:
  cue_tov:
    # 50 samples: T2's wrist motion is sharp; 20 samples would put dH/dx 15-30 % off.
    samples: 50
    # Where a grasp's path crosses a joint limit, hard limits give no cue at all. Soft limits plus a
    # penalty within 10 deg of each limit give a cue that steers the grasp back into range (beyond
    # the paper; needed at the hand-picked scene, where T2's intuitive grasp ends near q5's limit).
    joint_limits: soft
    joint_limit_margin_deg: 10
    joint_limit_weight: 10
