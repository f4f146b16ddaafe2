# yaml-language-server: $schema=../../schemas/impact.schema.json
# A soft projectile on a stiff target (T < Tm): the generalised model's flat cap (paper
# Section 5, Figure 13) and the 2DOF time history, which governs here. A 20 kg sandbag-like object with contact stiffness 2 kN/m
# (Tm = 2π√(20/2000) = 0.6283 s) at 8 m/s, no rebound, on a 200 kg target with T = 0.20 s.
#
# Hand calculation:
#   V     = 20 × 8 / (20 + 200)                      = 0.72727 m/s      (Eq. 4a, ν = 0)
#   Fpeak = 200 × (2π/0.62832) × 0.72727 = 200 × 10 × 0.72727 = 1454.5 N
#   Δ     = (1454.5/200) / (2π/0.20)² = 7.2727 / 986.96      = 7.369 mm
#   hard  : A = 2π × 0.72727/0.20 = 22.848 m/s², F = 4569.6 N, Δ = 23.15 mm
#
# The design values are the envelope of the models the sheet runs. The 2DOF time history
# (Section 5, Figure 9) gives a larger support reaction R = K·x + c·ẋ (spring and dashpot)
# than the flat cap: 2266.41 N at t = 0.1511 s, and Δ = 11.479 mm at 0.1524 s (K·Δ =
# 2265.86 N), from an independent numerical integration (scipy solve_ivp, DOP853, rtol 1e-11,
# with event location for the contact and the reaction's peak). Both peaks come before the
# contact reaches its largest compression (0.158 s), so they lie on the loading branch of the
# contact and are the same for any restitution ν: the elastic integration holds for ν = 0.
# The generalised model is therefore 1454.5 / 2266.41 = 0.64 of the time history here, and
# the sheet warns.
command: impact
project:
  title: Soft projectile on a stiff target (T < Tm)
  job: EX-IMPACT-2
cases:
  - name: Sandbag on a stiff bracket
    projectile:
      mass: 20 kg
      velocity: 8 m/s
      restitution: 0
      stiffness: 2 kN/m
    target:
      mass: 200 kg
      period: 0.20 s
      damping: 2 %
    expect:
      target_velocity: 0.72727 m/s ± 0.1%
      projectile_period: 0.62832 s ± 0.1%
      peak_force_cap: 1454.5 N ± 0.1%
      simplified_force: 1.4545 kN ± 0.1%
      reaction_force: 2266.41 N ± 0.01%
      th_reaction_force: 2266.41 N ± 0.01%
      displacement: 11.479 mm ± 0.01%
      governing_model: time history (2DOF)
      hard_force: 4569.6 N ± 0.1%
      hard_displacement: 23.15 mm ± 0.1%
