# The paper's experiment 2 as a within-subject study with people: the three post-grasp paths x the
# two conditions, three blocks of the six cells, each block ordered by the participant's next row
# of a balanced Latin square (6 rows), after one practice trial of each condition
# (docs/study_protocol.md). 2 + 18 trials; about 20 minutes with the ratings.
balanced:
  scenarios: [../exp2_T1.yaml, ../exp2_T2.yaml, ../exp2_T3.yaml]
  conditions: [unguided, guided]
  repetitions: 3
  practice: 1
