base: base_cycle.yaml
