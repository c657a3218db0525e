# What a coupled step costs, per profile and backend: the basis of the job resources the
# workflow asks a cluster for (Snakefile: case_resources). Measured with
#   python -m solver ladder --cost --profile NAME      (ms per step, on the machine named)
# and refreshed when the solver's speed changes; a cluster's nodes may be faster or slower, hence
# the margin. Values of ours.
machine: 2-core development machine (the project's CI kind), cpu backend, 2 threads
margin: 2.0              # runtime asked = margin x steps x ms_per_step + startup
startup_minutes: 2       # numba compilation (first run on a node), bed and scene loading
ms_per_step:
  cpu:
    smoke: 16            # a = 3: 242-330 spheres on 60 x 30 x 60 (quick has the same grid)
    quick: 16
    quick_a4: 34         # case B's run (8906 steps in 306 s), 2026-12-16
    long: 16             # quick's numerics
    paper: 66            # a = 6: 286 spheres on 120 x 60 x 120 (B+: 330, 65.5 ms; B-: 48.6 ms)
  cuda:                  # unmeasured (no GPU at hand yet); the issue's target for case B at the paper's settings
    smoke: 1.0
    quick: 1.0
    quick_a4: 1.0
    long: 1.0
    paper: 0.6
