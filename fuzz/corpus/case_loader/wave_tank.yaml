name: dtc-case3-wave-tank
description: 2-D wave tank, DTC thesis Table 10 case 3 wave (lambda 2.515 m, H 0.119 m)
fluid:
  water_density_kgpm3: 998.8
  kinematic_viscosity_m2ps: 1.090e-6
  gravity_mps2: 9.81
hull:
  lpp_m: 5.577
  beam_m: 0.801
  draught_aft_m: 0.228
  draught_fore_m: 0.228
  block_coefficient: 0.661
  scale_ratio: 63.65
  resistance:
    ittc57:
      form_factor: 0.094
  interaction:
    wake_fraction: 0.0
    thrust_deduction: 0.0
propeller:
  diameter_m: 0.140
  blade_count: 5
  hub_diameter_ratio: 0.176
  pitch_ratio: 0.959
  expanded_area_ratio: 0.800
  rotation: RIGHT_HANDED
  centre_x_m: 0.1
  centre_z_m: -0.144
  open_water:
    table:
      advance_ratio: [0.00, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50,
                      0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00]
      kt: [0.509, 0.492, 0.472, 0.450, 0.427, 0.403, 0.378, 0.353, 0.327, 0.302, 0.276,
           0.250, 0.225, 0.199, 0.172, 0.145, 0.118, 0.089, 0.058, 0.026, -0.009]
      kq: [0.0713, 0.0691, 0.0667, 0.0640, 0.0613, 0.0584, 0.0554, 0.0524, 0.0493, 0.0462, 0.0430,
           0.0398, 0.0366, 0.0333, 0.0299, 0.0264, 0.0228, 0.0191, 0.0151, 0.0109, 0.0065]
      out_of_range: OUT_OF_RANGE_ERROR
model:
  kind: ACTUATOR_DISK
  actuator_disk:
    thickness_over_diameter: 0.15
operation:
  speed_mps: 0.966
  surge: SURGE_FIXED
  propeller_speed:
    fixed_rps: 11.5
environment:
  regular:
    height_m: 0.119
    wavelength_m: 2.515   # 0.451 x 5.577 m
numerics:
  duration_s: 23.0
  wave_ramp_periods: 2
openfoam:
  domain: WAVE_TANK
  wave_theory: STOKES_II
