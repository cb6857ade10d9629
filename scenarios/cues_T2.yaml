# The cue-law study: experiment 2's virtual people on path T2 (exp2_T2.yaml) under the
# cue laws and objectives: no cue; the paper's cue (raw law on H); the admissible law on H; the
# admissible law on the torque effort E (sim/haptic_trial.hpp, CueCondition).
base: exp2_T2.yaml
name: cues_T2

haptic:
  conditions: [unguided, guided_raw, guided_admissible, guided_effort]
