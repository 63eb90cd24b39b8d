base: base.yaml
runs: 6
seed: 1
dispersions:
  - {key: orbit.altitude_km, grid: [400, 500, 600]}
  - name: rods
    choice:
      - {label: unlimited, set: {actuators.rods.max_dipole_Am2: .inf}}
      - {label: r30, set: {actuators.rods.max_dipole_Am2: 30}}
#--set
duration_s=20
orbit.raan_deg=10
