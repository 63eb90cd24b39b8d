base: base.yaml
runs: 2
seed: 1
dispersions:
  - name: g
    grid:
      - {label: a, set: {[orbit.raan_deg]: 1}}
      - {label: b, set: {? {x: 1} : 2}}
