# Hydrodynamic radius a for input radius a_g (solver/calibration/); made by the
# command stored with each entry. Lattice units.
entries:
- kernel: roma3
  dtype: float32
  nu: 0.1
  a_g: 2.461857380495547
  a: 3.000009328467077
  L: 12
  iterations: 1
  spacing: 0.7
  scaling: row_sum
  fraction: 0.9
  steps: 1011
  residual_over_U: 0.03175656836103894
  command: python -m solver calibrate --a 3.0 --nu 0.1 --kernel roma3 --dtype float32
    --box 4.0 --iterations 1 --spacing 0.7 --scaling row_sum --fraction 0.9
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 2.550797689047806
  a: 3.0005521385979046
  L: 12
  iterations: 1
  spacing: 0.7
  steps: 938
  residual_over_U: 0.09482059612903543
  command: python -m solver calibrate --a 3.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0 --iterations 1 --spacing 0.7
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 5.604356741360075
  a: 5.999977278001593
  L: 24
  iterations: 1
  spacing: 0.7
  steps: 3044
  residual_over_U: 0.03299211172601444
  command: python -m solver calibrate --a 6.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0 --iterations 1 --spacing 0.7
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 2.4618537658370885
  a: 3.000009355267899
  L: 12
  iterations: 1
  spacing: 0.7
  scaling: row_sum
  fraction: 0.9
  steps: 1011
  residual_over_U: 0.03175662471178427
  command: python -m solver calibrate --a 3.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0 --iterations 1 --spacing 0.7 --scaling row_sum --fraction 0.9
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 3.5069045364032516
  a: 3.999982769009981
  L: 16
  iterations: 1
  spacing: 0.7
  scaling: row_sum
  fraction: 0.9
  steps: 1561
  residual_over_U: 0.01623807511096176
  command: python -m solver calibrate --a 4.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0 --iterations 1 --spacing 0.7 --scaling row_sum --fraction 0.9
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 4.537667338114744
  a: 5.000947897906979
  L: 20
  iterations: 1
  spacing: 0.7
  scaling: row_sum
  fraction: 0.9
  steps: 2259
  residual_over_U: 0.011400850923702839
  command: python -m solver calibrate --a 5.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0 --iterations 1 --spacing 0.7 --scaling row_sum --fraction 0.9
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 5.556343398111382
  a: 6.000335059424126
  L: 24
  iterations: 1
  spacing: 0.7
  scaling: row_sum
  fraction: 0.9
  steps: 3106
  residual_over_U: 0.008288884773938163
  command: python -m solver calibrate --a 6.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0 --iterations 1 --spacing 0.7 --scaling row_sum --fraction 0.9
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 2.4808842820879584
  a: 2.999982631878015
  L: 12
  iterations: 2
  spacing: 0.7
  steps: 995
  residual_over_U: 0.04560780309642984
  command: python -m solver calibrate --a 3.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0 --iterations 2 --spacing 0.7
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 5.568016944613968
  a: 6.000225104422814
  L: 24
  iterations: 2
  spacing: 0.7
  steps: 3091
  residual_over_U: 0.014267283129460772
  command: python -m solver calibrate --a 6.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0 --iterations 2 --spacing 0.7
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 2.4551586827035896
  a: 2.9999840767740205
  L: 12
  iterations: 3
  spacing: 0.7
  steps: 1016
  residual_over_U: 0.0281490043563332
  command: python -m solver calibrate --a 3.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 3.5065005597031873
  a: 3.9999752428776363
  L: 16
  iterations: 3
  spacing: 0.7
  steps: 1562
  residual_over_U: 0.01551491318190693
  command: python -m solver calibrate --a 4.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 4.538341457777616
  a: 5.000969320018821
  L: 20
  iterations: 3
  spacing: 0.7
  steps: 2258
  residual_over_U: 0.011583151537557207
  command: python -m solver calibrate --a 5.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0
- kernel: roma3
  dtype: float64
  nu: 0.1
  a_g: 5.557270649903682
  a: 6.000326206396952
  L: 24
  iterations: 3
  spacing: 0.7
  steps: 3105
  residual_over_U: 0.008635898109188073
  command: python -m solver calibrate --a 6.0 --nu 0.1 --kernel roma3 --dtype float64
    --box 4.0
