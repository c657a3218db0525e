name: sphere_shear
description: >
  A free, torque-free sphere (a = 4, density ratio 4) midway between two walls moving in
  opposite directions (H = 10a), in a fluid that starts with the linear Couette profile. In
  unbounded simple shear it rotates at half the shear rate, omega_y = gamma / 2; by symmetry it
  does not translate. Wall confinement at H = 10a and the periodic images 10a apart lower the
  rotation rate by well under 1%.
domain: {nx: 40, ny: 40, nz: 40}
boundaries: {z: walls}
walls:
  bottom: {velocity: [-0.01, 0.0]}
  top: {velocity: [0.01, 0.0]}
fluid: {nu: 0.1}
initial: {kind: shear}
particles:
  radius: 4.0
  density_ratio: 4.0
  spheres:
    - {kind: free, position: [20.0, 20.0, 20.0], angular_velocity: [0.0, 0.0, 0.0]}
run: {steps: 1500}
output: {interval: 50}
