# The trade of speed for accuracy on the paper's own observables (Snakefile rule `trade`, book
# results page): one case at each affordable rung and variant, its numbers beside the paper's and
# what the run cost. A variant is a profile of config/profiles.yaml, optionally with scene
# overrides (`set`, as `python -m solver case --set`) and a run-length factor on the profile's
# averaging window (`window_factor`), or the run lengths of another profile (`lengths_of`: the
# resolution's trade at a fixed run length). A variant with neither is the profile's own case run.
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
  quick_lub12:                  # the lubrication cutoff at the paper's 1.2 spacings (0.4a) instead of 0.2a (0.6 spacings)
    profile: quick
    set: [particles.lubrication.delta=0.4]
  quick_a4: {profile: quick_a4}  # quick's run lengths at a = 4
  paper_quick_lengths:          # the paper's numerics (a = 6, its forcing) for quick's run lengths
    profile: paper
    lengths_of: quick
  long: {profile: long}          # quick's numerics to 40/gamma, averaging from 20/gamma
  long_window5:                 # long's start, averaging over 100/gamma (the paper's window) to 120/gamma
    profile: long
    window_factor: 5.0
# the same observables for cases A and C at the profiles' own runs (the paper gives only their Re
# and theta, so their k*, bed height and flux are compared between rungs, not with the paper)
also:
  A: [quick, long]
  C: [quick, long]
