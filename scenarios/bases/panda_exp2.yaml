# The base of panda_exp2_T1..T3.yaml: paper experiment 2 (bases/exp2.yaml: the same table, box,
# paths, people and cues) with the Franka Emika Panda (models/panda.xml, the project's gripper) in
# the Viper's place, a 7-joint arm under the redundancy resolution of docs/redundant_tov.md.
# What differs from bases/exp2.yaml is stated here; everything else is inherited.
base: exp2.yaml

robot:
  model: ../../models/panda.xml
  # IK seed at s = 0: Franka's ready pose (models/panda.xml, keyframe home), gripper down with tcp x
  # along world x; the grasp configuration is the closest point to it on the grasp's self-motion
  # manifold (docs/redundant_tov.md 1.2).
  seed_q_deg: [0, -45, 0, -135, 0, 90, 45]

object:
  # Identified by the placement sweep over Panda placements, as the Viper's (README, 'Identifying
  # the paper's scene'; tovsim sweep, renders/plot_sweep.py): the coarse grid then a
  # +-8 cm zoom (2 cm steps) both put the best at (0.55, 0.14) with T2 turning -90 deg (score 0.527:
  # T2 sigma_min 0.022; achievable reductions T1 30.0 %, T2 68.3 %, T3 45.9 %). No Panda placement
  # meets T2 >= 80 % or T3 <= 5 %; few qualify at all (the intuitive grasp executable on T1-T3 and
  # the box graspable along it), all at y 0.14-0.20. On T2 the intuitive grasp is feasible here but
  # the people's spread is not: of 20 (tovsim run panda_exp2_T2.yaml --trials 20 --seed 1001) 15
  # unguided grasps leave a joint's range, and guided 12 end inadmissible (the cue, with T2's soft
  # limits and penalty, leads them to the table or off the faces) and 4 do not arrive.
  pose: [0.55, 0.14, 0.025, 1, 0, 0, 0]

# The intuitive grasp: top-down at the centre, approach -z, fingers closing across the box's width.
# The same physical grasp as exp2's [0, 0, 0, 0, 0, 1, 0] (the jaw is symmetric), turned 180 deg
# about the approach axis so that tcp x is along the object's x: the ready pose's wrist, where q7
# is mid-range (with exp2's, q7 would start 180 deg away, past its range).
grasp: [0, 0, 0, 0, 1, 0, 0]

tov:
  # kappa of the null-space term -kappa N grad(phi) (rad^2 per unit s): the joints drift toward
  # mid-range along the path (tests/test_tov_redundant.cpp's null-space cases).
  null_space_gain: 5

execution:
  scene: ../../models/scene_tabletop_panda.xml
  # Franka's dq_max per joint (rad/s), models/panda_robot.xml's panda_joint_velocity_limit.
  max_joint_speed: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
