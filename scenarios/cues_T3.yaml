# The cue-law study: experiment 2's virtual people on path T3 (exp2_T3.yaml) under the
# cue laws and objectives: no cue; the paper's cue (raw law on H); the admissible law on H; the
# admissible law on the torque effort E (sim/haptic_trial.hpp, CueCondition).
base: exp2_T3.yaml
name: cues_T3

haptic:
  conditions: [unguided, guided_raw, guided_admissible, guided_effort]
  cue_tov:
    # exp2_T2's soft joint limits, on every path of this study: E's own IK knows no joint limits,
    # so the effort cue needs the penalty's push back into range (hard limits give no cue at all
    # past a limit). The conditions on H feel it too, so that only the law and the objective differ.
    joint_limits: soft
    joint_limit_margin_deg: 10
    joint_limit_weight: 10
