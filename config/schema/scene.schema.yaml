# JSON Schema (draft 2020-12, written as YAML) of a scene: the complete description of one
# simulation. Every key is validated before anything runs; `default` values are filled in.
# All quantities are in lattice units (grid spacing, time step and reference density = 1).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: scene
type: object
additionalProperties: false
required: [name, domain, fluid, run]
properties:
  name:
    type: string
    description: short identifier of the scene
  description:
    type: string
    default: ""
  domain:
    type: object
    additionalProperties: false
    required: [nx, ny, nz]
    description: lattice size in cells; x streamwise, y lateral (both periodic), z vertical
    properties:
      nx: {type: integer, minimum: 1, maximum: 4096, description: cells in x}
      ny: {type: integer, minimum: 1, maximum: 4096, description: cells in y}
      nz: {type: integer, minimum: 2, maximum: 4096, description: cells in z}
  boundaries:
    type: object
    additionalProperties: false
    default: {}
    properties:
      z:
        enum: [walls, periodic]
        default: walls
        description: "walls: halfway bounce-back at z = 0 and z = nz; periodic: no walls"
  walls:
    type: object
    additionalProperties: false
    default: {}
    description: tangential wall velocities (x, y); walls never move normal to themselves
    properties:
      bottom:
        type: object
        additionalProperties: false
        default: {}
        properties:
          velocity: {type: array, items: {type: number}, minItems: 2, maxItems: 2, default: [0.0, 0.0]}
      top:
        type: object
        additionalProperties: false
        default: {}
        properties:
          velocity: {type: array, items: {type: number}, minItems: 2, maxItems: 2, default: [0.0, 0.0]}
  fluid:
    type: object
    additionalProperties: false
    required: [nu]
    properties:
      nu:
        type: number
        exclusiveMinimum: 0
        description: kinematic viscosity; tau = 3 nu + 1/2 must exceed limits.tau_min
      collision:
        enum: [trt, bgk]
        default: trt
      magic:
        type: number
        exclusiveMinimum: 0
        default: 0.1875
        description: TRT magic parameter Lambda (3/16 puts halfway bounce-back walls exactly half-way)
      dtype:
        enum: [float64, float32]
        default: float64
  body_force:
    type: array
    items: {type: number}
    minItems: 3
    maxItems: 3
    default: [0.0, 0.0, 0.0]
    description: uniform body-force density (fx, fy, fz)
  initial:
    type: object
    additionalProperties: false
    default: {}
    properties:
      kind:
        enum: [rest, taylor_green, random, shear]
        default: rest
        description: "rest: rho = 1, u = 0; taylor_green: the 2-D vortex in the x-z plane; random: density noise (for conservation tests); shear: the linear profile between the walls' velocities"
      amplitude:
        type: number
        minimum: 0
        default: 0.0
        description: velocity amplitude (taylor_green) or relative density noise (random)
      seed: {type: integer, minimum: 0, default: 0}
  run:
    type: object
    additionalProperties: false
    required: [steps]
    properties:
      steps: {type: integer, minimum: 0, maximum: 1000000000, description: time steps to run}
      shear_rate_nominal:
        type: number
        minimum: 0
        default: 0.0
        description: nominal shear rate, for the progress bar's time in units of 1/gamma (0 for none)
      backend:
        enum: [cpu, cuda]
        default: cpu
        description: >
          where the fluid and the immersed boundary are computed (solver/backends/): cpu (numba on
          the host's cores) or cuda (numba-cuda on an NVIDIA GPU; refused where none is found)
  output:
    type: object
    additionalProperties: false
    default: {}
    properties:
      interval:
        type: integer
        minimum: 1
        default: 100
        description: steps between samples of the time series (profiles, mass, energy)
      fields:
        type: boolean
        default: false
        description: also store the final density and velocity fields
  particles:
    type: object
    additionalProperties: false
    required: [radius]
    description: >
      rigid spheres coupled to the fluid by the immersed boundary (solver/ibm.py), listed in
      `spheres` or read from a bed dataset (`bed`), exactly one of the two. A scene without
      this section has no spheres and allocates nothing for them.
    properties:
      radius:
        type: number
        exclusiveMinimum: 0
        description: hydrodynamic radius a; the input radius a_g comes from config/calibration.yaml
      density_ratio:
        type: number
        exclusiveMinimum: 0
        default: 4.0
        description: rho_p / rho of the free spheres; free spheres need at least the measured envelope's density_ratio_min (config/envelope.yaml)
      gravity:
        type: array
        items: {type: number}
        minItems: 3
        maxItems: 3
        default: [0.0, 0.0, 0.0]
        description: gravitational acceleration g; a free sphere feels its net weight (rho_p - rho) V g
      balance_weight:
        type: boolean
        default: false
        description: >
          apply to the fluid the uniform body force that balances the spheres' net weight (the
          mean pressure gradient a fully periodic box needs, or it accelerates as a whole)
      ibm:
        type: object
        additionalProperties: false
        default: {}
        properties:
          kernel:
            enum: [roma3, peskin4]
            default: roma3
            description: regularized delta kernel (3-point Roma et al. 1999, 4-point Peskin 2002)
          spacing:
            type: number
            minimum: 0.3
            maximum: 1.5
            default: 0.7
            description: surface-point spacing in lattice spacings (the paper uses 0.7)
          iterations:
            type: integer
            minimum: 1
            maximum: 20
            default: 3
            description: direct-forcing iterations per step (the calibration table is made with 3)
          scaling:
            enum: [none, row_sum]
            default: none
            description: >
              none: each correction is 2 rho (U_s - U); row_sum: it is scaled per point by
              fraction / (M 1)_L, the row sum of the spread-then-interpolate operator (solver/ibm.py)
          fraction:
            type: number
            exclusiveMinimum: 0
            maximum: 1
            default: 0.9
            description: >
              the fraction of the row-sum-scaled correction applied per pass (row_sum scaling only;
              at 1 the smooth error mode is marginally damped across time steps)
      bed:
        type: object
        additionalProperties: false
        required: [path]
        description: a bed dataset of `python -m solver bed` (positions in radii, fixed flags); its mobile spheres are free
        properties:
          path: {type: string, description: netCDF file of the bed}
      collisions:
        type: object
        additionalProperties: false
        default: {enabled: false}
        description: event-driven hard-sphere collisions between free spheres, fixed spheres and walls (solver/particles/advance.py)
        properties:
          enabled: {type: boolean, default: false}
          restitution: {type: number, minimum: 0, maximum: 1, default: 1.0, description: normal restitution e}
          friction: {type: number, minimum: 0, default: 0.1, x-infinite: true, description: "friction mu (.inf: always sticking)"}
          v_elastic:
            type: number
            minimum: 0
            default: 0.0
            description: impacts slower than this are elastic (inelastic-collapse remedy; lattice units)
          max_per_step: {type: integer, minimum: 1, default: 1000000, description: collision budget of one step}
      lubrication:
        type: object
        additionalProperties: false
        default: {enabled: false}
        description: radial Nguyen-Ladd lubrication (paper Eq. (5); solver/particles/lubrication.py)
        properties:
          enabled: {type: boolean, default: false}
          delta: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2, description: cutoff gap, in radii}
          eps: {type: number, exclusiveMinimum: 0, default: 2.0e-4, description: saturation gap, in radii}
          list_skin: {type: number, minimum: 0, maximum: 2, default: 0.3, description: "margin of the pair list kept across steps, in radii: built again when a centre has moved 0.45 of it (0: built every step); the pairs, and every bit of a run, do not depend on it (solver/particles/neighbours.py::KeptPairs)"}
      spheres:
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [position]
          properties:
            kind:
              enum: [free, fixed, prescribed]
              default: free
              description: "free: Newton-Euler under fluid force, torque and net weight; fixed: at rest; prescribed: moves with the given velocities"
            position: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: centre (x, y, z)}
            velocity: {type: array, items: {type: number}, minItems: 3, maxItems: 3, default: [0.0, 0.0, 0.0]}
            angular_velocity: {type: array, items: {type: number}, minItems: 3, maxItems: 3, default: [0.0, 0.0, 0.0]}
  diagnostics:
    type: object
    additionalProperties: false
    default: {}
    description: what a scene with spheres records besides the sphere time series (every output.interval steps)
    properties:
      profiles:
        type: boolean
        default: false
        description: z-profiles of interstitial u_x, solids fraction, solids flux and phi-weighted omega_y
      average_from:
        type: integer
        minimum: 0
        default: 0
        description: first step of the time average of the profiles (and of the shear-rate fit)
      fit_above_bed:
        type: number
        minimum: 0
        default: 2.0
        description: the shear-rate fit starts this many radii above the bed's top (bed height + a)
      fit_below_top:
        type: number
        minimum: 0
        default: 1.0
        description: ... and ends this many radii below the top wall
      n_top: {type: integer, minimum: 1, default: 44, description: spheres that define the bed height}
      developed:
        type: object
        additionalProperties: false
        default: {}
        description: >
          the criterion (ours; the paper gives none) that the flow above the bed was developed and
          the bed stationary over the averaging window: a run that exceeds any of these limits is
          recorded as not developed (dataset attribute `developed`, flagged in numbers.csv)
        properties:
          profile_residual:
            type: number
            exclusiveMinimum: 0
            default: 0.02
            description: >
              rms deviation of the averaged interstitial profile from its fitted line over the fit
              range, per gamma0 times the range's height (a developed Couette layer is linear)
          gamma0_trend:
            type: number
            exclusiveMinimum: 0
            default: 0.1
            description: >
              change of the fitted shear rate over the window (its least-squares trend times the
              window's length), per gamma0
          bed_height_trend:
            type: number
            exclusiveMinimum: 0
            default: 0.1
            description: change of the bed height over the window (least-squares trend), in radii
          k_star_trend:
            type: number
            exclusiveMinimum: 0
            default: 0.5
            description: >
              change of <k_p*> over the window (least-squares trend times the window's length),
              per its mean over the window: a k* growing linearly from zero since the start of
              the run gives 2/3 when the window is the run's second half
          flux_trend:
            type: number
            exclusiveMinimum: 0
            default: 0.5
            description: >
              change of the solids flux phi'/(gamma0 a^2) over the window (least-squares trend),
              per its window mean or per flux_floor, whichever is larger
          flux_floor:
            type: number
            exclusiveMinimum: 0
            default: 3.3e-3
            description: >
              the flux below which a change is measured against this floor instead of the mean (the
              onset threshold of config/analysis.yaml): a near-immobile bed's relative change of a
              near-zero flux is no drift
          sigmas:
            type: number
            exclusiveMinimum: 0
            default: 2.0
            description: >
              a drift counts only when it is also beyond this many of its standard errors (the
              trend's, with the residuals' autocorrelation time: solver/contract/stationarity.py)
          n_eff_min:
            type: number
            minimum: 0
            default: 10.0
            description: >
              the fewest independent samples (window samples over their integrated
              autocorrelation time) of <k_p*> and of the flux for a window to average them
          start_min_gamma0:
            type: number
            minimum: 0
            default: 95.0
            description: >
              the window starts no earlier than this, in 1/gamma0: the paper's "starting at
              t = 100/gamma" (Sec. IV A), less 5% because a profile sets its window in the nominal
              1/gamma and gamma0 departs from that by a few percent
          window_min_gamma0:
            type: number
            minimum: 0
            default: 95.0
            description: the window lasts at least this, in 1/gamma0 (the paper's "until (at least) 200/gamma", less 5%)
      snapshot_interval:
        type: integer
        minimum: 0
        default: 0
        description: steps between fluid snapshots (pressure, velocity) on the mid y-plane; 0 for none
  checkpoint:
    type: object
    additionalProperties: false
    default: {}
    properties:
      interval:
        type: integer
        minimum: 0
        default: 0
        description: steps between checkpoints (0 for none); a multiple of output.interval
      keep_final:
        type: boolean
        default: false
        description: >
          keep the state at the run's end in the checkpoint file (it is removed otherwise), so that
          the same command with a larger run.steps extends the run from there instead of starting
          again; needs checkpoint.interval > 0 and run.steps a multiple of output.interval
  limits:
    type: object
    additionalProperties: false
    default: {}
    properties:
      mach_max:
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        default: 0.3
        description: largest Mach number a scene may be expected to reach (refused above)
      mach_abort:
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
        default: 0.5
        description: a run stops as unstable once any cell exceeds this Mach number
      tau_min:
        type: number
        exclusiveMinimum: 0.5
        default: 0.505
        description: smallest relaxation time accepted (tau -> 1/2 is unstable)
      check_interval:
        type: integer
        minimum: 1
        default: 100
        description: steps between stability checks
      envelope:
        enum: [enforce, warn]
        default: enforce
        description: >
          enforce: a scene outside the measured stability envelope (config/envelope.yaml, from the
          stability map) is refused; warn: it is only warned about (for probing an edge on purpose)
