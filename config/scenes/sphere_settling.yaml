name: sphere_settling
description: >
  A free sphere (a = 4, density ratio 4) settling under gravity in a fully periodic box of side
  24 = 6a: a simple cubic array of settling spheres. The fluid carries the mean pressure
  gradient that balances the net weight (particles.balance_weight). At steady state the drag
  6 pi rho nu a U K(2a/L), with U the sphere's velocity relative to the box-mean fluid velocity
  and K the Sangani-Acrivos series, balances the net weight (rho_p - rho) V g.
domain: {nx: 24, ny: 24, nz: 24}
boundaries: {z: periodic}
fluid: {nu: 0.1}
particles:
  radius: 4.0
  density_ratio: 4.0
  gravity: [0.0, 0.0, -4.0e-5]
  balance_weight: true
  spheres:
    - {kind: free, position: [12.3, 11.8, 12.1]}
run: {steps: 2500}
output: {interval: 50}
