# Tolerances of the regeneration checks (tests/regeneration/test_numbers.py): the relative
# difference |ours - paper| / paper allowed per published quantity and profile, with the reason.
# The paper puts the spread between bed realizations at about 15% for the kinetic energy (B vs
# B2, Fig. 6); a profile adds its own error: `quick` runs 6/gamma instead of 300/gamma at a = 3
# (the bed is not stationary and the kinetic energy still grows), `smoke` 1/gamma.
Re:
  paper: 0.10
  quick: 0.15
  smoke: 0.30
  reason: gamma0 is fitted above a bed whose height varies between realizations (B, B+, B- differ by 10%)
theta:
  paper: 0.10
  quick: 0.15
  smoke: 0.30
  reason: as Re (theta is proportional to the measured gamma0)
k_star_mean:
  paper: 0.35
  quick: 0.95
  smoke: null
  reason: >
    15% between bed realizations (Fig. 6), twice for two runs. quick and smoke runs end (6/gamma, 1/gamma)
    before the bed moves as it will (measured at quick: 3-36% of the paper's k*), so there the check only
    catches values above twice the paper's
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
k_star_std:
  paper: 0.35
  quick: 0.95
  smoke: null
  reason: as k_star_mean
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
total_k_star_mean:
  paper: 0.35
  quick: 0.95
  smoke: null
  reason: as k_star_mean
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
total_k_star_rms:
  paper: 0.35
  quick: 0.95
  smoke: null
  reason: as k_star_mean
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
solids_flow_rate:
  paper: 0.30
  quick: 0.9
  smoke: null
  reason: the flux follows the mobile top layer, as variable as the kinetic energy
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
z_rms:
  paper: 0.20
  quick: 0.30
  smoke: 0.40
  reason: the roughness of a 44-sphere top layer varies by ~20% between the paper's beds (0.47-0.57)
mean_ux_over_Us:
  paper: 0.30
  quick: 0.9
  smoke: null
  reason: the mean of a wide PDF over few moving spheres; the paper itself quotes 0.31 against the experiment's 0.32
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
halving_cutoff_lowers_mean_by:
  paper: 0.5
  quick: 0.95
  smoke: null
  reason: >
    a difference of two means of the same PDF. At quick and smoke the runs end (6/gamma, 1/gamma)
    before the bed moves: most mobile spheres creep at velocities near the cut-off (0.02 U_s), so
    halving it admits many more of them and lowers the mean by about twice the paper's 20%
    (measured at quick: 42%); there the check only catches a mean that the cut-off dominates
    entirely (a drop above 60%)
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
flux_ratio_theta_0p8_Re_0p37_over_Re_0p04:
  paper: 0.5
  quick: 0.95
  smoke: null
  reason: a ratio of two fluxes, each as variable as solids_flow_rate
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
critical_theta_low:
  paper: 0.01
  quick: 0.5
  smoke: null
  reason: at paper fidelity the transition must fall in the same interval of the sweep's theta values
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
critical_theta_high:
  paper: 0.01
  quick: 0.5
  smoke: null
  reason: as critical_theta_low
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
P_Fz_gt_1_max_theta_le_0p1:
  paper: 0.0
  quick: 0.0
  smoke: null
  reason: the paper's statement as a bound (config/analysis.yaml, exceedance.practically_zero), no slack
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
P_Fz_gt_1_min_theta_ge_0p15:
  paper: 0.0
  quick: 0.0
  smoke: null
  reason: as P_Fz_gt_1_max_theta_le_0p1
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
P_Fx_gt_1_min_theta_ge_0p1:
  paper: 0.0
  quick: 0.0
  smoke: null
  reason: as P_Fz_gt_1_max_theta_le_0p1
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
