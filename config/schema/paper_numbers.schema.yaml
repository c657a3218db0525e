# JSON Schema of config/paper_numbers.yaml: the paper's published numbers as analysis/numbers.py
# and analysis/trade.py read them (the sections they index, with the types they expect).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: paper_numbers
type: object
additionalProperties: false
required: [numerics, domain, time, cases, figure6_kinetic_energy, figure7_total_kinetic_energy,
           figure8_solids_flow_rate_per_width_gamma0_a2, bed_roughness_zrms_over_a, figure12_velocity_pdf,
           shields_sweeps, forces, experiments]
$defs:
  per_case_number: {type: object, minProperties: 1, additionalProperties: {type: number}}
properties:
  numerics: {type: object}
  domain: {type: object}
  time: {type: object}
  experiments: {type: object}
  cases:
    type: object
    additionalProperties:
      type: object
      properties:
        Re: {type: number, exclusiveMinimum: 0}
        theta: {type: number, exclusiveMinimum: 0}
        note: {type: string}
        mu: {type: array, items: {type: [number, string], minimum: 0, x-infinite: true}}
  figure6_kinetic_energy:
    type: object
    additionalProperties:
      oneOf:
        - type: object
          additionalProperties: false
          required: [mean, std]
          properties: {mean: {type: number, minimum: 0}, std: {type: number, minimum: 0}}
        - {type: string}
  figure7_total_kinetic_energy:
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      required: [mean, rms]
      properties: {mean: {type: number, minimum: 0}, rms: {type: number, minimum: 0}}
  figure8_solids_flow_rate_per_width_gamma0_a2: {$ref: "#/$defs/per_case_number"}
  bed_roughness_zrms_over_a: {$ref: "#/$defs/per_case_number"}
  figure12_velocity_pdf:
    type: object
    required: [mean_ux_over_Us_theta_0p15, halving_cutoff_lowers_mean_by]
    properties:
      mean_ux_over_Us_theta_0p15:
        type: object
        required: [simulation]
        properties: {simulation: {type: number}}
      halving_cutoff_lowers_mean_by: {type: number}
  shields_sweeps:
    type: object
    required: [critical_interval, flux_ratio_theta_0p8_Re_0p37_over_Re_0p04]
    properties:
      critical_interval: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
      flux_ratio_theta_0p8_Re_0p37_over_Re_0p04: {type: number}
  forces: {type: object, additionalProperties: {type: string}}
