# Two trials of exp2_T1, one per condition (the window's pause and workload screens in the tests).
trials:
  - {scenario: ../../../scenarios/exp2_T1.yaml, condition: unguided}
  - {scenario: ../../../scenarios/exp2_T1.yaml, condition: guided}
