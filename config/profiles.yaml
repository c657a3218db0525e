# The fidelity ladder (solver/cases.py turns a case and a profile into a scene). Lengths in
# sphere radii, times in units of the nominal 1/gamma, unless a key says otherwise. `ibm` is the
# scene's particles.ibm section (its defaults are the scene schema's); dtype and mach_max are the
# scene's fluid.dtype and limits.mach_max. The cost
# and the error of each rung are measured in the book's coupled-step chapter.
profiles:
  smoke:
    description: a whole case in about a minute on 2 cores, for tests; no physics to be read from it
    a: 3.0                 # radius in lattice spacings (calibration table entry needed)
    nu: 0.1
    L_over_a: 20.0
    W_over_a: 10.0
    H_over_a: 20.0
    run: 1.0               # run length, units of 1/gamma_nominal
    average_from: 0.5
    samples: 20            # time-series samples over the run
    snapshots: 2
    checkpoints: 4         # checkpoints over the run
    dtype: float64
    ibm: {iterations: 1, scaling: row_sum, fraction: 0.9}   # one row-sum-scaled forcing pass, as quick
    mach_max: 0.35
  quick:
    description: >
      the workflow's default; every case of the paper in about 1.5 hours on 2 cores, so runs
      are short (6/gamma or 45 a^2/nu, against the paper's 300/gamma) and the bed has no time to
      become stationary: a first look, not a reproduction. Each dataset records whether its flow
      was developed and its bed stationary (numbers.csv flags those that were not)
    a: 3.0
    nu: 0.1
    L_over_a: 20.0
    W_over_a: 10.0
    H_over_a: 20.0
    run: 6.0
    average_from: 3.0
    average_from_viscous: 30.0   # the paper's momentum-penetration time (Sec. IV A)
    window_viscous: 15.0         # so that the high-Re runs average over more than a few samples
    samples: 60
    snapshots: 4
    checkpoints: 12
    dtype: float64
    # one row-sum-scaled forcing pass: its dense-array drag error against one plain pass is
    # measured by python -m solver ladder (book, coupled-step chapter)
    ibm: {iterations: 1, scaling: row_sum, fraction: 0.9}
    mach_max: 0.35
  quick_a4:
    description: >
      quick's run lengths at a = 4 (80 x 40 x 80): what resolution alone changes against quick,
      for about four times quick's cost per case (the trade table, config/trade.yaml)
    a: 4.0
    nu: 0.1
    L_over_a: 20.0
    W_over_a: 10.0
    H_over_a: 20.0
    run: 6.0
    average_from: 3.0
    average_from_viscous: 30.0
    window_viscous: 15.0
    samples: 60
    snapshots: 4
    checkpoints: 12
    dtype: float64
    ibm: {iterations: 1, scaling: row_sum, fraction: 0.9}   # calibrated at a = 4 (config/calibration.yaml)
    mach_max: 0.35
  long:
    description: >
      quick's numerics (a = 3) run to 40/gamma, averaging from 20/gamma (the paper: 300, from
      100), about seven times quick's cost (case B: 30k steps): what run length alone changes.
      Measured on case B: <k_p*> comes in bursts 10-20/gamma apart, so its 20/gamma window still
      does not average it (the trade table, book results page). Whether its beds are stationary,
      each dataset records
    a: 3.0
    nu: 0.1
    L_over_a: 20.0
    W_over_a: 10.0
    H_over_a: 20.0
    run: 40.0
    average_from: 20.0
    average_from_viscous: 30.0
    window_viscous: 15.0
    samples: 200
    snapshots: 8
    checkpoints: 40
    dtype: float64
    ibm: {iterations: 1, scaling: row_sum, fraction: 0.9}
    mach_max: 0.35
  steady:
    description: >
      quick's numerics (a = 3) for the paper's run lengths: to 300/gamma, averaging from 100/gamma
      ("averaging ... starting at t = 100/gamma until (at least) 200/gamma", Sec. IV A; its longest
      runs reach 300/gamma), case B 225k steps, about 3 hours on 2 cores; the lubrication cutoff is the paper's 1.2
      lattice spacings (0.4a here) instead of 0.2a (0.6 spacings, below the resolved gap). The
      rung whose beds can become stationary; each dataset records whether they did
    a: 3.0
    nu: 0.1
    L_over_a: 20.0
    W_over_a: 10.0
    H_over_a: 20.0
    run: 300.0
    average_from: 100.0
    average_from_viscous: 30.0
    window_viscous: 15.0
    samples: 3000
    snapshots: 15
    checkpoints: 75
    keep_final_checkpoint: true   # the paper's runs go to 200/gamma and some to 300/gamma: one run and its extension
    dtype: float64
    ibm: {iterations: 1, scaling: row_sum, fraction: 0.9}
    mach_max: 0.35
    lubrication_delta_min: 1.2   # lattice spacings: the paper's 0.2a at its a = 6
  steady_a4:
    description: >
      the paper's minimum run length (to 200/gamma, averaging from 100/gamma) and steady's
      lubrication cutoff (1.2 spacings, 0.3a) at a = 4 (80 x 40 x 80): case B about 267k steps;
      what resolution changes on a stationary bed
    a: 4.0
    nu: 0.1
    L_over_a: 20.0
    W_over_a: 10.0
    H_over_a: 20.0
    run: 200.0
    average_from: 100.0
    average_from_viscous: 30.0
    window_viscous: 15.0
    samples: 2000
    snapshots: 10
    checkpoints: 50
    keep_final_checkpoint: true   # the paper's runs go to 200/gamma and some to 300/gamma: one run and its extension
    dtype: float64
    ibm: {iterations: 1, scaling: row_sum, fraction: 0.9}
    mach_max: 0.35
    lubrication_delta_min: 1.2
    # steady's tolerances are the paper's realization spread plus 2 of the run's own standard
    # errors: nothing in them is a = 3's, so they judge a = 4 alike (book/measured/steady holds both)
    judged_as: steady
  paper:
    description: the paper's settings (a = 6, nu = 0.1, 20a x 10a x 20a, to 300/gamma0, averages from 100/gamma0)
    a: 6.0
    nu: 0.1
    L_over_a: 20.0
    W_over_a: 10.0
    H_over_a: 20.0
    run: 300.0
    average_from: 100.0
    average_from_viscous: 30.0   # never binding here: 100/gamma is 167 a^2/nu at Re 0.6
    samples: 3000
    snapshots: 30
    checkpoints: 300
    dtype: float64
    # one row-sum-scaled forcing pass, against three plain passes: python -m solver ladder
    ibm: {iterations: 1, scaling: row_sum, fraction: 0.9}
    mach_max: 0.3
