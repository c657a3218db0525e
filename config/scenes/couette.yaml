name: couette
description: >
  Plane Couette start-up: fluid at rest between a bottom wall at rest and a top wall that starts
  moving at t = 0. Exact: the Fourier series of solver/analytic.py at all times, u = U z/H once
  steady (about 0.5 H^2/nu).
domain: {nx: 4, ny: 4, nz: 32}
boundaries: {z: walls}
walls:
  bottom: {velocity: [0.0, 0.0]}
  top: {velocity: [0.02, 0.0]}
fluid: {nu: 0.1, collision: trt}
run: {steps: 6000}
output: {interval: 50}
