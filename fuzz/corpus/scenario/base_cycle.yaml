base: input.yaml
name: a scenario that is its own base
