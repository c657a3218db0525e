# The stability map of the coupled solver (solver/stability/, `python -m solver stability`):
# short probe runs along each axis on which a user trades accuracy for speed, and in the pairs
# that interact. Every probe and its known answer is documented in solver/stability/probes.py;
# the map's rows go to book/measured/stability.csv and the limits the scene check enforces are
# derived from them into config/envelope.yaml (solver/envelope.py). Lattice units. The levels
# are ours (the paper gives none): above a level a scene runs but is warned about.
levels:
  taylor_green: 0.01       # decay-rate error of the Taylor-Green vortex (tau x speed accuracy)
  poiseuille: 0.01         # wall-slip error of the force-driven channel (BGK at large tau)
  float32: 0.01            # float32 against float64
  spheres: 0.02            # settling velocity and spin against their references
  residual: 0.05           # no-slip residual per surface speed
  resolved_force: 0.1      # resolved approach force short of Brenner's
  lubrication: 0.01        # lubrication approach time against the exact solution of its law
  energy_gain: 1.0e-3      # energy rise in a pour, per sphere and m g a
  collision_share: 0.1     # share of the collision budget (max_per_step) one step may use
  residual_growth: 1.001   # end / mid-run no-slip residual at contact (above: growing)
fluid:
  taus: [0.5001, 0.5005, 0.501, 0.505, 0.51, 0.55, 0.8, 1.0, 1.5, 2.0]
  collisions: [trt, bgk]
  taylor_green: {n: 32, decay: 1.0, max_steps: 10000, speeds: [0.02, 0.05, 0.1, 0.15, 0.2, 0.25]}
  couette: {nz: 16, viscous_times: 1.0, max_steps: 20000, speed: 0.05}
  poiseuille: {nz: 16, viscous_times: 1.5, max_steps: 20000, speed: 0.01}
mach:
  tau: 0.8
  speeds: [0.01, 0.05, 0.1, 0.15, 0.2, 0.25, 0.29]
  couette: {nz: 16, viscous_times: 1.0, max_steps: 20000}
ibm_drag:
  nus: [0.01, 0.03, 0.1, 0.3, 0.5]
  a: 3.0
  box: 4.0
  calibrated_nu: 0.1
  re_p: 0.01
  relax_times: 8.0
sphere_tau:                 # the coupled step near tau = 1/2: fixed spheres in shear (the contact probe)
  taus: [0.5001, 0.5005, 0.501, 0.505, 0.51, 0.55, 0.8]
  wall_speed: 0.05
  steps: 1000
float32:
  tau: 0.8
  couette: {nz: 32, steps: 100000, speeds: [1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2]}
  settling: {steps: 10000, re_p: 0.01}
density_ratio:
  ratios: [1.0, 1.02, 1.05, 1.1, 1.2, 1.5, 2.0, 4.0, 10.0]
  settling: {box: 4.0, re_p: 0.01, steps: 3000}
  rotation: {box: 8.0, wall_speed: 0.01, steps: 600}
sphere_speed:
  speeds: [0.01, 0.03, 0.1, 0.17, 0.25, 0.35, 0.5]
  steps: 200
  box: 4.0
  collision_speeds: [0.01, 0.1, 0.5, 1.0, 2.0]     # per step, unit spheres without fluid
  collision_spheres: 30
  collision_steps: 200
lubrication:
  eps: [1.0e-5, 1.0e-4, 2.0e-4, 1.0e-3, 1.0e-2]    # in radii, at delta 0.2
  delta: [0.1, 0.2, 0.3, 0.5]                      # in radii, at eps 2e-4
  speeds: [1.0e-3, 1.0e-2, 1.0e-1]                 # approach speed at gap 0.1 a, at eps 2e-4 and delta 0.2
  density_ratio: 4.0
  wall_approach:
    radii: [3.0, 4.0]
    gaps: [1.0, 0.5, 0.33, 0.2, 0.1, 0.05]          # in radii
    speed: 5.0e-4
    lateral: 8.0
    height: 6.0
collisions:
  restitution: [0.5, 0.7, 0.8, 0.9, 1.0]
  friction: [0.0, 0.1, .inf]
  v_elastic: [0.0, 0.02]
  max_per_step: 100000
  bed: {L_over_a: 6.0, W_over_a: 6.0, n_fixed: 8, n_mobile: 30, layer_size: 8, pour.max_time: 60.0}
forcing:
  variants:
    - {iterations: 1, scaling: none, fraction: 0.9}
    - {iterations: 2, scaling: none, fraction: 0.9}
    - {iterations: 3, scaling: none, fraction: 0.9}
    - {iterations: 1, scaling: row_sum, fraction: 0.5}
    - {iterations: 1, scaling: row_sum, fraction: 0.7}
    - {iterations: 1, scaling: row_sum, fraction: 0.9}
    - {iterations: 1, scaling: row_sum, fraction: 1.0}
    - {iterations: 3, scaling: row_sum, fraction: 0.9}
    - {iterations: 3, scaling: row_sum, fraction: 1.0}
  wall_speed: 0.02
  steps: 1000
# the spheres' numerics of every sphere probe: quick's (a = 3, one row-sum-scaled pass, nu 0.1)
sphere: {a: 3.0, nu: 0.1, ibm: {iterations: 1, scaling: row_sum, fraction: 0.9}}
