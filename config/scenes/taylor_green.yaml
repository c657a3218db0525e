name: taylor_green
description: >
  Decaying 2-D Taylor-Green vortex in the x-z plane of a fully periodic box. Exact: the velocity
  decays as exp(-2 nu k^2 t), k = 2 pi / L.
domain: {nx: 32, ny: 1, nz: 32}
boundaries: {z: periodic}
fluid: {nu: 0.05, collision: trt}
initial: {kind: taylor_green, amplitude: 0.01}
run: {steps: 1000}
output: {interval: 20, fields: true}
