# The force manipulability cost F (sim/force_cost.hpp, docs/design.md section 5) as a cue objective:
# experiment 2's virtual people on path T1 (exp2_T1.yaml) without a cue and with the cue of
# H + w_F F (haptic.force_cue: w_F = 40 H per unit of F, 50 Hz, the entry's defaults: at T1's
# intuitive grasp |w_F dF/dt| and |dH/dt| are both about 17.7 per m). Every chosen grasp is scored
# with the torque effort E and with F (trials.csv: effort_s, force_valid, force_cost).
base: exp2_T1.yaml
name: force_cue_T1

costs: [effort, force]

haptic:
  conditions: [unguided, guided]
  cue_objective: [tov, force]
