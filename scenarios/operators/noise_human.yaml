# The noise-modelled human (docs/design.md section 6): every parameter and its source. An operator
# file describes one person completely, so every key is required; the code's initializers
# (operators/human_operator.hpp) are what a scenario naming no operator file gets. A variant may
# say `base: noise_human.yaml` and give only what it changes.
hand:
  # Endpoint stiffness of the arm in posture is of the order of 100-1000 N/m (Mussa-Ivaldi,
  # Hogan & Bizzi, J. Neurosci. 1985), damping 5-30 N s/m (Tsuji et al., Biol. Cybern. 1995);
  # a light grip on a haptic handle sits at the low end.
  stiffness_translation: 300.0   # N/m
  damping_translation: 25.0      # N s/m
  stiffness_rotation: 1.0        # N m/rad (same ~15 rad/s bandwidth on the handle's inertia)
  damping_rotation: 0.06         # N m s/rad
  # Visual correction of what is seen, well below 1/reaction delay (human tracking: 1-2 Hz).
  visual_gain: 2.0               # 1/s
reach:
  # Deliberate reaches of 10-30 cm take about 1-2 s with a minimum-jerk profile (Flash & Hogan,
  # J. Neurosci. 1985).
  pre_grasp_distance: 0.08       # m back along the approach axis
  reach_time: 2.0                # s, start -> pre-grasp
  descend_time: 1.5              # s, pre-grasp -> grasp
  position_tolerance: 0.005      # m: close enough to close the gripper (what a person sees)
  angle_tolerance_deg: 3.0
  settle_speed: 0.005            # m/s: the handle counts as still
  settle_time: 0.3               # s still before closing
  max_time: 12.0                 # s: closes at this time whatever the state
noise:
  # Simple reaction times to visual and kinaesthetic stimuli: 150-250 ms (Woodworth &
  # Schlosberg 1954); corrections to force cues begin after ~100-150 ms.
  reaction_delay: 0.15           # s
  # Physiological tremor: 8-12 Hz, ~0.1-0.5 mm at the hand (Elble & Koller, "Tremor", 1990).
  tremor_amplitude: 0.0003       # m RMS per axis
  tremor_band_hz: [8, 12]
  # Proprioceptive drift without visual correction: a few mm / ~1 deg over seconds (Wann &
  # Ibrahim, Exp. Brain Res. 1992).
  drift_std: 0.002               # m, stationary std per axis
  drift_angle_std_deg: 1.0
  drift_time_constant: 2.0       # s
  # Smallest noticed force at the hand: of the order of 0.1-0.5 N (Jones, "Kinesthetic
  # sensing", 2000); torque scaled by a ~5 cm grip radius.
  force_threshold: 0.3           # N
  torque_threshold: 0.015        # N m
  # Per-trial spread of the intended grasp about the nominal one (std per object axis): along
  # the box by centimetres, across it by millimetres (the spreads of paper Fig. 6).
  grasp_spread_position: [0.02, 0.002, 0.004]   # m
  grasp_spread_angle_deg: [1.7, 2.9, 2.9]       # about object x, y, z
yield:
  # The guided policy: the intended grasp moves with the perceived cue (an admittance), kept
  # admissible. Chosen so that a 1 N cue moves the target 2 cm/s, as fast as a careful
  # adjustment of a grasp.
  rate_translation: 0.02         # m/s per N
  rate_rotation: 1.0             # rad/s per N m
  target_still_speed: 0.003      # m/s: the target has settled below this (barely moving)
  target_still_rate: 0.05        # rad/s (3 deg/s)
