# Every case of the paper (Derksen 2011). Targets theta and Re set gravity and the wall speed
# from the nominal shear rate (solver/cases.py); the measured gamma0 gives the reported Re and
# theta, as in the paper. Which figure reads which case is said by the figure's script
# (analysis/figures/figNN_*.py: CASES, or SWEEPS naming the `sweeps` below). Keys a case leaves out take the values under `defaults`,
# and the physics keys left out there (density_ratio, restitution, friction, eps, delta) take the
# scene schema's defaults (config/schema/scene.schema.yaml; solver/config/catalogue.py: PHYSICS_KEYS).
defaults:
  lubrication: true      # every case of the paper has lubrication, unless it says otherwise
  bed_seed: 1
  extra_layers: 0
cases:
  A: {theta: 0.10, Re: 0.12}
  B: {theta: 0.20, Re: 0.12}
  C: {theta: 0.42, Re: 0.12}
  B2: {theta: 0.20, Re: 0.12, bed_seed: 2}
  B_plus: {theta: 0.20, Re: 0.12, bed_seed: 3, extra_layers: 1}
  B_minus: {theta: 0.20, Re: 0.12, bed_seed: 4, extra_layers: -1}
  C_nlub: {theta: 0.42, Re: 0.12, lubrication: false}
  C_rlub: {theta: 0.42, Re: 0.12, eps: 2.0e-3}
  C_mu0: {theta: 0.42, Re: 0.12, friction: 0.0}
  C_mu0p4: {theta: 0.42, Re: 0.12, friction: 0.4, note: "the paper's third friction value is not stated; 0.4 is ours"}
  C_muinf: {theta: 0.42, Re: 0.12, friction: .inf}
  # Fig. 14: Shields sweep at Re 0.04, density ratio 4.0
  S_Re0p04_rr4_th0p05: {theta: 0.05, Re: 0.04, density_ratio: 4.0}
  S_Re0p04_rr4_th0p1: {theta: 0.1, Re: 0.04, density_ratio: 4.0}
  S_Re0p04_rr4_th0p15: {theta: 0.15, Re: 0.04, density_ratio: 4.0}
  S_Re0p04_rr4_th0p2: {theta: 0.2, Re: 0.04, density_ratio: 4.0}
  S_Re0p04_rr4_th0p3: {theta: 0.3, Re: 0.04, density_ratio: 4.0}
  S_Re0p04_rr4_th0p42: {theta: 0.42, Re: 0.04, density_ratio: 4.0}
  S_Re0p04_rr4_th0p64: {theta: 0.64, Re: 0.04, density_ratio: 4.0}
  S_Re0p04_rr4_th0p8: {theta: 0.8, Re: 0.04, density_ratio: 4.0}
  # Fig. 14: Shields sweep at Re 0.12, density ratio 4.0
  S_Re0p12_rr4_th0p05: {theta: 0.05, Re: 0.12, density_ratio: 4.0}
  S_Re0p12_rr4_th0p1: {same_as: A}
  S_Re0p12_rr4_th0p15: {theta: 0.15, Re: 0.12, density_ratio: 4.0}
  S_Re0p12_rr4_th0p2: {same_as: B}
  S_Re0p12_rr4_th0p3: {theta: 0.3, Re: 0.12, density_ratio: 4.0}
  S_Re0p12_rr4_th0p42: {same_as: C}
  S_Re0p12_rr4_th0p64: {theta: 0.64, Re: 0.12, density_ratio: 4.0}
  S_Re0p12_rr4_th0p8: {theta: 0.8, Re: 0.12, density_ratio: 4.0}
  # Fig. 14: Shields sweep at Re 0.37, density ratio 4.0
  S_Re0p37_rr4_th0p05: {theta: 0.05, Re: 0.37, density_ratio: 4.0}
  S_Re0p37_rr4_th0p1: {theta: 0.1, Re: 0.37, density_ratio: 4.0}
  S_Re0p37_rr4_th0p15: {theta: 0.15, Re: 0.37, density_ratio: 4.0}
  S_Re0p37_rr4_th0p2: {theta: 0.2, Re: 0.37, density_ratio: 4.0}
  S_Re0p37_rr4_th0p3: {theta: 0.3, Re: 0.37, density_ratio: 4.0}
  S_Re0p37_rr4_th0p42: {theta: 0.42, Re: 0.37, density_ratio: 4.0}
  S_Re0p37_rr4_th0p64: {theta: 0.64, Re: 0.37, density_ratio: 4.0}
  S_Re0p37_rr4_th0p8: {theta: 0.8, Re: 0.37, density_ratio: 4.0}
  # Fig. 14: Shields sweep at Re 0.12, density ratio 3.0
  S_Re0p12_rr3_th0p05: {theta: 0.05, Re: 0.12, density_ratio: 3.0}
  S_Re0p12_rr3_th0p1: {theta: 0.1, Re: 0.12, density_ratio: 3.0}
  S_Re0p12_rr3_th0p15: {theta: 0.15, Re: 0.12, density_ratio: 3.0}
  S_Re0p12_rr3_th0p2: {theta: 0.2, Re: 0.12, density_ratio: 3.0}
  S_Re0p12_rr3_th0p3: {theta: 0.3, Re: 0.12, density_ratio: 3.0}
  S_Re0p12_rr3_th0p42: {theta: 0.42, Re: 0.12, density_ratio: 3.0}
  S_Re0p12_rr3_th0p64: {theta: 0.64, Re: 0.12, density_ratio: 3.0}
  S_Re0p12_rr3_th0p8: {theta: 0.8, Re: 0.12, density_ratio: 3.0}
  # Fig. 15: Reynolds sweep at three Shields numbers near the critical one
  R_th0p1_Re0p02: {theta: 0.1, Re: 0.02}
  R_th0p1_Re0p06: {theta: 0.1, Re: 0.06}
  R_th0p1_Re0p2: {theta: 0.1, Re: 0.2}
  R_th0p1_Re0p6: {theta: 0.1, Re: 0.6}
  R_th0p15_Re0p02: {theta: 0.15, Re: 0.02}
  R_th0p15_Re0p06: {theta: 0.15, Re: 0.06}
  R_th0p15_Re0p2: {theta: 0.15, Re: 0.2}
  R_th0p15_Re0p6: {theta: 0.15, Re: 0.6}
  R_th0p2_Re0p02: {theta: 0.2, Re: 0.02}
  R_th0p2_Re0p06: {theta: 0.2, Re: 0.06}
  R_th0p2_Re0p2: {theta: 0.2, Re: 0.2}
  R_th0p2_Re0p6: {theta: 0.2, Re: 0.6}
