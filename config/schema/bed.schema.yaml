$schema: "https://json-schema.org/draft/2020-12/schema"
title: bed
type: object
additionalProperties: false
required: [L_over_a, W_over_a, n_fixed, n_mobile, seed, pour]
properties:
  L_over_a: {type: number, minimum: 4.5, description: streamwise period in radii}
  W_over_a: {type: number, minimum: 4.5, description: lateral period in radii}
  n_fixed: {type: integer, minimum: 1, description: spheres in the monolayer glued to the wall}
  n_mobile: {type: integer, minimum: 0, description: spheres poured on the monolayer}
  extra_layers: {type: integer, minimum: -10, maximum: 10, default: 0}
  layer_size: {type: integer, minimum: 1, default: 44}
  seed: {type: integer, minimum: 0}
  pour:
    type: object
    additionalProperties: false
    default: {}
    properties:
      restitution: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.8}
      friction: {type: number, minimum: 0, default: 0.1}
      dt: {type: number, exclusiveMinimum: 0, maximum: 0.1, default: 0.01}
      v_elastic: {type: number, minimum: 0, default: 0.02}
      rest_speed: {type: number, exclusiveMinimum: 0, default: 0.05}
      rest_steps: {type: integer, minimum: 1, default: 200}
      max_time: {type: number, exclusiveMinimum: 0, default: 400.0}
      drop_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.3, default: 0.15}
      max_collisions_per_step: {type: integer, minimum: 1, default: 1000000}
