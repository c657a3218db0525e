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
# were 2-3x slower than the development machine's; then by what the slabs changed (2026-12-18,
# same machine kind: the forcing x0.77 at a = 3 and x0.82 at a = 6 in an alternating run, the
# blocks over the point-by-point forcing 0.92 -> 0.69 and 0.96 -> 0.72 in the bench; with the
# stored bench's shares of fluid, forcing and particles, the coupled step x0.86 at a = 3, x0.87
# at a = 6).
ms_per_step:
  cpu:
    smoke: 13            # a = 3: 242-330 spheres on 60 x 30 x 60 (quick has the same grid)
    quick: 10            # book/measured/bench.json of 2026-12-25 (2-core EPYC): case B's coupled step 9.8 ms (12.5 on 2026-12-20)
    quick_a4: 27         # case B's run (8906 steps in 306 s, 34 ms), 2026-12-16, x0.92, x0.86
    long: 13             # quick's numerics
    steady: 21           # measured in production (2026-12-19/20, 2-core EPYC, 2 threads alone): A 20.1, B2 22.2, B+ 20 ms per step (the wider lubrication cutoff and the sampling cost more than the bench's quick step); 2026-12-25, 2-core EPYC, A and B side by side with one thread each: 19.5 and 19.0, A alone from its checkpoint of step 30,000 with two threads: 10.4 (the run loop with its sampling, 1500 steps) and 9.8 (the stepper alone; one thread: 16.4), so the older rows may hold a busier machine
    steady_a4: 37        # steady's 21 x 1.74, the ratio of case B's coupled step at steady_a4 (80 x 40 x 80: 82.9, 83.5 ms) to steady (50.8, 44.6 ms) measured alternating in one run with Stepper.timed (2026-12-21, 2-core Xeon @ 2.00 GHz, 2 threads, rev b53fdf6; that machine's steps are 2-4x the EPYC's; ladder --cost --steps 20 there: 42.5 and 79-133 ms)
    paper: 76            # a = 6: 286 spheres on 120 x 60 x 120; book/measured/bench.json of 2026-12-25 (2-core EPYC): case B's coupled step 76.4 ms, its fluid step a quarter dearer than 2026-12-20's (67.8 ms then; 52 scaled from older machines before; B+: 330, B-: 242 spheres)
  cuda:                  # unmeasured (no GPU at hand yet); the issue's target for case B at the paper's settings
    smoke: 1.0
    quick: 1.0
    quick_a4: 1.0
    long: 1.0
    steady: 1.0
    steady_a4: 1.0
    paper: 0.6
