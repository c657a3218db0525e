# Tolerances of the regeneration checks (tests/regeneration/judge.py, test_numbers.py): per
# published quantity and profile, the relative difference |ours - paper| / paper allowed (for
# the P rows, the absolute slack on the paper's bound), with the reason. null: the profile
# cannot support the number (`unsupported` says why, with what was measured); it is then not
# judged there. Every tolerance is below 1, so that a zero, doubled or sign-flipped number fails
# (tests/regeneration/test_judge.py). Measured at quick: the regenerated quick run of
# 2026-12-15 (41 of its 52 runs; numbers.csv and the closing note of that stop). The paper's own
# spread between bed realizations: 15% in <k_p*> (B vs B2, Fig. 6), 20% in z_rms (0.47-0.57).
# steady (the stationary rung, book/measured/steady/): {spread, sigmas} = the paper's spread
# between realizations plus that many standard errors of our window mean (judge.py); a row is
# judged when the folder holds every run it needs (numbers.csv `needs`). `disagrees` lists, per
# profile and case, a stationary number measured outside its tolerance: its check is a strict
# expected failure whose reason is the measurement, so that a fix shows as an unexpected pass.
Re:
  paper: 0.10
  steady: {spread: 0.10, sigmas: 2}   # the paper's B, B+, B- differ by 10%; plus 2 of our standard errors
  quick: 0.10
  smoke: 0.30
  reason: >
    gamma0 is fitted above a bed whose height varies between realizations (the paper's B, B+, B-
    differ by 10%); measured at quick: within 4.4% for A, B, C, B+ and 7.7% for B-, whose paper
    value (0.131) comes from a thinner bed under the same wall speed while our B- moves the top
    wall with the layer
theta:
  paper: 0.10
  steady: {spread: 0.10, sigmas: 2}
  quick: 0.10
  smoke: 0.30
  reason: as Re (theta is proportional to the measured gamma0); measured at quick within 1.4% (A, B, C, B+) and 7.6% (B-)
k_star_mean:
  paper: 0.35
  steady: {spread: 0.15, sigmas: 2}   # B against B2 in the paper (Fig. 6): 15%; plus 2 of our standard errors
  quick: null
  smoke: null
  reason: 15% between bed realizations (Fig. 6), twice for two runs
  disagrees:
    steady:
      B2: "case B2 at steady (a = 3, to 300/gamma0, window 100-300/gamma0, developed by the criterion: k* trend -0.20 +- 0.45, flux trend +0.02 +- 0.29, n_eff 58 and 27): <k*> 3.23e-4 +- 0.38e-4 against the paper's 5.52e-4 (-41%; tolerance 15% + 2 s.e. = 29%); case B at the same rung 4.93e-4 +- 0.47e-4 (-24%, to 303/gamma0, window 101-303/gamma0): our two realizations differ by 34% (B2/B 0.66), the paper's by 15% (0.85)"
    steady_a4:
      B: "case B at steady_a4 (a = 4, to 200/gamma0, window 100-200/gamma0, developed by the criterion: k* trend -0.09 +- 0.48, flux trend -0.33 +- 0.18, n_eff 54 and 35): <k*> 3.56e-4 +- 0.57e-4 against the paper's 6.48e-4 (-45%; tolerance 33%), further from the paper than a = 3 (steady: 4.93e-4 over 101-303/gamma0, 5.0e-4 over 100-200/gamma0)"
      B2: "case B2 at steady_a4 (a = 4, to 202.9/gamma0, window 101.5-202.9/gamma0, developed by the criterion: k* trend +0.72 +- 0.46, flux trend +0.45 +- 0.16, n_eff 29 and 23): <k*> 3.36e-4 +- 0.47e-4 against the paper's 5.52e-4 (-39%; tolerance 32%), as at a = 3 (steady: 3.23e-4, -41%); B at a = 4 3.56e-4: our two realizations agree at a = 4 (B2/B 0.94), where at a = 3 they differ by 34%"
  unsupported: >
    a quick run ends while the bed's k* still grows (k_star_drift 0.8-1.1 over the window in every
    Re 0.12 run, limit 0.25): measured 30% (B) and 11% (B2) of the paper's
