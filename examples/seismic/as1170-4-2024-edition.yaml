# yaml-language-server: $schema=../../schemas/seismic.schema.json
# A four-storey steel moment frame under the 2024 edition of AS 1170.4 (edition: 2024). No value
# specific to the 2024 edition is built in, because none could be confirmed: a built-in location
# is refused and the engineer gives the hazard factor read from their copy of AS 1170.4:2024
# Table 3.2 (Z = 0.10 here, for the example); every other step applies the 2007 edition with
# Amendment 2, and the sheet says so and warns.
#
# Hand calculation (g = 9.80665 m/s²):
#   Z     = 0.10 (given) ≥ 0.08;  P = 1/500 (IL2, 50 years) → kp = 1.0;  kpZ = 0.10 ≥ 0.08
#   Ce    : Ch = min(3.68, 1.25/T) for 0.1 < T ≤ 1.5 s (Table 6.4); T_c1 = 1.25/3.68 = 0.33967 s
#           Amax = 0.10 × 3.68 = 0.368 g;  Vmax = 0.10 × 1.25 × 9.80665/2π = 195.10 mm/s
#           Dmax = 0.10 × 1.874 × 9.80665/4π² = 46.551 mm
#   T1    = 1.25 × 0.11 × 12^0.75 = 0.1375 × 6.44742 = 0.88652 s (Cl 6.2.3, hn = 12 m)
#   Ch    = 1.25/0.88652 = 1.41001 (velocity branch);  RSA = 0.141001 g
#   Cd    = 0.10 × 1.41001 × 0.67/3 = 0.031490;  V = 0.031490 × 5000 kN = 157.45 kN
#   EDC   : IL2, Ce, 0.08 < kpZ = 0.10 ≤ 0.12, hn = 12 m < 50 m → II (Table 2.1, 2007 form)
command: seismic
project:
  title: Steel frame — AS 1170.4:2024 selected, hazard factor given
  job: EX-SEISMIC-2024
cases:
  - name: Four-storey steel frame, Ce, edition 2024
    edition: 2024
    site:
      hazard_factor: 0.10
      subsoil_class: Ce
    importance_level: 2
    structure:
      height: 12 m
      system: steel_moment_frame
      ductility: 3
      performance_factor: 0.67
      seismic_weight: 5000 kN
    expect:
      kpz: 0.10 ± 0.1%
      max_acceleration: 0.368 g0 ± 0.1%
      max_velocity: 195.10 mm/s ± 0.1%
      max_displacement: 46.551 mm ± 0.1%
      period: 0.88652 s ± 0.1%
      spectral_acceleration: 0.141001 g0 ± 0.1%
      design_coefficient: 0.031490 ± 0.1%
      base_shear: 157.45 kN ± 0.1%
      earthquake_design_category: II
