# The dataset contract: every variable the solver writes and analysis reads, with its dimensions,
# units and long name, and the attributes a dataset carries. solver/contract/layout.py builds the
# variables from it (so the units and long names are written here and nowhere else) and checks a
# dataset against it (analysis checks what it opens). Lattice units inside the solver: grid
# spacing, time step and reference density are 1; bed datasets measure lengths in radii.
#
# A variable belongs to a group; a dataset has all of a group's variables or none:
#   fluid      every run
#   spheres    a scene with particles
#   bed        particle scenes with diagnostics.profiles (the sheared beds of the paper)
#   results    bed runs that completed: the paper's dimensionless numbers (solver/contract/measures.py)
#   stationarity  bed runs that completed: the averaging window's statistics and trends
#   halves     bed runs made before the stationarity group: its drifts by window halves
#   reaction   sphere runs made after 2026-12-17: what the forcing's force holds of the spheres' own velocity change
#   snapshots  diagnostics.snapshot_interval > 0
#   fields     output.fields: the final fluid fields
#   timing     every run: what the time loop cost
x-units:
  velocity: &V lattice spacings per time step
  length: &L lattice spacings
datasets:
  run:
    coordinates:
      time: {group: fluid, dims: [time], units: time steps, long_name: time}
      z: {group: fluid, dims: [z], units: *L, long_name: height of the cell centres above the bottom wall}
      component: {group: fluid, dims: [component], units: "1", long_name: vector component}
      particle: {group: spheres, dims: [particle], units: "1", long_name: sphere index}
      snapshot_time: {group: snapshots, dims: [snapshot_time], units: time steps, long_name: time of the fluid snapshots}
      x: {group: [snapshots, fields], dims: [x], units: *L, long_name: streamwise cell-centre position}
      y: {group: fields, dims: [y], units: *L, long_name: lateral cell-centre position}
    variables:
      ux_mean: {group: fluid, dims: [time, z], units: *V, long_name: x-y averaged streamwise fluid velocity}
      uy_mean: {group: fluid, dims: [time, z], units: *V, long_name: x-y averaged lateral fluid velocity}
      rho_mean: {group: fluid, dims: [time, z], units: lattice density units, long_name: x-y averaged fluid density}
      mass: {group: fluid, dims: [time], units: lattice mass units, long_name: total fluid mass}
      fluid_momentum: {group: fluid, dims: [time, component], units: lattice momentum units,
                       long_name: "total fluid momentum (sum of rho u over all cells, Guo's u)"}
      kinetic_energy: {group: fluid, dims: [time], units: lattice energy units, long_name: total fluid kinetic energy}
      u_max: {group: fluid, dims: [time], units: *V, long_name: largest fluid speed in the domain}
      wall_time: {group: timing, dims: [], units: s, long_name: wall-clock time of the time loop}
      mlups: {group: timing, dims: [], units: 1e6 cell updates per second, long_name: fluid update speed including sampling}
      position: {group: spheres, dims: [time, particle, component], units: *L, long_name: sphere centre}
      velocity: {group: spheres, dims: [time, particle, component], units: *V, long_name: sphere velocity}
      angular_velocity: {group: spheres, dims: [time, particle, component], units: radians per time step,
                         long_name: sphere angular velocity}
      force: {group: spheres, dims: [time, particle, component], units: lattice force units (rho = 1),
              long_name: hydrodynamic (immersed-boundary) force on the sphere over the last step}
      torque: {group: spheres, dims: [time, particle, component], units: lattice torque units (rho = 1),
               long_name: hydrodynamic (immersed-boundary) torque on the sphere over the last step}
      fixed: {group: spheres, dims: [particle], units: "1", long_name: 1 for a fixed sphere}
      kind: {group: spheres, dims: [particle], units: "1", long_name: "sphere kind: 0 fixed, 1 prescribed, 2 free"}
      no_slip_residual: {group: spheres, dims: [time], units: *V,
                         long_name: largest |U_s - U| at the surface points after forcing}
      velocity_change: {group: reaction, dims: [time, particle, component], units: *V,
                        long_name: "velocity change du of the last velocity update since the forcing before it (collisions and lubrication included): the forcing's force carries its reaction -m_virtual du"}
      collisions: {group: spheres, dims: [time], units: "1", long_name: hard-sphere collisions in the last step}
      ux_interstitial: {group: bed, dims: [time, z], units: *V,
                        long_name: x-y averaged streamwise liquid velocity over the cells outside the spheres}
      phi: {group: bed, dims: [time, z], units: "1", long_name: solids volume fraction of the cell layer}
      solids_flux: {group: bed, dims: [time, z], units: *V,
                    long_name: "solids flux phi u_px (sphere volume in the layer times u_px, per layer volume)"}
      phi_omega_y: {group: bed, dims: [time, z], units: radians per time step,
                    long_name: solids-volume-fraction weighted y-angular velocity phi omega_y}
      bed_height: {group: bed, dims: [time], units: *L, long_name: "bed height: mean centre height of the n_top highest spheres"}
      kp_mean: {group: bed, dims: [time], units: lattice spacings^2 per time step^2,
                long_name: "mean translational kinetic energy per unit mass of the mobile spheres, |u_p|^2 / 2"}
      gamma0: {group: results, dims: [], units: per time step,
               long_name: "overall shear rate: slope of the averaged interstitial profile above the bed"}
      Re: {group: results, dims: [], units: "1", long_name: particle Reynolds number Re = gamma0 a^2 / nu}
      theta: {group: results, dims: [], units: "1", long_name: Shields number theta = rho nu gamma0 / (g (rho_p - rho) 2a)}
      gamma0_t: {group: results, dims: [time], units: per time step,
                 long_name: "shear rate fitted to each sample's interstitial profile (same z range as gamma0)"}
      k_star: {group: results, dims: [time], units: "1",
               long_name: "mean particle kinetic energy <k_p*> = <|u_p|^2> / 2 / (a gamma0)^2 over all n_p spheres of the bed (Fig. 5)"}
      profile_residual: {group: results, dims: [], units: "1",
                         long_name: "rms deviation of the averaged interstitial profile from its line over the fit range, per gamma0 times the range (ours)"}
      # bed runs made before the stationarity group (its trends replace these drifts by halves)
      gamma0_drift: {group: halves, dims: [], units: "1",
                     long_name: "change of the fitted shear rate from the averaging window's first half to its second, per gamma0 (ours)"}
      bed_height_drift: {group: halves, dims: [], units: a,
                         long_name: "change of the bed height over the averaging window, linear fit (ours)"}
      k_star_drift: {group: halves, dims: [], units: "1",
                     long_name: "change of <k_p*> from the averaging window's first half to its second, per its window mean (ours)"}
      # the averaging window's statistics (solver/contract/stationarity.py, measures.development; ours)
      window_start_gamma0: {group: stationarity, dims: [], units: 1/gamma0, long_name: start of the averaging window}
      window_length_gamma0: {group: stationarity, dims: [], units: 1/gamma0, long_name: length of the averaging window}
      k_star_stderr: {group: stationarity, dims: [], units: "1",
                  long_name: "standard error of the window mean of <k_p*>, from blocks of at least twice its autocorrelation time"}
      k_star_tau: {group: stationarity, dims: [], units: time steps, long_name: "integrated autocorrelation time of <k_p*> over the window"}
      k_star_n_eff: {group: stationarity, dims: [], units: "1", long_name: "independent samples of <k_p*> in the window (samples / autocorrelation time)"}
      k_star_trend: {group: stationarity, dims: [], units: "1", long_name: "change of <k_p*> over the window by its least-squares trend, per its window mean"}
      k_star_trend_stderr: {group: stationarity, dims: [], units: "1", long_name: "standard error of k_star_trend"}
      flux_stderr: {group: stationarity, dims: [], units: "1",
                  long_name: "standard error of the window mean of the solids flux phi'/(gamma0 a^2), from blocks of at least twice its autocorrelation time"}
      flux_tau: {group: stationarity, dims: [], units: time steps, long_name: "integrated autocorrelation time of the solids flux phi'/(gamma0 a^2) over the window"}
      flux_n_eff: {group: stationarity, dims: [], units: "1", long_name: "independent samples of the solids flux phi'/(gamma0 a^2) in the window (samples / autocorrelation time)"}
      flux_trend: {group: stationarity, dims: [], units: "1", long_name: "change of the solids flux phi'/(gamma0 a^2) over the window by its least-squares trend, per its window mean or flux_floor"}
      flux_trend_stderr: {group: stationarity, dims: [], units: "1", long_name: "standard error of flux_trend"}
      gamma0_stderr: {group: stationarity, dims: [], units: per time step,
                  long_name: "standard error of the window mean of the fitted shear-rate series gamma0_t, from blocks of at least twice its autocorrelation time"}
      gamma0_tau: {group: stationarity, dims: [], units: time steps, long_name: "integrated autocorrelation time of the fitted shear-rate series gamma0_t over the window"}
      gamma0_n_eff: {group: stationarity, dims: [], units: "1", long_name: "independent samples of the fitted shear-rate series gamma0_t in the window (samples / autocorrelation time)"}
      gamma0_trend: {group: stationarity, dims: [], units: "1", long_name: "change of the fitted shear-rate series gamma0_t over the window by its least-squares trend, per gamma0"}
      gamma0_trend_stderr: {group: stationarity, dims: [], units: "1", long_name: "standard error of gamma0_trend"}
      bed_height_stderr: {group: stationarity, dims: [], units: a,
                  long_name: "standard error of the window mean of the bed height, from blocks of at least twice its autocorrelation time"}
      bed_height_tau: {group: stationarity, dims: [], units: time steps, long_name: "integrated autocorrelation time of the bed height over the window"}
      bed_height_n_eff: {group: stationarity, dims: [], units: "1", long_name: "independent samples of the bed height in the window (samples / autocorrelation time)"}
      bed_height_trend: {group: stationarity, dims: [], units: a, long_name: "change of the bed height over the window by its least-squares trend"}
      bed_height_trend_stderr: {group: stationarity, dims: [], units: a, long_name: "standard error of bed_height_trend"}
      snapshot_pressure: {group: snapshots, dims: [snapshot_time, z, x], units: lattice pressure units,
                          long_name: fluid pressure c_s^2 (rho - 1) on the mid y-plane}
      snapshot_velocity: {group: snapshots, dims: [snapshot_time, component, z, x], units: *V,
                          long_name: fluid velocity on the mid y-plane}
      snapshot_y: {group: snapshots, dims: [], units: *L, long_name: y of the snapshot plane}
      rho: {group: fields, dims: [z, y, x], units: lattice density units, long_name: fluid density at the final time}
      ux: {group: fields, dims: [z, y, x], units: *V, long_name: fluid velocity x-component at the final time}
      uy: {group: fields, dims: [z, y, x], units: *V, long_name: fluid velocity y-component at the final time}
      uz: {group: fields, dims: [z, y, x], units: *V, long_name: fluid velocity z-component at the final time}
    attributes:
      fluid: [title, scene, status, steps_done, models, nu, tau, tau_minus, magic, collision, dtype, H,
              conventions, solver_version, git_revision]
      spheres: [a, a_g, density_ratio, ibm_points_per_sphere]
      reaction: [m_virtual]
      results: [average_from, shear_fit_z, developed, not_developed_because]
      # written by `python -m solver case` only
      case: [case, profile, bed, theta_target, Re_target]
  bed:
    coordinates:
      sphere: {group: bed, dims: [sphere], units: "1", long_name: sphere index}
    variables:
      x: {group: bed, dims: [sphere], units: a, long_name: streamwise centre position}
      y: {group: bed, dims: [sphere], units: a, long_name: lateral centre position}
      z: {group: bed, dims: [sphere], units: a, long_name: centre height above the bottom wall}
      fixed: {group: bed, dims: [sphere], units: "1", long_name: 1 for spheres glued to the bottom wall}
    attributes:
      bed: [title, length_unit, L_over_a, W_over_a, n_fixed, n_mobile, seed, config, sigma, bed_height, z_rms,
            phi, phi_envelope, pour_time, pour_collisions, min_gap, solver_version, git_revision]
