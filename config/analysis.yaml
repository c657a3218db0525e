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
