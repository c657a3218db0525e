# The measured stability envelope: derived by `python -m solver stability --envelope` from the map's
# rows (book/measured/stability.csv) and the levels of config/stability.yaml (solver/envelope.py).
# Do not edit: rerun the map, or derive again from its CSV (--from). Lattice units.
levels:
  taylor_green: 0.01
  poiseuille: 0.01
  float32: 0.01
  spheres: 0.02
  residual: 0.05
  resolved_force: 0.1
  lubrication: 0.01
  energy_gain: 0.001
  collision_share: 0.1
  residual_growth: 1.001
tau_speed:
  bgk:
  - tau: 0.5001
    stable_speed: 0.05
    accurate_speed: 0.0
  - tau: 0.5005
    stable_speed: 0.15
    accurate_speed: 0.0
  - tau: 0.501
    stable_speed: 0.15
    accurate_speed: 0.0
  - tau: 0.505
    stable_speed: 0.25
    accurate_speed: 0.1
  - tau: 0.51
    stable_speed: 0.25
    accurate_speed: 0.1
  - tau: 0.55
    stable_speed: 0.25
    accurate_speed: 0.1
  - tau: 0.8
    stable_speed: 0.25
    accurate_speed: 0.15
  - tau: 1.0
    stable_speed: 0.25
    accurate_speed: 0.2
  - tau: 1.5
    stable_speed: 0.25
    accurate_speed: 0.2
  - tau: 2.0
    stable_speed: 0.25
    accurate_speed: 0.15
  trt:
  - tau: 0.5001
    stable_speed: 0.0
    accurate_speed: 0.0
  - tau: 0.5005
    stable_speed: 0.0
    accurate_speed: 0.0
  - tau: 0.501
    stable_speed: 0.02
    accurate_speed: 0.0
  - tau: 0.505
    stable_speed: 0.1
    accurate_speed: 0.02
  - tau: 0.51
    stable_speed: 0.2
    accurate_speed: 0.05
  - tau: 0.55
    stable_speed: 0.25
    accurate_speed: 0.1
  - tau: 0.8
    stable_speed: 0.25
    accurate_speed: 0.15
  - tau: 1.0
    stable_speed: 0.25
    accurate_speed: 0.2
  - tau: 1.5
    stable_speed: 0.25
    accurate_speed: 0.0
  - tau: 2.0
    stable_speed: 0.25
    accurate_speed: 0.0
spheres_tau_min: 0.505
bgk_wall_tau_max: 1.0
couette_speed_max: 0.29
couette_mass_drift_max: 2.220446049250313e-16
float32_speed_min: 1.0e-05
float32_error_max: 2.690632430635276e-06
density_ratio_min: 1.0
density_ratio_min_explicit: 10.0
density_ratio_min_no_internal_fluid: 1.0
sphere_speed_stable: 0.35
sphere_speed_accurate: 0.35
collision_overlaps: 1
collision_speed_max: 1.0
resolved_gap: 0.9900000000013547
resolved_gap_per_radius:
  3.0: 0.9900000000013547
  4.0: 0.8000000000007974
lubrication_stable: true
lubrication_crossing_speed: 0.1
eps_accurate_min: 1.0e-05
lubrication_error_max: 0.17190782540089133
restitution_min_without_v_elastic:
- friction: 0.0
  restitution: 0.5
- friction: 0.1
  restitution: 0.5
- friction: .inf
  restitution: 0.9
pour_energy_gain_max: 0.026696076612442235
pour_failures:
- 'e 0.5, mu inf, v_elastic 0: more than 100000 collisions in one step of 0.01 (collisions.max_per_step);
  inelastic collapse or a jammed bed'
- 'e 0.7, mu inf, v_elastic 0: more than 100000 collisions in one step of 0.01 (collisions.max_per_step);
  inelastic collapse or a jammed bed'
- 'e 0.8, mu inf, v_elastic 0: more than 100000 collisions in one step of 0.01 (collisions.max_per_step);
  inelastic collapse or a jammed bed'
forcing_unstable: []
forcing_growing: []
