# Paper experiment 1 (Ghalamzan et al., IROS 2017, section VI-A, Fig. 4): the operator holds the
# handle passively and lets the TOV cue move it, from a poor starting grasp near the object, with
# post-grasp path T1. H and the joint-velocity integral fall as the gripper follows the cue.
# The table-top scene of docs/design.md section 5 with the box 15 cm nearer the robot (see object).
# A key not given keeps the code's default (docs/design.md, 'Scenario files').
# Units: m, degrees where a key says _deg.
name: exp1_follow_cues
description: "Experiment 1: passively following the cues from a poor grasp, path T1"

robot:
  model: ../models/viper_s850.xml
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

# The reference grasp (top-down at the centre) for eval; the run starts from haptic.start_grasp.
grasp: [0, 0, 0, 0, 0, 1, 0]

# Scored beside the TOV for every chosen grasp, and reported by eval (sim/grasp_costs.hpp).
costs: [effort]

execution:
  scene: ../models/scene_tabletop.xml

haptic:
  max_approach_time: 8.0   # s of following the cue (the passive follower never closes)
  operator: passive        # the hand's viscous resistance only (the code's passive damping)
  device: devices/virtuose_6d.yaml
  conditions: [guided]
  # A poor start near the object: 5 cm along the box, 6 cm above its centre, turned 0.3 rad
  # about the vertical (R_og = R_z(0.3) R_y(pi)), fingertips clear of the box.
  start_grasp: [0.05, 0.0, 0.06, 0.0, -0.14943813247359922, 0.98877107793604228, 0.0]
  execute: false           # experiment 1 is about following the cue, not grasping
  cue_gains:               # K_m of eq. (19): a quarter of experiment 2's, so the descent
    translation: 0.05      # plays out over seconds (the cue alone moves the handle here)
    rotation: 0.005
  cue_tov:
    samples: 50
