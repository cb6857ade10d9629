# Execution of post-grasp path T2 in MuJoCo with a given grasp (default: the intuitive one).
# Default table-top scene of docs/design.md section 5. Units: m, degrees where a key says _deg.
name: execute_T2
description: "Trajectory 2: 25 cm along y, 15 cm along z, 90 deg about y at the object centre"

robot:
  model: ../models/viper_s850.xml
  tcp_site: tcp          # between the fingertips, 0.14 m past the flange
  flange_site: flange
  # IK seed at s = 0: elbow up, wrist flipped down, the arm holding the object from above.
  seed_q_deg: [-9.5, -40.5, 195.0, 0.0, 25.5, -9.5]

object:
  size: [0.20, 0.05, 0.05]              # elongated box lying along x
  pose: [0.60, -0.10, 0.025, 1, 0, 0, 0] # on the table (z = 0), centre of mass

path:
  type: screw            # straight line + uniform rotation about a world axis through the centre
  translation: [0.0, 0.25, 0.15]   # world frame
  rotation_axis: [0, 1, 0]   # world y, through the object centre
  rotation_deg: 90

# The intuitive grasp (paper Fig. 6 left): top-down at the object's centre, approach -z,
# fingers closing across the box's width (gripper y = object y).
# On T2 the intuitive grasp leaves q5's range (tovsim eval scenarios/exp2_T2.yaml says so), so
# this execution scenario uses a grasp tilted 27 deg about the object's y axis, which is feasible
# but passes close to the wrist singularity.
grasp: [0, 0, 0, 0.23344536385590547, 0, 0.9723699203976766, 0]

tov:
  samples: 100
  quadrature: trapezoid
  gradient: exact
  singular_threshold: 0.01       # sigma_min(J) below this: infeasible
  near_singular_threshold: 0.05  # below this: reported as nearing a singularity

execution:
  scene: ../models/scene_tabletop.xml
  object_body: box
  duration: 4.0            # s, post-grasp path under the minimum-jerk timing law
  approach_height: 0.08    # m, the trial starts this far back along the approach axis
  approach_speed: 0.05     # m/s
  close_time: 0.5          # s
  hold_time: 0.3           # s
  grip_force: 20           # N per finger (the object weighs 0.3 kg)
  trace_every: 5           # control ticks (4 ms each) between trace rows: 20 ms
