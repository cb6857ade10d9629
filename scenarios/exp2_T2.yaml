# Paper experiment 2, post-grasp path T2 (Ghalamzan et al., IROS 2017, section VI-B).
# The table-top scene of docs/design.md section 5 with the box where the placement sweep puts the paper's
# scene (README, 'Identifying the paper's scene'; tovsim sweep, renders/plot_sweep.py).
# Units: m, degrees where a key says _deg.
name: exp2_T2
description: "Trajectory 2: 25 cm along y, 15 cm along z, -90 deg about y at the object centre"

robot:
  model: ../models/viper_s850.xml
  tcp_site: tcp          # between the fingertips, 0.14 m past the flange
  flange_site: flange
  # IK seed at s = 0: elbow up, wrist flipped down, the arm holding the object from above (the
  # hand-picked scene's branch carried to this placement by IK continuation: the sweep's seed_q_deg).
  seed_q_deg: [-18.4, -38.1, 190.0, 0.0, 28.1, -18.4]

object:
  shape: box
  size: [0.20, 0.05, 0.05]              # elongated box lying along x
  # On the table (z = 0), centre of mass. Identified by the placement sweep: of the placements where
  # the intuitive grasp can follow all three paths and the box can be grasped anywhere along it,
  # the one that best shows the paper's three observations (T2 near a singularity, T1 40 % and T2
  # 87 % to gain, T3 nothing). The box at (0.45, -0.10), placed by hand before, is the variant
  # exp2_handpicked_T*.yaml.
  pose: [0.60, -0.20, 0.025, 1, 0, 0, 0]

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.25, 0.15]   # world frame
  rotation_axis: [0, 1, 0]   # world y, through the object centre
  # The paper gives no sign; the sweep's criterion picks -90 with the placement (exp2_handpicked_T2.yaml
  # keeps +90).
  rotation_deg: -90

# The intuitive grasp (paper Fig. 6 left): top-down at the object's centre, approach -z,
# fingers closing across the box's width (gripper y = object y).
grasp: [0, 0, 0, 0, 0, 1, 0]

tov:
  samples: 100
  quadrature: trapezoid
  gradient: exact
  singular_threshold: 0.01       # sigma_min(J) below this: infeasible
  near_singular_threshold: 0.05  # below this: reported as nearing a singularity

# MuJoCo scene and post-grasp execution (as in execute_T*.yaml).
execution:
  scene: ../models/scene_tabletop.xml
  object_body: box
  duration: 4.0            # s, post-grasp path under the minimum-jerk timing law
  close_time: 0.5          # s
  hold_time: 0.3           # s
  grip_force: 20           # N per finger (the object weighs 0.3 kg)
  trace_every: 5           # control ticks (4 ms each) between trace rows: 20 ms
  # Arrival: within 1 cm and 20 deg of T_ro(1). Closing re-seats the box against the fingers by
  # the grasp's yaw error, which admissibility allows up to its 15 deg closing-axis tolerance and
  # the cues use (guided grasps end up to 12 deg off), and the soft pad contacts let it turn
  # 1-4 deg more along the path; with 10 deg, every guided execution on T1 and T2 counted as a miss
  # at one placement of the identification, although the box was held throughout.
  arrival_position_tolerance: 0.01
  arrival_angle_tolerance_deg: 20

# Paper experiment 2: the noise-modelled human reaches from the home pose and grasps, without
# and with the TOV cues (each trial index runs both conditions with the same person: the same
# intended grasp and noise seed), then the robot executes the path with the chosen grasp.
haptic:
  rate_hz: 1000
  max_approach_time: 12.5  # s: past the person's own 12 s limit (operators/noise_human.yaml)
  operator: human
  human: operators/noise_human.yaml
  device: devices/virtuose_6d.yaml
  conditions: [unguided, guided]
  coupling:                # Lambda of eq. (18): slave twist = scale * master twist
    translation: 1.5       # the 45 cm master workspace covers the 25 cm reach with margin
    rotation: 1.0
  cue_gains:               # K_m of eq. (19)
    translation: 0.2       # N per (unit of H per m): ~2 N at T1's intuitive grasp, clearly felt
    rotation: 0.02         # N m per (unit of H per rad)
  cue_tov:                 # the cue's TOV, evaluated at every haptic tick
    # 50 samples: T2's wrist motion is sharp; 20 samples would put dH/dx 15-30 % off.
    samples: 50
    # Where a grasp's path crosses a joint limit, hard limits give no cue at all. Soft limits plus a
    # penalty within 10 deg of each limit give a cue that steers the grasp back into range (beyond
    # the paper; needed at the hand-picked scene, where T2's intuitive grasp ends near q5's limit).
    joint_limits: soft
    joint_limit_margin_deg: 10
    joint_limit_weight: 10
  trace_every: 20          # haptic ticks between trace rows
  # The cue's TOV 50 times a second, held in between (zero-order hold): the 100-person study
  # agrees with the cue at every slave step (250 Hz) within its 95 % CIs on T1-T3 (guided H
  # 10.822 +- 0.061 against 10.816 +- 0.061 here; README, performance). At the hand-picked scene
  # T2's guided outcome depended on the cue's rate above 50 Hz (the cue chattered at the wrist).
  cue_rate_hz: 50
