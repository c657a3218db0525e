# Every case of the paper (Derksen 2011). Targets theta and Re set gravity and the wall speed
# from the nominal shear rate (solver/cases.py); the measured gamma0 gives the reported Re and
# theta, as in the paper. `figures` names the paper's figures that use the case. Keys left out
# take the values under `defaults`.
defaults:
  density_ratio: 4.0
  restitution: 1.0
  friction: 0.1
  lubrication: true
  eps: 2.0e-4            # lubrication saturation, in radii
  delta: 0.2             # lubrication cutoff, in radii
  bed_seed: 1
  extra_layers: 0
cases:
  A: {theta: 0.10, Re: 0.12, figures: [2, 3, 4, 5, 11, 13, 16, 17]}
  B: {theta: 0.20, Re: 0.12, figures: [2, 3, 4, 5, 6, 7, 8, 12, 13, 16, 17]}
  C: {theta: 0.42, Re: 0.12, figures: [2, 3, 4, 5, 9, 10, 11, 12, 13, 16, 17]}
  B2: {theta: 0.20, Re: 0.12, bed_seed: 2, figures: [4, 6]}
  B_plus: {theta: 0.20, Re: 0.12, bed_seed: 3, extra_layers: 1, figures: [7, 8]}
  B_minus: {theta: 0.20, Re: 0.12, bed_seed: 4, extra_layers: -1, figures: [7, 8]}
  C_nlub: {theta: 0.42, Re: 0.12, lubrication: false, figures: [9]}
  C_rlub: {theta: 0.42, Re: 0.12, eps: 2.0e-3, figures: [9]}
  C_mu0: {theta: 0.42, Re: 0.12, friction: 0.0, figures: [10, 11]}
  C_mu0p4: {theta: 0.42, Re: 0.12, friction: 0.4, figures: [10, 11], note: "the paper's third friction value is not stated; 0.4 is ours"}
  C_muinf: {theta: 0.42, Re: 0.12, friction: .inf, figures: [10, 11]}
  # Fig. 14: Shields sweep at Re 0.04, density ratio 4.0
  S_Re0p04_rr4_th0p05: {theta: 0.05, Re: 0.04, density_ratio: 4.0, figures: [14]}
  S_Re0p04_rr4_th0p1: {theta: 0.1, Re: 0.04, density_ratio: 4.0, figures: [14]}
  S_Re0p04_rr4_th0p15: {theta: 0.15, Re: 0.04, density_ratio: 4.0, figures: [14]}
  S_Re0p04_rr4_th0p2: {theta: 0.2, Re: 0.04, density_ratio: 4.0, figures: [14]}
  S_Re0p04_rr4_th0p3: {theta: 0.3, Re: 0.04, density_ratio: 4.0, figures: [14]}
  S_Re0p04_rr4_th0p42: {theta: 0.42, Re: 0.04, density_ratio: 4.0, figures: [14]}
  S_Re0p04_rr4_th0p64: {theta: 0.64, Re: 0.04, density_ratio: 4.0, figures: [14]}
  S_Re0p04_rr4_th0p8: {theta: 0.8, Re: 0.04, density_ratio: 4.0, figures: [14]}
  # Fig. 14: Shields sweep at Re 0.12, density ratio 4.0
  S_Re0p12_rr4_th0p05: {theta: 0.05, Re: 0.12, density_ratio: 4.0, figures: [14, 17, 18]}
  S_Re0p12_rr4_th0p1: {same_as: A, figures: [14, 17, 18]}
  S_Re0p12_rr4_th0p15: {theta: 0.15, Re: 0.12, density_ratio: 4.0, figures: [12, 14, 17, 18]}
  S_Re0p12_rr4_th0p2: {same_as: B, figures: [14, 17, 18]}
  S_Re0p12_rr4_th0p3: {theta: 0.3, Re: 0.12, density_ratio: 4.0, figures: [14, 17, 18]}
  S_Re0p12_rr4_th0p42: {same_as: C, figures: [14, 17, 18]}
  S_Re0p12_rr4_th0p64: {theta: 0.64, Re: 0.12, density_ratio: 4.0, figures: [13, 14, 16, 17, 18]}
  S_Re0p12_rr4_th0p8: {theta: 0.8, Re: 0.12, density_ratio: 4.0, figures: [14, 17, 18]}
  # Fig. 14: Shields sweep at Re 0.37, density ratio 4.0
  S_Re0p37_rr4_th0p05: {theta: 0.05, Re: 0.37, density_ratio: 4.0, figures: [14]}
  S_Re0p37_rr4_th0p1: {theta: 0.1, Re: 0.37, density_ratio: 4.0, figures: [14]}
  S_Re0p37_rr4_th0p15: {theta: 0.15, Re: 0.37, density_ratio: 4.0, figures: [14]}
  S_Re0p37_rr4_th0p2: {theta: 0.2, Re: 0.37, density_ratio: 4.0, figures: [14]}
  S_Re0p37_rr4_th0p3: {theta: 0.3, Re: 0.37, density_ratio: 4.0, figures: [14]}
  S_Re0p37_rr4_th0p42: {theta: 0.42, Re: 0.37, density_ratio: 4.0, figures: [14]}
  S_Re0p37_rr4_th0p64: {theta: 0.64, Re: 0.37, density_ratio: 4.0, figures: [14]}
  S_Re0p37_rr4_th0p8: {theta: 0.8, Re: 0.37, density_ratio: 4.0, figures: [14]}
  # Fig. 14: Shields sweep at Re 0.12, density ratio 3.0
  S_Re0p12_rr3_th0p05: {theta: 0.05, Re: 0.12, density_ratio: 3.0, figures: [14]}
  S_Re0p12_rr3_th0p1: {theta: 0.1, Re: 0.12, density_ratio: 3.0, figures: [14]}
  S_Re0p12_rr3_th0p15: {theta: 0.15, Re: 0.12, density_ratio: 3.0, figures: [14]}
  S_Re0p12_rr3_th0p2: {theta: 0.2, Re: 0.12, density_ratio: 3.0, figures: [14]}
  S_Re0p12_rr3_th0p3: {theta: 0.3, Re: 0.12, density_ratio: 3.0, figures: [14]}
  S_Re0p12_rr3_th0p42: {theta: 0.42, Re: 0.12, density_ratio: 3.0, figures: [14]}
  S_Re0p12_rr3_th0p64: {theta: 0.64, Re: 0.12, density_ratio: 3.0, figures: [14]}
  S_Re0p12_rr3_th0p8: {theta: 0.8, Re: 0.12, density_ratio: 3.0, figures: [14]}
  # Fig. 15: Reynolds sweep at three Shields numbers near the critical one
  R_th0p1_Re0p02: {theta: 0.1, Re: 0.02, figures: [15]}
  R_th0p1_Re0p06: {theta: 0.1, Re: 0.06, figures: [15]}
  R_th0p1_Re0p2: {theta: 0.1, Re: 0.2, figures: [15]}
  R_th0p1_Re0p6: {theta: 0.1, Re: 0.6, figures: [15]}
  R_th0p15_Re0p02: {theta: 0.15, Re: 0.02, figures: [15]}
  R_th0p15_Re0p06: {theta: 0.15, Re: 0.06, figures: [15]}
  R_th0p15_Re0p2: {theta: 0.15, Re: 0.2, figures: [15]}
  R_th0p15_Re0p6: {theta: 0.15, Re: 0.6, figures: [15]}
  R_th0p2_Re0p02: {theta: 0.2, Re: 0.02, figures: [15]}
  R_th0p2_Re0p06: {theta: 0.2, Re: 0.06, figures: [15]}
  R_th0p2_Re0p2: {theta: 0.2, Re: 0.2, figures: [15]}
  R_th0p2_Re0p6: {theta: 0.2, Re: 0.6, figures: [15]}
