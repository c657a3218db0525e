# What a coupled step costs, per profile and backend: the basis of the job resources the
# workflow asks a cluster for (Snakefile: case_resources). Measured with
#   python -m solver ladder --cost --profile NAME      (ms per step, on the machine named)
# and refreshed when the solver's speed changes; a cluster's nodes may be faster or slower, hence
# the margin. Values of ours.
machine: 2-core development machine (the project's CI kind), cpu backend, 2 threads
margin: 2.0              # runtime asked = margin x steps x ms_per_step + startup
startup_minutes: 2       # numba compilation (first run on a node), bed and scene loading
# The cpu rows were measured before the forcing moved to per-sphere blocks (2026-12-16) and are
# scaled by what the blocks changed in one run on another 2-core machine (2026-12-17, case B's
# coupled step with each forcing in turn, medians of 40 steps at a = 3 and 8 at a = 6: x0.93 at
# a = 3, x0.905 at a = 6; book/measured/README.md, bench.json), since that machine's own steps
# were 2-3x slower than the development machine's.
ms_per_step:
  cpu:
    smoke: 15            # a = 3: 242-330 spheres on 60 x 30 x 60 (quick has the same grid)
    quick: 15
    quick_a4: 31         # case B's run (8906 steps in 306 s, 34 ms), 2026-12-16, x0.92
    long: 15             # quick's numerics
    steady: 15           # quick's numerics
    steady_a4: 31        # quick_a4's numerics
    paper: 60            # a = 6: 286 spheres on 120 x 60 x 120 (66 ms before the blocks; B+: 330, B-: 242 spheres)
  cuda:                  # unmeasured (no GPU at hand yet); the issue's target for case B at the paper's settings
    smoke: 1.0
    quick: 1.0
    quick_a4: 1.0
    long: 1.0
    steady: 1.0
    steady_a4: 1.0
    paper: 0.6
