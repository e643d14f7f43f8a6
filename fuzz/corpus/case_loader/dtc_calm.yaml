name: dtc-calm-fn0139
description: DTC model 1:63.65 in calm water, Fn 0.139, 11.5 rev/s (thesis Table 11)
fluid:
  water_density_kgpm3: 998.8
  kinematic_viscosity_m2ps: 1.090e-6
  gravity_mps2: 9.81
hull:
  lpp_m: 5.577
  beam_m: 0.801
  draught_aft_m: 0.228
  draught_fore_m: 0.228
  mass_kg: 672.6
  block_coefficient: 0.661
  midship_coefficient: 0.98
  lcg_m: 2.721
  vcg_m: 0.314
  radius_of_gyration_pitch_m: 1.372   # sqrt(I55 / m) = sqrt(1266.33 / 672.6)
  wetted_surface_m2: 5.438             # benchmark 6.243 m² at 1:59.407, scaled by (59.407/63.65)²
  scale_ratio: 63.65
  resistance:
    table:
      speed_mps: [1.335, 1.401, 1.469, 1.535, 1.602, 1.668]
      resistance_n: [20.34, 22.06, 24.14, 26.46, 28.99, 31.83]
      scale_ratio: 59.407
      form_factor: 0.094
      kinematic_viscosity_m2ps: 1.090e-6
      water_density_kgpm3: 998.8
      wetted_surface_m2: 6.243
      extrapolate_low_speed: true
  interaction:
    wake_fraction: 0.264
    thrust_deduction: 0.081
propeller:
  diameter_m: 0.140
  blade_count: 5
  hub_diameter_ratio: 0.176
  pitch_ratio: 0.959
  expanded_area_ratio: 0.800
  rotation: RIGHT_HANDED
  centre_x_m: 0.1
  centre_z_m: -0.144                   # -(T - 0.6 D)
  open_water:
    table:
      advance_ratio: [0.00, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50,
                      0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00]
      kt: [0.509, 0.492, 0.472, 0.450, 0.427, 0.403, 0.378, 0.353, 0.327, 0.302, 0.276,
           0.250, 0.225, 0.199, 0.172, 0.145, 0.118, 0.089, 0.058, 0.026, -0.009]
      kq: [0.0713, 0.0691, 0.0667, 0.0640, 0.0613, 0.0584, 0.0554, 0.0524, 0.0493, 0.0462, 0.0430,
           0.0398, 0.0366, 0.0333, 0.0299, 0.0264, 0.0228, 0.0191, 0.0151, 0.0109, 0.0065]
      out_of_range: OUT_OF_RANGE_ERROR
  wake:
    hull_boundary_layer: {}
model:
  kind: ACTUATOR_DISK
  activation_time_s: 0.5
  actuator_disk:
    radial_cells: 10
    circumferential_cells: 36
    axial_cells: 2
operation:
  froude_number: 0.139
  surge: SURGE_FIXED
  propeller_speed:
    fixed_rps: 11.5
environment:
  calm: {}
motions:
  mode: MOTIONS_HELD
  geometry:
    stl:
      path: ../data/geometry/DTC-scaled.stl.gz   # from this file's directory
      scale_ratio: 59.407
numerics:
  duration_s: 10
  analysis_start_s: 2
