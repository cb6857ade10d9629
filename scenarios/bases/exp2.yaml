# The base of exp2_T1..T3.yaml, paper experiment 2 (Ghalamzan et al., IROS 2017, section VI-B):
# everything but the post-grasp path. The table-top scene of docs/design.md section 5 with the box
# where the placement sweep puts the paper's scene (README, 'Identifying the paper's scene'; tovsim
# sweep, renders/plot_sweep.py). A key not given here keeps the code's default (docs/design.md,
# 'Scenario files'); file names resolve against this file. Units: m, degrees where a key says _deg.

robot:
  model: ../../models/viper_s850.xml
  # IK seed at s = 0: elbow up, wrist flipped down, the arm holding the object from above (the
  # hand-picked scene's branch carried to this placement by IK continuation: the sweep's seed_q_deg).
  seed_q_deg: [-18.4, -38.1, 190.0, 0.0, 28.1, -18.4]

object:
  size: [0.20, 0.05, 0.05]              # elongated box lying along x
  # On the table (z = 0), centre of mass. Identified by the placement sweep: of the placements where
  # the intuitive grasp can follow all three paths and the box can be grasped anywhere along it,
  # the one that best shows the paper's three observations (T2 near a singularity, T1 40 % and T2
  # 87 % to gain, T3 nothing). The box at (0.45, -0.10), placed by hand before, is the variant
  # exp2_handpicked_T*.yaml (bases/exp2_handpicked.yaml).
  pose: [0.60, -0.20, 0.025, 1, 0, 0, 0]

# The intuitive grasp (paper Fig. 6 left): top-down at the object's centre, approach -z,
# fingers closing across the box's width (gripper y = object y).
grasp: [0, 0, 0, 0, 0, 1, 0]

# Scored beside the TOV for every chosen grasp, and reported by eval (sim/grasp_costs.hpp).
costs: [effort]

# MuJoCo scene and post-grasp execution (timings, gains and the 1 cm arrival tolerance: the code's).
execution:
  scene: ../../models/scene_tabletop.xml
  # Arrival: within 20 deg of T_ro(1). Closing re-seats the box against the fingers by the grasp's
  # yaw error, which admissibility allows up to its 15 deg closing-axis tolerance and the cues use
  # (guided grasps end up to 12 deg off), and the soft pad contacts let it turn 1-4 deg more along
  # the path; with 10 deg, every guided execution on T1 and T2 counted as a miss at one placement
  # of the identification, although the box was held throughout.
  arrival_angle_tolerance_deg: 20

# Paper experiment 2: the noise-modelled human reaches from the home pose and grasps, without
# and with the TOV cues (each trial index runs both conditions with the same person: the same
# intended grasp and noise seed), then the robot executes the path with the chosen grasp.
haptic:
  max_approach_time: 12.5  # s: past the person's own 12 s limit (operators/noise_human.yaml)
  human: ../operators/noise_human.yaml
  device: ../devices/virtuose_6d.yaml
  coupling:                # Lambda of eq. (18): slave twist = scale * master twist
    translation: 1.5       # the 45 cm master workspace covers the 25 cm reach with margin
  cue_gains:               # K_m of eq. (19)
    translation: 0.2       # N per (unit of H per m): ~2 N at T1's intuitive grasp, clearly felt
    rotation: 0.02         # N m per (unit of H per rad)
  cue_tov:                 # the cue's TOV, evaluated at every haptic tick
    # 20 samples: on T1's and T3's smooth paths H is within 0.01 % and dH/dx within 0.1 % of 100
    # samples (tovsim eval with samples 20 and 100 at two grasps), at 40 % of the cost per tick.
    samples: 20
  # The cue's TOV 50 times a second, held in between (zero-order hold): the 100-person study
  # agrees with the cue at every slave step (250 Hz) within its 95 % CIs on T1-T3 (on T2 guided H
  # 10.822 +- 0.061 against 10.816 +- 0.061 here; README, performance; on T1 and T3 25 Hz agrees
  # too). At the hand-picked scene T2's guided outcome depended on the cue's rate above 50 Hz (the
  # cue chattered at the wrist).
  cue_rate_hz: 50