# Every sweep, declared once: the figures that draw one (analysis/figures: SWEEPS) and the onset
# (analysis/numbers.py: from each sweep that varies theta, Sec. IV C) read its members from here.
# The members of a sweep agree in every setting but the one it varies (solver/config/catalogue.py
# checks it); they are listed in the order of that setting.
sweeps:
  # Fig. 14: flux against theta at density ratio 4 for three Re (top), at Re 0.12 for two density ratios (bottom)
  shields_Re0p04_rr4: {figure: 14, varies: theta, cases: [S_Re0p04_rr4_th0p05, S_Re0p04_rr4_th0p1, S_Re0p04_rr4_th0p15, S_Re0p04_rr4_th0p2, S_Re0p04_rr4_th0p3, S_Re0p04_rr4_th0p42, S_Re0p04_rr4_th0p64, S_Re0p04_rr4_th0p8]}
  shields_Re0p12_rr4: {figure: 14, varies: theta, cases: [S_Re0p12_rr4_th0p05, S_Re0p12_rr4_th0p1, S_Re0p12_rr4_th0p15, S_Re0p12_rr4_th0p2, S_Re0p12_rr4_th0p3, S_Re0p12_rr4_th0p42, S_Re0p12_rr4_th0p64, S_Re0p12_rr4_th0p8]}
  shields_Re0p37_rr4: {figure: 14, varies: theta, cases: [S_Re0p37_rr4_th0p05, S_Re0p37_rr4_th0p1, S_Re0p37_rr4_th0p15, S_Re0p37_rr4_th0p2, S_Re0p37_rr4_th0p3, S_Re0p37_rr4_th0p42, S_Re0p37_rr4_th0p64, S_Re0p37_rr4_th0p8]}
  shields_Re0p12_rr3: {figure: 14, varies: theta, cases: [S_Re0p12_rr3_th0p05, S_Re0p12_rr3_th0p1, S_Re0p12_rr3_th0p15, S_Re0p12_rr3_th0p2, S_Re0p12_rr3_th0p3, S_Re0p12_rr3_th0p42, S_Re0p12_rr3_th0p64, S_Re0p12_rr3_th0p8]}
  # Fig. 15: flux against Re at three theta near the critical one (the Re 0.12 points are Fig. 14's runs)
  reynolds_th0p1: {figure: 15, varies: Re, cases: [R_th0p1_Re0p02, R_th0p1_Re0p06, S_Re0p12_rr4_th0p1, R_th0p1_Re0p2, R_th0p1_Re0p6]}
  reynolds_th0p15: {figure: 15, varies: Re, cases: [R_th0p15_Re0p02, R_th0p15_Re0p06, S_Re0p12_rr4_th0p15, R_th0p15_Re0p2, R_th0p15_Re0p6]}
  reynolds_th0p2: {figure: 15, varies: Re, cases: [R_th0p2_Re0p02, R_th0p2_Re0p06, S_Re0p12_rr4_th0p2, R_th0p2_Re0p2, R_th0p2_Re0p6]}
  # Fig. 15's grid read across: a three-point Shields sweep at each of its Re, "to check if we could
  # discern a trend with Re" in the onset ("There is no clear trend with Re in Figure 15", Sec. IV C)
  shields_Re0p02_rr4: {figure: 15, varies: theta, cases: [R_th0p1_Re0p02, R_th0p15_Re0p02, R_th0p2_Re0p02]}
  shields_Re0p06_rr4: {figure: 15, varies: theta, cases: [R_th0p1_Re0p06, R_th0p15_Re0p06, R_th0p2_Re0p06]}
  shields_Re0p2_rr4: {figure: 15, varies: theta, cases: [R_th0p1_Re0p2, R_th0p15_Re0p2, R_th0p2_Re0p2]}
  shields_Re0p6_rr4: {figure: 15, varies: theta, cases: [R_th0p1_Re0p6, R_th0p15_Re0p6, R_th0p2_Re0p6]}
