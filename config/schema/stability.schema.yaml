# Schema of config/stability.yaml: the settings of the stability map (solver/stability/).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: stability map
type: object
additionalProperties: false
required: [levels, fluid, mach, ibm_drag, sphere_tau, float32, density_ratio, sphere_speed, lubrication, collisions, forcing, sphere]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  positives: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
  tau: {type: number, exclusiveMinimum: 0.5}
  count: {type: integer, minimum: 1}
  speeds: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 2.0}}
properties:
  levels:
    type: object
    additionalProperties: false
    required: [taylor_green, poiseuille, float32, spheres, residual, resolved_force, lubrication, energy_gain, collision_share, residual_growth]
    description: error levels (ours) above which a scene that runs is warned about
    properties:
      taylor_green: {$ref: "#/$defs/positive"}
      poiseuille: {$ref: "#/$defs/positive"}
      float32: {$ref: "#/$defs/positive"}
      spheres: {$ref: "#/$defs/positive"}
      residual: {$ref: "#/$defs/positive"}
      resolved_force: {$ref: "#/$defs/positive"}
      lubrication: {$ref: "#/$defs/positive"}
      energy_gain: {$ref: "#/$defs/positive"}
      collision_share: {type: number, exclusiveMinimum: 0, maximum: 1}
      residual_growth: {type: number, minimum: 1}
  fluid:
    type: object
    additionalProperties: false
    required: [taus, collisions, taylor_green, couette, poiseuille]
    properties:
      taus: {type: array, minItems: 2, items: {$ref: "#/$defs/tau"}}
      collisions: {type: array, minItems: 1, items: {enum: [trt, bgk]}}
      taylor_green:
        type: object
        additionalProperties: false
        required: [n, decay, max_steps, speeds]
        properties: {n: {$ref: "#/$defs/count"}, decay: {$ref: "#/$defs/positive"}, max_steps: {$ref: "#/$defs/count"}, speeds: {$ref: "#/$defs/speeds"}}
      couette:
        type: object
        additionalProperties: false
        required: [nz, viscous_times, max_steps, speed]
        properties: {nz: {$ref: "#/$defs/count"}, viscous_times: {$ref: "#/$defs/positive"}, max_steps: {$ref: "#/$defs/count"}, speed: {$ref: "#/$defs/positive"}}
      poiseuille:
        type: object
        additionalProperties: false
        required: [nz, viscous_times, max_steps, speed]
        properties: {nz: {$ref: "#/$defs/count"}, viscous_times: {$ref: "#/$defs/positive"}, max_steps: {$ref: "#/$defs/count"}, speed: {$ref: "#/$defs/positive"}}
  mach:
    type: object
    additionalProperties: false
    required: [tau, speeds, couette]
    properties:
      tau: {$ref: "#/$defs/tau"}
      speeds: {$ref: "#/$defs/speeds"}
      couette:
        type: object
        additionalProperties: false
        required: [nz, viscous_times, max_steps]
        properties: {nz: {$ref: "#/$defs/count"}, viscous_times: {$ref: "#/$defs/positive"}, max_steps: {$ref: "#/$defs/count"}}
  ibm_drag:
    type: object
    additionalProperties: false
    required: [nus, a, box, calibrated_nu, re_p, relax_times]
    properties:
      nus: {$ref: "#/$defs/positives"}
      a: {$ref: "#/$defs/positive"}
      box: {type: number, minimum: 2.1}
      calibrated_nu: {$ref: "#/$defs/positive"}
      re_p: {$ref: "#/$defs/positive"}
      relax_times: {$ref: "#/$defs/positive"}
  sphere_tau:
    type: object
    additionalProperties: false
    required: [taus, wall_speed, steps]
    properties: {taus: {type: array, minItems: 1, items: {$ref: "#/$defs/tau"}}, wall_speed: {$ref: "#/$defs/positive"}, steps: {$ref: "#/$defs/count"}}
  float32:
    type: object
    additionalProperties: false
    required: [tau, couette, settling]
    properties:
      tau: {$ref: "#/$defs/tau"}
      couette:
        type: object
        additionalProperties: false
        required: [nz, steps, speeds]
        properties: {nz: {$ref: "#/$defs/count"}, steps: {$ref: "#/$defs/count"}, speeds: {$ref: "#/$defs/speeds"}}
      settling:
        type: object
        additionalProperties: false
        required: [steps, re_p]
        properties: {steps: {$ref: "#/$defs/count"}, re_p: {$ref: "#/$defs/positive"}}
  density_ratio:
    type: object
    additionalProperties: false
    required: [ratios, settling, rotation]
    properties:
      ratios: {type: array, minItems: 2, items: {type: number, minimum: 1.0}}
      settling:
        type: object
        additionalProperties: false
        required: [box, re_p, steps]
        properties: {box: {type: number, minimum: 2.1}, re_p: {$ref: "#/$defs/positive"}, steps: {$ref: "#/$defs/count"}}
      rotation:
        type: object
        additionalProperties: false
        required: [box, wall_speed, steps]
        properties: {box: {type: number, minimum: 2.1}, wall_speed: {$ref: "#/$defs/positive"}, steps: {$ref: "#/$defs/count"}}
  sphere_speed:
    type: object
    additionalProperties: false
    required: [speeds, steps, box, collision_speeds, collision_spheres, collision_steps]
    properties:
      speeds: {$ref: "#/$defs/speeds"}
      steps: {$ref: "#/$defs/count"}
      box: {type: number, minimum: 2.1}
      collision_speeds: {$ref: "#/$defs/speeds"}
      collision_spheres: {type: integer, minimum: 2}
      collision_steps: {$ref: "#/$defs/count"}
  lubrication:
    type: object
    additionalProperties: false
    required: [eps, delta, speeds, density_ratio, wall_approach]
    properties:
      eps: {$ref: "#/$defs/positives"}
      delta: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
      speeds: {$ref: "#/$defs/speeds"}
      density_ratio: {type: number, exclusiveMinimum: 1}
      wall_approach:
        type: object
        additionalProperties: false
        required: [radii, gaps, speed, lateral, height]
        properties:
          radii: {$ref: "#/$defs/positives"}
          gaps: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 2}}
          speed: {$ref: "#/$defs/positive"}
          lateral: {type: number, minimum: 3}
          height: {type: number, minimum: 4}
  collisions:
    type: object
    additionalProperties: false
    required: [restitution, friction, v_elastic, max_per_step, bed]
    properties:
      restitution: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 1}}
      friction: {type: array, minItems: 1, items: {type: number, minimum: 0, x-infinite: true}}
      v_elastic: {type: array, minItems: 1, items: {type: number, minimum: 0}}
      max_per_step: {$ref: "#/$defs/count"}
      bed: {type: object, description: "keys of config/bed.yaml (dotted for its pour section), validated by its schema"}
  forcing:
    type: object
    additionalProperties: false
    required: [variants, wall_speed, steps]
    properties:
      variants:
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [iterations, scaling, fraction]
          properties:
            iterations: {type: integer, minimum: 1, maximum: 20}
            scaling: {enum: [none, row_sum]}
            fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
      wall_speed: {$ref: "#/$defs/positive"}
      steps: {$ref: "#/$defs/count"}
  sphere:
    type: object
    additionalProperties: false
    required: [a, nu, ibm]
    properties:
      a: {$ref: "#/$defs/positive"}
      nu: {$ref: "#/$defs/positive"}
      ibm: {$ref: "scene.schema.yaml#/properties/particles/properties/ibm"}
