name: teu14000-sea-state
description: 14 000 TEU container ship in the representative sea state, PM H1/3 1.31 m Tz 5.5 s, 19.8 kn
fluid:
  water_density_kgpm3: 1025.0
  kinematic_viscosity_m2ps: 1.1883e-6
  gravity_mps2: 9.81
hull:
  lpp_m: 349.5
  beam_m: 51.2
  draught_aft_m: 15.35
  draught_fore_m: 14.5
  mass_kg: 1.91e8
  block_coefficient: 0.698
  midship_coefficient: 0.983
  waterplane_coefficient: 0.86
  lcb_percent_lpp: 0.0
  bulb_transverse_area_m2: 59.4       # 0.08 × 51.2 × 14.5
  bulb_centre_height_m: 5.8           # 0.4 × 14.5
  transom_area_m2: 0.0
  stern_shape_coefficient: 0
  appendage_area_m2: 156.5            # 2 × 0.015 × 349.5 × 14.925
  appendage_form_factor: 1.5
  scale_ratio: 1
  radius_of_gyration_pitch_m: 101.6   # Table 1: sqrt(1.84e12 / (1025 x 173 893))
  resistance:
    holtrop:
      variant: "1984"
  superstructure:
    frontal_area_m2: 1830
    drag_coefficient: 0.8
propeller:
  diameter_m: 9.4
  blade_count: 5
  hub_diameter_ratio: 0.18
  pitch_ratio: 0.95214
  expanded_area_ratio: 0.43
  rotation: RIGHT_HANDED
  centre_x_m: 5.94
  centre_z_m: -9.71                   # -(TA - 0.6 D)
  open_water:
    bseries:
      reynolds_correction: true
  wake:
    uniform: {}   # no hull surface to measure a stern boundary layer from (the parametric hull has no stern lines)
model:
  kind: ACTUATOR_DISK
operation:
  speed_kn: 19.8
  surge: SURGE_FIXED
  propeller_speed:
    self_propulsion: {}
environment:
  irregular:
    spectrum:
      pierson_moskowitz_thesis:
        significant_height_m: 1.31
        zero_crossing_period_s: 5.5
    component_count: 200
    spacing: CONSTANT_DOMEGA
    seed: 20251
motions:
  mode: MOTIONS_STRIP_THEORY
  geometry:
    parametric: {}
  added_resistance: LIU_PAPANIKOLAOU
numerics:
  duration_s: 420
  calm_run_in_s: 60
  wave_ramp_periods: 2
  output_rate_hz: 2
