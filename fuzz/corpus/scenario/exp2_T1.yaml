# Paper experiment 2, post-grasp path T1 (Ghalamzan et al., IROS 2017, section VI-B).
# The table-top scene of docs/design.md section 5 with the box 15 cm nearer the robot (see object).
# Units: m, degrees where a key says _deg.
name: exp2_T1
description: "Trajectory 1: pure translation of 35 cm along y and 15 cm along z"

robot:
  model: ../models/viper_s850.xml
  tcp_site: tcp          # between the fingertips, 0.14 m past the flange
  flange_site: flange
  # IK seed at s = 0: elbow up, wrist flipped down, the arm holding the object from above.
  seed_q_deg: [-9.5, -40.5, 195.0, 0.0, 25.5, -9.5]

object:
  size: [0.20, 0.05, 0.05]              # elongated box lying along x
  # On the table (z = 0), centre of mass. The paper reproduction places the box at x = 0.45, 15 cm
  # nearer the robot than docs/design.md's default 0.60 (execute_T*.yaml): at 0.60 the intuitive
  # grasp cannot follow T2 at all (q5 passes its 120 deg limit), yet the paper's subjects executed
  # it; from x = 0.45 on it can, just (see the README's results section).
  pose: [0.45, -0.10, 0.025, 1, 0, 0, 0]

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.35, 0.15]   # world frame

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
  # Arrival: within 1 cm and 10 deg of T_ro(1). Closing re-seats the box against the fingers (by
  # the person's few degrees of yaw error), and the soft pad contacts let it turn 1-4 deg more
  # along the path; 5 deg (execute_T*.yaml, scripted exact grasps) would count those as misses.
  arrival_position_tolerance: 0.01
  arrival_angle_tolerance_deg: 10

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
    # 20 samples: on this smooth path H is within 0.01 % and dH/dx within 0.1 % of 100 samples
    # (tovsim eval with samples 20 and 100 at two grasps), at 40 % of the cost per tick.
    samples: 20
  trace_every: 20          # haptic ticks between trace rows
  # The cue's TOV 50 times a second, held in between (zero-order hold): the 100-person study
  # agrees with the cue at every slave step (250 Hz) within its 95 % CIs (H 5.336 +- 0.017 against
  # 5.338 +- 0.017 on T1; 0.539 +- 0.004 on T3 both ways; README, performance).
  cue_rate_hz: 50
