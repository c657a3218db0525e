name: poiseuille
description: >
  Body-force-driven plane channel between two walls at rest, run to steady state. Exact:
  u = g z (H - z) / (2 nu); with TRT at Lambda = 3/16 the lattice profile equals it to round-off,
  with BGK it is off by the uniform (g / 2 nu)(16 Lambda - 3)/12.
domain: {nx: 4, ny: 4, nz: 24}
boundaries: {z: walls}
body_force: [1.0e-6, 0.0, 0.0]
fluid: {nu: 0.1, collision: trt}
run: {steps: 8000}
output: {interval: 100}
