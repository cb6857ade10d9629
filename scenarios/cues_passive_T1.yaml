# Beyond the paper: where the cue alone carries the grasps people pick, on path T1. Each
# trial starts holding the grasp trial k's virtual person of cues_T1.yaml aims at (admissible), and
# a passive follower lets the cue move the handle; its end grasp is admissible or not with no
# person's own projection onto the admissible set.
base: cues_T1.yaml
name: cues_passive_T1

haptic:
  operator: passive
  start_at_intended: true
  # s of following the cue: the admissible cue's ends on T1 are the same (to 0.1 mm) at 10 and 30 s
  # (tests/test_cue_law_trial.cpp); then the robot executes the path with the end grasp.
  max_approach_time: 10.0
