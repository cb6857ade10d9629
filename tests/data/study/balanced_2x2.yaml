# A within-subject schedule for the tests: two paths x two conditions, two blocks, one practice
# trial of each condition (10 trials), ordered by the participant's row of a balanced Latin square.
balanced:
  scenarios: [../../../scenarios/exp2_T1.yaml, ../../../scenarios/exp2_T3.yaml]
  conditions: [unguided, guided]
  repetitions: 2
  practice: 1
