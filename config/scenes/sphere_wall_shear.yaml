name: sphere_wall_shear
description: >
  A fixed sphere (a = 4) touching the bottom wall in a linear shear flow driven by the top wall
  (H = 10a): the wall and the immersed boundary coexist. In unbounded wall-bounded shear the
  drag is 1.7005 x 6 pi mu a^2 gamma (O'Neill 1968) and the torque 0.944 x 4 pi mu a^3 gamma
  (Goldman, Cox & Brenner 1967).
domain: {nx: 40, ny: 40, nz: 40}
boundaries: {z: walls}
walls:
  top: {velocity: [0.01, 0.0]}
fluid: {nu: 0.1}
initial: {kind: shear}
particles:
  radius: 4.0
  spheres:
    - {kind: fixed, position: [20.0, 20.0, 4.0]}
run: {steps: 1500}
output: {interval: 100}
