# yaml-language-server: $schema=../../schemas/impact.schema.json
# A 20 kg toolbox falls 15 m onto the midspan of a 6 m simply supported 310UB40.4 canopy beam
# (bending about its major axis), ζ = 2 %, no rebound. The beam is described by its section
# dimensions — OneSteel "Hot Rolled and Structural Steel Products", 3rd ed. (2003), Table 15:
# 310UB40.4, d = 304, bf = 165, tf = 10.2, tw = 6.1, r1 = 11.4 mm (published Ag = 5210 mm²,
# Ix = 86.4 × 10⁶ mm⁴) — and runs with both idealisations of its effective mass.
#
# Hand calculation (E = 200 GPa, ρ = 7850 kg/m³, AS 4100-1998 Cl 2.2.4; g = 9.80665 m/s²):
#   A   = 2·165·10.2 + 283.6·6.1 + 4·(1 − π/4)·11.4²             = 5207.5 mm²
#   Ix  = (165·304³ − 158.9·283.6³)/12 + 4[I_r + A_r·(152 − 10.2 − 2.546)²]
#       = 84.261e6 + 4[127 + 27.89·139.25²]                        = 86.42 × 10⁶ mm⁴
#   μ   = 7850 · 5.2075e-3                                         = 40.88 kg/m
#   K   = 48EI/L³ = 48 · 200e9 · 86.42e-6 / 6³                    = 3841 kN/m
#   M_R = (17/35) μL = 0.48571 · 40.88 · 6                         = 119.1 kg
#   M_1 = μL/2 (φ = sin πx/L)                                      = 122.6 kg
#   K_1 = π⁴EI / (2L³)                                              = 3897 kN/m
#   V0  = √(2 · 9.80665 · 15)                                      = 17.152 m/s
#   V   = 20 · 17.152 / (20 + 119.13)                              = 2.4656 m/s   (Eq. 4a, Rayleigh)
#   hard model: F = M·2πV/T, T = 2π√(119.13/3.8411e6) = 0.03499 s  = 52.74 kN
#   rigid contact, the toolbox falling onto the beam keeps its weight mg = 196.1 N (a downward
#     projectile): x_st = mg/K = 0.0511 mm, V/ω = 2.4656/√(3.8411e6/139.13) = 14.839 mm; undamped
#     (plastic drop) F = K·(x_st + √(x_st² + (V/ω)²)) = 3.8411e6 · 14.890e-3      = 57.19 kN;
#     2 % damping of the beam is ζ√(M/(m + M)) = 1.85 % of the pair moving together, lowering the
#     first peak by about e^(−π·0.0185/2) = 0.971                     ≈ 55.6 kN   (sheet: 55.61 kN,
#     the reaction K·x + c·ẋ; without the weight it would be 55.38 kN)
#   modal idealisation: V = 20·17.152/142.64 = 2.405 m/s, F ≈ 2.405·√(3.8975e6·142.64)·0.971 = 55.1 kN
#   envelope: the Rayleigh idealisation governs; R1 = R2 = F/2; M = FL/4 = 55.6·6/4 = 83.4 kN·m
command: impact
project:
  title: Canopy beam — dropped toolbox
  job: EX-IMPACT-8
  revision: A
cases:
  - name: 20 kg toolbox dropped 15 m on a 310UB40.4 canopy beam
    projectile:
      mass: 20 kg
      drop_height: 15 m
      restitution: 0
    target:
      member:
        support: simply-supported
        length: 6 m
        impact_at: 3 m
        section:
          shape: i-section
          depth: 304 mm
          flange_width: 165 mm
          flange_thickness: 10.2 mm
          web_thickness: 6.1 mm
          root_radius: 11.4 mm
          axis: major
        material: steel
        effective_mass: both
      damping: 2 %
    expect:
      section_area: 5207.5 mm^2 ± 0.01%
      section_second_moment: 86.425e6 mm^4 ± 0.01%
      mass_per_length: 40.879 kg/m ± 0.01%
      target_stiffness: 3841.1 kN/m ± 0.01%
      target_mass_rayleigh: 119.13 kg ± 0.01%
      target_mass_modal: 122.64 kg ± 0.01%
      target_stiffness_modal: 3897.5 kN/m ± 0.01%
      impact_velocity: 17.152 m/s ± 0.01%
      target_velocity: 2.4656 m/s ± 0.01%
      hard_force: 52.74 kN ± 0.05%
      reaction_force: 55.6 kN ± 1%
      max_moment: 83.4 kN*m ± 1%
      max_moment_at: 3 m ± 0.01%
