# Paper Figs. 15-16 (Navabi & Barati 2017): roll/yaw responses and cumulative control effort of the
# ideal, dipole and igrf loops for the paper maneuver, and the penalty of the dipole model.
study: maneuver
scenario: configs/paper_maneuver.yaml   # a `magsim run` scenario, path relative to the working directory
duration_s: 0                           # 0 = the scenario's own (12 000 s)
row_interval_s: 20                      # one CSV row every 20 s
