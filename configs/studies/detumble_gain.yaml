# B-dot detumble time against the gain: k/k* from 0.1 to 10 (k* = 2 n (1 + sin ξ_m) J_min,
# Avanzini & Giulietti 2012) for seeded random initial rates at three inclinations, for the classic,
# normalized and bang-bang laws, with the scenario's 0.2 A·m² rods and without any rod limit.
study: detumble_gain
scenario: configs/cubesat_detumble.yaml  # first mode: bdot with its rate exit (0.5 °/s held 300 s)
duration_s: 28800                        # 8 h; a case not detumbled by then counts as "never"
log10_gain_ratio: {from: -1, to: 1, step: 0.25}   # k/k* = 0.1 … 10
inclination_deg: {from: 30, to: 90, step: 30}
cases: 8                                  # random initial rates per (inclination): uniform in ±max_rate_deg_s per axis
max_rate_deg_s: 10
seed: 1
also_unlimited: true                      # repeat classic and normalized without a rod limit
