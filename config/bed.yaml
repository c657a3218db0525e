# Bed generation (paper Sec. II): a fixed monolayer on the bottom wall, mobile spheres poured on
# it through vacuum. Lengths in sphere radii a, time in sqrt(a/g); the coupled scenes scale the
# bed to their lattice radius. Validated against config/schema/bed.schema.yaml.
L_over_a: 20.0
W_over_a: 10.0
n_fixed: 44             # sigma = n_fixed pi a^2 / (L W) = 0.691
n_mobile: 242
extra_layers: 0         # cases B+ / B-: +1 / -1 adds / removes `layer_size` mobile spheres
layer_size: 44          # a layer holds as many spheres as the monolayer
seed: 1
pour:
  restitution: 0.8
  friction: 0.1
  dt: 0.01              # in sqrt(a/g)
  v_elastic: 0.02       # collapse remedy: impacts slower than this are elastic (2 g dt)
  rest_speed: 0.05      # at rest once every sphere is slower than this ...
  rest_steps: 200       # ... for this many consecutive steps
  max_time: 400.0
  drop_fraction: 0.15   # solids fraction of the random cloud the spheres fall from
  max_collisions_per_step: 1000000
