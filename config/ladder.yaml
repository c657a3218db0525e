# How the error that a rung of the fidelity ladder (config/profiles.yaml) carries is measured
# (solver/ladder.py, `python -m solver ladder`): the drag on a fixed sphere in simple cubic
# arrays, from the calibration box (side 4a, solids fraction 0.065) to a bed-like packing (side
# 7a/3, 0.33), against the full series of Sangani & Acrivos (1982). The calibration makes the
# drag exact in its own box; what is left at denser packing is the error of the resolution and of
# the forcing where the bed lives (phi = 0.52-0.58 inside it). Kept apart from profiles.yaml so
# that changing the measure does not rerun the cases.
array_box_over_a: [4.0, 3.0, 2.3333333333]   # array period L / a; L = round(box * a) lattice spacings
re_p: 0.01                                   # particle Reynolds number U a / nu: creeping flow
relax_times: 16      # run length in viscous box times L^2 / (4 pi^2 nu); the calibration box is reproduced within 0.3% in the drag
# the torque matters as much as the drag in a bed whose spheres roll: a fixed sphere touching the
# bottom wall in shear (as the shipped scene sphere_wall_shear, in radii), every rung's numerics
# in the same geometry, so that differences between rungs are theirs (the box's own effect, a
# top wall 10a away and periodic images 10a apart, is common to all)
wall: {box_over_a: 10.0, wall_speed_over_a: 0.0025, viscous_times: 20.0}   # at a = 4: 3200 steps, drag within 1% of steady
# forcing variants shown beside the profiles' own settings (a, and a particles.ibm section)
variants:
  - {a: 3.0, ibm: {iterations: 2}}
  - {a: 3.0, ibm: {iterations: 3}}
  - {a: 6.0, ibm: {iterations: 1}}
  - {a: 6.0, ibm: {iterations: 2}}
  - {a: 6.0, ibm: {iterations: 3}}                          # the paper rung before the row-sum scaling
  - {a: 3.0, ibm: {iterations: 1}}                          # smoke and quick before the row-sum scaling
