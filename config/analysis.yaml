# Settings of the analysis (analysis/settings.py validates this file against
# config/schema/analysis.schema.yaml). Values of ours: the paper states none of them.
onset:
  # A bed is mobile when its solids flux phi'/(gamma0 a^2) exceeds this: a tenth of case B's
  # 0.0326 (Fig. 8), the smallest flux the paper calls "somewhat significant" being of that
  # order (Fig. 14 between theta = 0.10 and 0.15), fixed before any sweep was read
  flux_threshold: 3.3e-3
  # a run is surely mobile (immobile) when its flux minus (plus) this many standard errors is
  # above (below) the threshold; the interval widens to the nearest sure points
  sigmas: 2.0
exceedance:
  # P(F_z* > 1) "practically zero" (Sec. IV D, Fig. 18) read as below this, "significant" as at or above
  practically_zero: 0.01
protocol:
  # The paper's run lengths, judged on every stored stationary run (runs.csv) in units of its own
  # measured 1/gamma0 (tests/regeneration/test_numbers.py): "averaging is done ... over a time
  # span starting at t = 100/gamma until (at least) t = 200/gamma" and "the simulations reported
  # here typically run until t ~ 3 10^2/gamma0" (Sec. IV A; config/paper_numbers.yaml `time`).
  # So: averages from >= 100/gamma0 over >= 100/gamma0, each run to >= 200/gamma0 and the cases
  # below to 300/gamma0 (the three reference simulations and B's second realization; steady_a4
  # is the paper's minimum by design). Which cases run the whole length is ours.
  full_length:
    steady: [A, B, C, B2]
  # a run made again to reach these lengths is planned from the gamma0 an earlier run of its
  # scene measured (python -m workflow.plan protocol), with this fraction to spare
  margin: 0.01
  # Stored runs measured short of it (a strict expected failure each, its reason the values), so
  # that the run made again shows as an unexpected pass. None now: the runs planned from the
  # nominal shear rate whose measured gamma0 came out lower (A by 0.94%, B by 0.005%, B-, B+ and
  # theta 0.05) have been made again from it.
  short: {}
