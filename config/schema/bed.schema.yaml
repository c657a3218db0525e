# JSON Schema of config/bed.yaml. The values live in bed.yaml alone: every key is required here,
# none has a default.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: bed
type: object
additionalProperties: false
required: [L_over_a, W_over_a, n_fixed, n_mobile, extra_layers, layer_size, seed, pour]
properties:
  L_over_a: {type: number, minimum: 4.5, description: streamwise period in radii}
  W_over_a: {type: number, minimum: 4.5, description: lateral period in radii}
  n_fixed: {type: integer, minimum: 1, description: spheres in the monolayer glued to the wall}
  n_mobile: {type: integer, minimum: 0, description: spheres poured on the monolayer}
  extra_layers: {type: integer, minimum: -10, maximum: 10}
  layer_size: {type: integer, minimum: 1}
  seed: {type: integer, minimum: 0}
  pour:
    type: object
    additionalProperties: false
    required: [restitution, friction, dt, v_elastic, rest_speed, rest_steps, max_time, drop_fraction,
               max_collisions_per_step]
    properties:
      restitution: {type: number, exclusiveMinimum: 0, maximum: 1}
      friction: {type: number, minimum: 0, x-infinite: true}
      dt: {type: number, exclusiveMinimum: 0, maximum: 0.1}
      v_elastic: {type: number, minimum: 0}
      rest_speed: {type: number, exclusiveMinimum: 0}
      rest_steps: {type: integer, minimum: 1}
      max_time: {type: number, exclusiveMinimum: 0}
      drop_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.3}
      max_collisions_per_step: {type: integer, minimum: 1}
