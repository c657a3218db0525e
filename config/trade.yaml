# The trade of speed for accuracy on the paper's own observables (Snakefile rule `trade`, book
# results page): one case at each affordable rung and variant, its numbers beside the paper's and
# what the run cost. A variant is a profile of config/profiles.yaml, optionally with scene
# overrides (`set`, as `python -m solver case --set`) and a run-length factor on the profile's
# averaging window (`window_factor`). A variant with neither is the profile's own case run.
case: B
variants:
  smoke: {profile: smoke}
  quick: {profile: quick}
  quick_plain3:                 # the forcing before the row-sum scaling, at three plain passes
    profile: quick
    set: [particles.ibm.iterations=3, particles.ibm.scaling=none]
  quick_window2:                # twice quick's averaging window
    profile: quick
    window_factor: 2.0
  quick_float32:                # single-precision populations (calibrated at float32 too)
    profile: quick
    set: [fluid.dtype=float32]
