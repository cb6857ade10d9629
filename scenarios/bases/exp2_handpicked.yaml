# The base of exp2_handpicked_T1..T3.yaml: paper experiment 2 as in bases/exp2.yaml, with the box
# where it was placed by hand before the scene was identified (exp2_T*.yaml and the README's
# 'Identifying the paper's scene'); T2 turns by +90 deg. The scene's home keyframe is above the
# identified placement, so here the operator reaches from farther away.
# Units: m, degrees where a key says _deg.
base: exp2.yaml

robot:
  # IK seed at s = 0: elbow up, wrist flipped down, the arm holding the object from above.
  seed_q_deg: [-9.5, -40.5, 195.0, 0.0, 25.5, -9.5]

object:
  # On the table (z = 0), centre of mass: placed by hand, 15 cm nearer the robot than docs/design.md's
  # default 0.60 (execute_T*.yaml), where the intuitive grasp cannot follow T2 (+90 deg) at all.
  pose: [0.45, -0.10, 0.025, 1, 0, 0, 0]

haptic:
  # The cue's TOV at every slave step, the paper's law (the code's default; bases/exp2.yaml holds
  # it at 50 Hz): the hand-picked scene's studies ran so.
  cue_rate_hz: 0
