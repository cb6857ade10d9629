# The base of execute_T1..T3.yaml: a post-grasp path executed in MuJoCo with a given grasp
# (default: the intuitive one), in the default table-top scene of docs/design.md section 5.
# The trial's timings and gains are the code's defaults (docs/design.md, 'Scenario files').
# Units: m, degrees where a key says _deg.

robot:
  model: ../../models/viper_s850.xml
  # IK seed at s = 0: elbow up, wrist flipped down, the arm holding the object from above.
  seed_q_deg: [-9.5, -40.5, 195.0, 0.0, 25.5, -9.5]

object:
  size: [0.20, 0.05, 0.05]              # elongated box lying along x
  pose: [0.60, -0.10, 0.025, 1, 0, 0, 0] # on the table (z = 0), centre of mass

# The intuitive grasp (paper Fig. 6 left): top-down at the object's centre, approach -z,
# fingers closing across the box's width (gripper y = object y).
grasp: [0, 0, 0, 0, 0, 1, 0]

# Scored beside the TOV for every chosen grasp, and reported by eval (sim/grasp_costs.hpp).
costs: [effort]

execution:
  scene: ../../models/scene_tabletop.xml
