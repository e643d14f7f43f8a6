# 14 000 TEU Post-Panamax container ship at full scale: sea trial (thesis
# Tables 3-4): TA 10.5 m, TF 7.5 m, 21.908 kn, calm water. Measured: 87 rpm
# and shaft power 38 200 kW; the thesis's AD CFD (at 87 rpm) 40 257.8 kW.
# The case predicts the power needed for the trial speed: self-propulsion
# search (T(1 - t) = R + R_air), n then held; compare n with 87 rpm. The
# thesis's way, at 87 rpm: --set operation.propeller_speed.fixed_rpm=87.
#
# The lines are proprietary: every hull input is from the particulars of
# thesis Tables 1 and 13 by a documented rule, and the resistance and
# hull-propeller interaction come from Holtrop & Mennen.
# - Displacement at the trial draughts (Table 3's 34 301 t is implausible,
#   docs/validation/cases.md C1): design volume 173 893 m³ at T = 14 m less the
#   waterplane-area layer, ∇ = ∇d − CWP·L·B·(Td − T) with CWP 0.86 and mean
#   T = 9.0 m, i.e. 96 948 m³ (CB 0.602 on Lpp).
# - LCB: 0 % (Holtrop's neutral value; the lines are not known).
# - Bulb: ABT = 0.08 B T_F, hB = 0.4 T_F (typical container-ship bulb;
#   Kracht 1978 ranges); transom dry at trial draught; Cstern 0 (normal).
# - Appendages: rudder, both sides, 2 × 0.015 L T, (1+k2) = 1.5 (Holtrop).
# - Superstructure: A_T = B × (depth − T) + deckhouse 40 m × 30 m with a
#   depth of 29.9 m (typical for this size), no containers on deck at the
#   trial: 51.2 × 20.9 + 1200 = 2270 m²; Cx 0.8.
# - Propeller: Wageningen B5-43, the pitch ratio through the thesis's
#   open-water verification point (Table 2: J 0.7, KT 0.1708), P/D 0.95214
#   from bseries_pitch_ratio_for_kt (tests/validation recomputes it); with
#   the Reynolds correction at the trial's Rn. Centre 0.6 D above the keel,
#   0.017 Lpp forward of the AP.
name: teu14000-sea-trial
description: 14 000 TEU container ship sea trial at 21.908 kn, self-propulsion point (thesis Tables 3-4)
fluid:
  water_density_kgpm3: 1025.0
  kinematic_viscosity_m2ps: 1.1883e-6
  gravity_mps2: 9.81
hull:
  lpp_m: 349.5
  beam_m: 51.2
  draught_aft_m: 10.5
  draught_fore_m: 7.5
  displacement_volume_m3: 96948
  block_coefficient: 0.602
  midship_coefficient: 0.983
  waterplane_coefficient: 0.86
  lcb_percent_lpp: 0.0
  bulb_transverse_area_m2: 30.7       # 0.08 × 51.2 × 7.5
  bulb_centre_height_m: 3.0           # 0.4 × 7.5
  transom_area_m2: 0.0
  stern_shape_coefficient: 0
  appendage_area_m2: 94.5             # 2 × 0.015 × 349.5 × 9.0
  appendage_form_factor: 1.5
  scale_ratio: 1
  resistance:
    holtrop:
      variant: "1984"
  superstructure:
    frontal_area_m2: 2270
    drag_coefficient: 0.8
propeller:
  diameter_m: 9.4
  blade_count: 5
  hub_diameter_ratio: 0.18
  pitch_ratio: 0.95214
  expanded_area_ratio: 0.43
  rotation: RIGHT_HANDED
  centre_x_m: 5.94                    # 0.017 × 349.5
  centre_z_m: -4.86                   # -(TA - 0.6 D)
  open_water:
    bseries:
      reynolds_correction: true
  wake:
    uniform: {}   # no hull surface to measure a stern boundary layer from (the parametric hull has no stern lines)
model:
  kind: ACTUATOR_DISK
operation:
  speed_kn: 21.908
  surge: SURGE_FIXED
  propeller_speed:
    self_propulsion: {}
environment:
  calm: {}
numerics:
  duration_s: 60
  analysis_start_s: 10