k_star_std:
  paper: 0.35
  steady: {spread: 0.15, sigmas: 0}   # the paper's realizations differ by 1% in RMS; ours has no standard error, so the mean's spread
  quick: null
  smoke: null
  reason: as k_star_mean
  disagrees:
    steady:
      B2: "case B2 at steady (a = 3, window 100-300/gamma0, developed): RMS of k* 3.21e-4 against the paper's 5.13e-4 (-37%; tolerance 15%); case B 4.51e-4 (-13%)"
    steady_a4:
      B: "case B at steady_a4 (a = 4, to 200/gamma0, window 100-200/gamma0, developed by the criterion: k* trend -0.09 +- 0.48, flux trend -0.33 +- 0.18, n_eff 54 and 35): RMS of k* 3.64e-4 against the paper's 5.19e-4 (-30%; tolerance 15%); a = 3 (steady) 4.51e-4 (-13%)"
      B2: "case B2 at steady_a4 (a = 4, to 202.9/gamma0, window 101.5-202.9/gamma0, developed): RMS of k* 2.89e-4 against the paper's 5.13e-4 (-44%; tolerance 15%); a = 3 (steady) 3.21e-4 (-37%)"
  unsupported: as k_star_mean (measured 22% and 1% of the paper's)
total_k_star_mean:
  paper: 0.35
  steady: {spread: 0.15, sigmas: 2}
  quick: null
  smoke: null
  reason: as k_star_mean
  disagrees:
    steady:
      B_minus: "case B- at steady (a = 3, to 202/gamma0, window 101-202/gamma0) is not developed: k* trend +1.63 +- 0.60, flux trend +0.88 +- 0.33 of their means (limit 0.5), n_eff 9.9 and 9.7 (at least 10); by 20/gamma0 blocks its flux is 0.027-0.036 over 20-100/gamma0 (ours), falls to 0.010 at 120-140 and climbs back to 0.029 at 180-200 (a lull inside the window): n_p <k*> 0.144 +- 0.031 against the paper's 0.290 (-50%; tolerance 15% + 2 s.e. = 36%)"
      B_plus: "case B+ at steady (a = 3, to 202/gamma0, window 101-202/gamma0, developed by the criterion: k* trend -0.60 +- 0.39, flux trend -0.00 +- 0.33, n_eff 46 and 22): n_p <k*> 0.085 +- 0.011 against the paper's 0.168 (-50%; tolerance 15% + 2 s.e. = 28%); B at the same rung 25% low, B- 50% low"
    steady_a4:
      B: "case B at steady_a4 (a = 4, to 200/gamma0, window 100-200/gamma0, developed by the criterion: k* trend -0.09 +- 0.48, flux trend -0.33 +- 0.18, n_eff 54 and 35): n_p <k*> 0.102 +- 0.016 against the paper's 0.185 (-45%; tolerance 33%); a = 3 (steady) 0.141 (-24%)"
  unsupported: as k_star_mean (measured 11-30% of the paper's for B-, B, B+)
total_k_star_rms:
  paper: 0.35
  steady: {spread: 0.15, sigmas: 0}
  quick: null
  smoke: null
  reason: as k_star_mean
  disagrees:
    steady:
      B_minus: "case B- at steady (a = 3, to 202/gamma0, window 101-202/gamma0) is not developed: k* trend +1.63 +- 0.60, flux trend +0.88 +- 0.33 of their means (limit 0.5), n_eff 9.9 and 9.7 (at least 10); by 20/gamma0 blocks its flux is 0.027-0.036 over 20-100/gamma0 (ours), falls to 0.010 at 120-140 and climbs back to 0.029 at 180-200 (a lull inside the window): RMS of n_p k* 0.123 against the paper's 0.148 (-17%; tolerance 15%)"
      B_plus: "case B+ at steady (a = 3, to 202/gamma0, window 101-202/gamma0, developed by the criterion: k* trend -0.60 +- 0.39, flux trend -0.00 +- 0.33, n_eff 46 and 22): RMS of n_p k* 0.072 against the paper's 0.158 (-55%; tolerance 15%)"
    steady_a4:
      B: "case B at steady_a4 (a = 4, to 200/gamma0, window 100-200/gamma0, developed by the criterion: k* trend -0.09 +- 0.48, flux trend -0.33 +- 0.18, n_eff 54 and 35): RMS of n_p k* 0.104 against the paper's 0.148 (-30%; tolerance 15%); a = 3 (steady) 0.129 (-13%)"
  unsupported: as k_star_mean (measured 8-22% of the paper's)
solids_flow_rate:
  paper: 0.30
  steady: {spread: 0.20, sigmas: 2}   # the paper's B+, B, B- fluxes 0.0348, 0.0326, 0.0395: 20% apart; plus 2 standard errors
  quick: 0.6
  smoke: null
  reason: >
    the flux follows the mobile top layer, as variable as the kinetic energy; measured at quick:
    28% (B), 38% (B+) and 51% (B-) low, from beds that have not settled (creep and entrainment of a
    fresh bed, 6.7/gamma0 into the run)
  disagrees:
    steady:
      B: "case B at steady (a = 3, to 303/gamma0, window 101-303/gamma0, developed by the criterion: flux trend -0.07 +- 0.22, n_eff 38): phi' 0.0203 +- 0.0011 against the paper's 0.0326 (-38%; tolerance 20% + 2 s.e. = 27%); over 100-200/gamma0 (the paper's minimum) 0.0218 +- 0.0011 (-33%)"
      B_minus: "case B- at steady (a = 3, to 202/gamma0, window 101-202/gamma0) is not developed: k* trend +1.63 +- 0.60, flux trend +0.88 +- 0.33 of their means (limit 0.5), n_eff 9.9 and 9.7 (at least 10); by 20/gamma0 blocks its flux is 0.027-0.036 over 20-100/gamma0 (ours), falls to 0.010 at 120-140 and climbs back to 0.029 at 180-200 (a lull inside the window): phi' 0.0200 +- 0.0027 against the paper's 0.0395 (-49%; tolerance 20% + 2 s.e. = 34%)"
      B_plus: "case B+ at steady (a = 3, to 202/gamma0, window 101-202/gamma0, developed by the criterion: k* trend -0.60 +- 0.39, flux trend -0.00 +- 0.33, n_eff 46 and 22): phi' 0.0148 +- 0.0017 against the paper's 0.0348 (-57%; tolerance 20% + 2 s.e. = 30%); by 20/gamma0 blocks 0.024 at 0-20 (ours) and 0.0095-0.0195 over the window; B 38% low, B- 49% low at the same rung"
    steady_a4:
      B: "case B at steady_a4 (a = 4, to 200/gamma0, window 100-200/gamma0, developed by the criterion: k* trend -0.09 +- 0.48, flux trend -0.33 +- 0.18, n_eff 54 and 35): phi' 0.0202 +- 0.0016 against the paper's 0.0326 (-38%; tolerance 30%), the flux of a = 3 (steady: 0.0203 +- 0.0011 over 101-303/gamma0, 0.0218 over 100-200/gamma0): resolution does not close the gap"
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
z_rms:
  paper: 0.20
  steady: {spread: 0.20, sigmas: 0}   # the paper's beds 0.47-0.57
  quick: 0.20
  smoke: 0.40
  reason: >
    the roughness of a 44-sphere top layer varies by ~20% between the paper's beds (0.47-0.57);
    measured at quick: -1% (B), +3.5% (B+), -14% (B-)
mean_ux_over_Us:
  paper: 0.30
  steady: {spread: 0.30, sigmas: 0}
  quick: null
  smoke: null
  reason: the mean of a wide PDF over few moving spheres; the paper itself quotes 0.31 against the experiment's 0.32
  disagrees:
    steady:
      S_Re0p12_rr4_th0p15: "the Shields run theta 0.15 at steady (a = 3, Re 0.119, theta 0.148, to 201.7/gamma0, window 100.8-201.7/gamma0) is not developed: the bed comes to rest inside the window (k* trend -3.7 +- 1.1, flux trend -2.4 +- 0.6 of their means, limit 0.5; flux by 20/gamma0 blocks 0.019 at 0-20, 0.008 at 100-120, 0.0016 at 140-160, 0.0000 at 160-180, bed height 9.20a -> 9.14a), so few spheres are left above the cut-off: mean u_x/U_s of the spheres above the cut-off 0.085 against the paper's 0.31 (-73%; tolerance 30%)"
  unsupported: >
    at quick the spheres above the cut-off are mostly creeping ones of a bed still setting
    (measured 0.051 U_s against the paper's 0.31, k_star_drift 1.1)
halving_cutoff_lowers_mean_by:
  paper: 0.5
  steady: {spread: 0.5, sigmas: 0}
  quick: null
  smoke: null
  reason: a difference of two means of the same PDF
  disagrees:
    steady:
      S_Re0p12_rr4_th0p15: "the Shields run theta 0.15 at steady (a = 3, Re 0.119, theta 0.148, to 201.7/gamma0, window 100.8-201.7/gamma0) is not developed: the bed comes to rest inside the window (k* trend -3.7 +- 1.1, flux trend -2.4 +- 0.6 of their means, limit 0.5; flux by 20/gamma0 blocks 0.019 at 0-20, 0.008 at 100-120, 0.0016 at 140-160, 0.0000 at 160-180, bed height 9.20a -> 9.14a), so few spheres are left above the cut-off: halving the cut-off lowers the mean by 39% against the paper's 20% (+94%; tolerance 50%)"
  unsupported: as mean_ux_over_Us (halving the cut-off lowers the quick mean by 42%, the paper's 20%)
flux_ratio_theta_0p8_Re_0p37_over_Re_0p04:
  paper: 0.5
  steady: {spread: 0.5, sigmas: 0}
  quick: null
  smoke: null
  reason: a ratio of two fluxes, each as variable as solids_flow_rate
  unsupported: >
    at quick the Re 0.04 run lasts 6/gamma0 and the Re 0.37 run 17/gamma0, neither with a
    stationary bed: measured ratio 1.35 against the paper's 5
critical_theta_low:
  paper: 0.01
  steady: 0.01
  quick: null
  smoke: null
  reason: at paper fidelity the transition must fall in the same interval of the sweep's theta values
  unsupported: >
    every quick sweep is mobile from its first run (theta 0.05) on: the creep flux of a bed that has
    not settled (0.009 at theta 0.05, 0.015 at 0.10, Re 0.12) is 3-5 times the mobility threshold
critical_theta_high:
  paper: 0.01
  steady: 0.01
  quick: null
  smoke: null
  reason: as critical_theta_low
  disagrees:
    steady:
      "sweep Re 0.12, density ratio 4": "the Re 0.12, density ratio 4 sweep at steady (a = 3, one bed, all eight runs, 202-308/gamma0, windows from 100/gamma0) gives (0.10, 0.20) from its five developed runs against the paper's (0.10, 0.15): its lower end is the paper's, its upper one a grid step above: theta 0.05 at rest (phi' -0.0004 +- 0.0004), 0.10 (A, to 303/gamma0) at rest (0.0003 +- 0.0003, no top sphere moved 2a), 0.20 (B) 0.020, 0.30 0.046, 0.42 (C) 0.081; the same at a third and at three times the flux threshold 3.3e-3 (ours). Left out as not developed: theta 0.15, whose bed comes to rest inside its window (flux trend -2.8 +- 0.6 of its mean, limit 0.5; phi' 0.0026), and theta 0.64 and 0.8, whose beds still swell and whose flux still rises (bed height trends 0.10 and 0.16; phi' 0.178 and 0.251). From all eight (not stationary) (0.15, 0.20); top spheres moving > 2a 0%, 0%, 2%, 34%, 50%, 91%, 100%, 100%"
  unsupported: as critical_theta_low
P_Fz_gt_1_max_theta_le_0p1:
  paper: 0.0
  steady: 0.0
  quick: 0.0
  smoke: null
  reason: the paper's statement as a bound (config/analysis.yaml, exceedance.practically_zero), no slack; measured at quick 0
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
P_Fz_gt_1_min_theta_ge_0p15:
  paper: 0.0
  steady: 0.0
  quick: null
  smoke: null
  reason: as P_Fz_gt_1_max_theta_le_0p1
  disagrees:
    steady:
      "sweep Re 0.12, density ratio 4": "at steady (a = 3) the theta 0.15 run's bed comes to rest inside its window (not developed; 2% of the top 44 spheres moved more than 2a): its resolved vertical force never exceeds the net weight, P(F_z* > 1) = 0 against the paper's \"significant for theta >= 0.15\" (read as >= 0.01); above it P(F_z* > 1) is 3.3% at theta 0.3, 10% at 0.42, 20% at 0.64 and 28% at 0.8, 1.4% at 0.20 (B)"
  unsupported: >
    at quick P(F_z* > 1) is 0 at theta 0.15 and 0.20 and reaches 0.01 only at 0.64 (measured;
    the top-layer force PDFs of beds that have not settled)
P_Fx_gt_1_min_theta_ge_0p1:
  paper: 0.0
  steady: 0.0
  quick: 0.0
  smoke: null
  reason: as P_Fz_gt_1_max_theta_le_0p1; measured at quick 0.011 at theta 0.10, 0.05-0.65 above
  disagrees:
    steady:
      "sweep Re 0.12, density ratio 4": "at steady (a = 3) case A (theta 0.10, to 303/gamma0, developed: a bed at rest over its window, phi' 0.0003 +- 0.0003, no top sphere moved 2a) gives P(F_x* > 1) = 0.06% over the last 100 a^2/nu, below our reading of the paper's \"non-zero for theta >= 0.1\" (at least 0.01): non-zero, but rare; 1.1% with the collision and lubrication kicks' reaction left in the force (not the paper's force); above it 4.5% at theta 0.15, 10% (B+), 22% at 0.3, 39% (C), 49% and 57% at 0.64 and 0.8"
  unsupported: a smoke run lasts 1/gamma, before the bed moves or the liquid layer develops (profiles.yaml)
