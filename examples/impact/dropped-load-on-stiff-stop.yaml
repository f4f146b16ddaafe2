# yaml-language-server: $schema=../../schemas/impact.schema.json
# A dropped heavy object keeps its weight: a 2 t load falls 0.3 m onto a stiff stop of 150 kg
# effective mass on 8 MN/m with 5 % damping, no rebound (hard, plastic impact). The projectile
# is given by its drop height, so it moves downward (direction: downward by default) and its
# weight mg acts on it in every phase of the time history: moving with the stop, and in flight
# after the stop throws it off, so that it falls back and strikes again until it rests on it.
#
# Hand calculation (g = 9.80665 m/s²):
#   V0   = √(2 × 9.80665 × 0.3)                              = 2.42569 m/s
#   V    = 2000 × 2.42569 / (2000 + 150)                     = 2.25646 m/s   (Eq. 4a, ν = 0)
#   mg   = 2000 × 9.80665 = 19.613 kN;  x_st = mg/K = 19613.3 / 8e6 = 2.4517 mm
#   ω    = √(K/(m + M)) = √(8e6 / 2150)                      = 61.000 rad/s;  V/ω = 36.991 mm
#   undamped plastic drop (closed form, the load riding on the stop):
#     x_max = x_st + √(x_st² + (V/ω)²) = 2.4517 + 37.073     = 39.524 mm;  K·x_max = 316.19 kN
#   5 % damping of the stop is 0.05 × √(150/2150) = 1.32 % of the pair moving together; it lowers
#     the first peak by about e^(−π × 0.0132/2) = 0.979                 ≈ 309.7 kN
#   The independent numerical solution (scipy solve_ivp, DOP853, rtol 1e-10, every separation
#   and plastic re-impact located as an event; tests/test_contact.py) gives the support reaction
#   R = K·x + c·ẋ = 309.749 kN, Δ = 38.706 mm (K·Δ = 309.648 kN), the stop's largest physical
#   acceleration 462.455 m/s² and the largest reverse reaction −69.368 kN.
#   Without the weight the same time history gives K·Δ = 289.9 kN: 6.4 % less.
#   Section 4 hard model (weightless, m ≪ M): T = 2π√(150/8e6) = 0.027207 s,
#     A = 2π × 2.25646 / 0.027207 = 521.11 m/s², F = 150 × 521.11 = 78.166 kN: far below, warned.
command: impact
project:
  title: Dropped load on a stiff stop
  job: EX-IMPACT-9
  revision: A
cases:
  - name: 2 t load dropped 0.3 m onto a stiff stop
    projectile:
      mass: 2 t
      drop_height: 0.3 m
      restitution: 0
    target:
      mass: 150 kg
      stiffness: 8 MN/m
      damping: 5 %
    expect:
      impact_velocity: 2.42569 m/s ± 0.01%
      target_velocity: 2.25646 m/s ± 0.01%
      hard_force: 78.166 kN ± 0.01%
      th_reaction_force: 309.749 kN ± 0.01%
      reaction_force: 309.749 kN ± 0.01%
      displacement: 38.706 mm ± 0.01%
      th_acceleration: 462.455 m/s^2 ± 0.01%
      th_reaction_force_min: -69.368 kN ± 0.01%
      governing_model: rigid-contact limit (2DOF)
