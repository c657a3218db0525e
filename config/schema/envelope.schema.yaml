# JSON Schema of config/envelope.yaml: the limits the scene check enforces, derived from the
# stability map's rows (solver/envelope.py::derive; `python -m solver stability --envelope`).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: envelope
type: object
additionalProperties: false
required: [levels, tau_speed, density_ratio_min, resolved_gap, sphere_speed_stable]
$defs:
  number: {type: number}
  curve:
    type: array
    items:
      type: object
      additionalProperties: false
      required: [tau, stable_speed, accurate_speed]
      properties:
        tau: {type: number, exclusiveMinimum: 0.5}
        stable_speed: {type: number, minimum: 0}
        accurate_speed: {type: number, minimum: 0}
properties:
  levels:
    type: object
    description: the map's thresholds (config/stability.yaml levels) the limits were derived with
    additionalProperties: {type: number}
  tau_speed:
    type: object
    description: per collision operator, the largest stable and accurate speed at each tau
    additionalProperties: {$ref: "#/$defs/curve"}
  spheres_tau_min: {$ref: "#/$defs/number"}
  bgk_wall_tau_max: {$ref: "#/$defs/number"}
  couette_speed_max: {$ref: "#/$defs/number"}
  couette_mass_drift_max: {$ref: "#/$defs/number"}
  float32_speed_min: {$ref: "#/$defs/number"}
  float32_error_max: {$ref: "#/$defs/number"}
  density_ratio_min: {$ref: "#/$defs/number"}
  density_ratio_min_explicit: {$ref: "#/$defs/number"}
  density_ratio_min_no_internal_fluid: {$ref: "#/$defs/number"}
  sphere_speed_stable: {$ref: "#/$defs/number"}
  sphere_speed_accurate: {$ref: "#/$defs/number"}
  collision_overlaps: {type: integer, minimum: 0}
  collision_speed_max: {$ref: "#/$defs/number"}
  resolved_gap: {type: number, minimum: 0, description: lattice spacings}
  resolved_gap_per_radius:
    type: object
    description: the resolved gap (lattice spacings) at each radius measured
    additionalProperties: {type: number, minimum: 0}
  lubrication_stable: {type: boolean}
  lubrication_crossing_speed: {$ref: "#/$defs/number"}
  eps_accurate_min: {$ref: "#/$defs/number"}
  lubrication_error_max: {$ref: "#/$defs/number"}
  restitution_min_without_v_elastic:
    type: array
    items:
      type: object
      additionalProperties: false
      required: [friction, restitution]
      properties:
        friction: {type: number, minimum: 0, x-infinite: true}
        restitution: {type: number, minimum: 0, maximum: 1}
  pour_energy_gain_max: {$ref: "#/$defs/number"}
  pour_failures: {type: array, items: {type: string}}
  forcing_unstable: {type: array, items: {type: string}}
  forcing_growing: {type: array, items: {type: string}}
