"""The multi-mode member impact (actions_cli.mechanics.multimode) against independent solutions:
an exact time history of the full finite-element model written here (each phase's
equations are linear: scipy's matrix exponential), the
single-mode engine (one mode), the static solution (a very soft projectile), the energy balance
(ζ = 0) and the dynamic equilibrium of the member at every instant."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sl
from scipy.integrate import simpson, solve_ivp
from scipy.optimize import brentq

from actions_cli.mechanics import beams, contact, modes, multimode

EI = 200e9 * 86.4e-6  # N·m², I = 86.4×10⁶ mm⁴, E = 200 GPa
MU = 7850.0 * 5210e-6  # kg/m, A = 5210 mm², ρ = 7850 kg/m³
L = 6.0


def _hermite(h, EI=EI, mu=MU):
    k = (
        np.array(
            [
                [12, 6 * h, -12, 6 * h],
                [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                [-12, -6 * h, 12, -6 * h],
                [6 * h, 2 * h * h, -6 * h, 4 * h * h],
            ]
        )
        / h**3
    )
    m = (
        h
        / 420
        * np.array(
            [
                [156, 22 * h, 54, -13 * h],
                [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                [54, 13 * h, 156, -22 * h],
                [-13 * h, -3 * h * h, -22 * h, 4 * h * h],
            ]
        )
    )
    return EI * k, mu * m


HELD = {"pinned-pinned": (0, -2), "cantilever": (0, 1), "propped": (0, 1, -2), "fixed-fixed": (0, 1, -2, -1)}


def _affine_phase(A, b0, t, i, t0, y0, events, Y):
    """One phase of y' = A y + b0 (affine: solved exactly by the matrix exponential of the
    augmented system, scipy.linalg.expm) from (t0, y0), written into Y at the samples t[i:] until
    the first event (row, offset, sense): row·y + offset crosses zero rising (sense +1) or falling
    (−1), located by brentq on the exact solution. Returns (the first sample not written, the
    event's time and state, the index of the event that ended it or None at the end of t)."""
    n = y0.size
    Z = np.zeros((n + 1, n + 1))
    Z[:n, :n], Z[:n, n] = A, b0

    def advance(y, tau):
        E = sl.expm(Z * tau)
        return E[:n, :n] @ y + E[:n, n]

    E = sl.expm(Z * (t[1] - t[0]))
    step, shift = E[:n, :n], E[:n, n]
    events = list(events)
    before_t, before = t0, y0
    while i < t.size:
        after = (
            before
            if t[i] == before_t
            else (advance(before, t[i] - before_t) if before_t == t0 else step @ before + shift)
        )
        hits = []
        for e, (row, offset, sense) in enumerate(events):
            g0, g1 = row @ before + offset, row @ after + offset
            if (sense < 0 and g0 > 0 >= g1) or (sense > 0 and g0 < 0 <= g1):
                tau = brentq(
                    lambda s, row=row, offset=offset, y=before: row @ advance(y, s) + offset,
                    0.0,
                    t[i] - before_t,
                    xtol=1e-15,
                )
                hits.append((tau, e))
        if hits:
            tau, e = min(hits)
            return i, before_t + tau, advance(before, tau), e
        Y[:, i] = after
        before_t, before, i = t[i], after, i + 1
    return i, before_t, before, None


def full_fe_reference(
    support, a, m, k, zeta, v0, nu=1.0, EI=EI, mu=MU, L=L, elements=12, duration=0.2, samples=30000, g=0.0
):
    """The full finite-element model (every degree of freedom, modal damping ζ in all its modes)
    with the bilinear hysteretic contact (loading k, unloading k/ν² from δmax(1 − ν²)), integrated
    exactly phase by phase (each phase is a linear system with a constant load: the matrix
    exponential of scipy.linalg.expm on the sampling step; events by brentq) to separation and on
    through the free vibration; forces by equilibrium of the member under the contact and inertia
    forces. ``g``: the gravity on a downward projectile (its weight m·g in every phase; the
    member's own weight in equilibrium)."""
    x = np.linspace(0.0, L, elements + 1)
    nd = 2 * x.size
    K, M, els = np.zeros((nd, nd)), np.zeros((nd, nd)), []
    for e in range(elements):
        ke, me = _hermite(x[e + 1] - x[e], EI, mu)
        s = slice(2 * e, 2 * e + 4)
        K[s, s] += ke
        M[s, s] += me
        els.append((ke, me))
    held = sorted(d % nd for d in HELD[support])
    free = np.array([d for d in range(nd) if d not in held])
    Kf, Mf = K[np.ix_(free, free)], M[np.ix_(free, free)]
    w2, Phi = sl.eigh(Kf, Mf)
    C = Mf @ Phi @ np.diag(2 * zeta * np.sqrt(w2)) @ Phi.T @ Mf
    ia = int(np.flatnonzero(free == 2 * round(a / L * elements))[0])
    nf, Minv = free.size, np.linalg.inv(Mf)

    def system(kc):  # N = kc (δ − δ0), δ = x_p − u_a: +N on the member at a, −N on the projectile
        A = np.zeros((2 * nf + 2, 2 * nf + 2))
        A[: nf + 1, nf + 1 :] = np.eye(nf + 1)
        A[nf + 1 : 2 * nf + 1, :nf] = -Minv @ Kf
        A[nf + 1 : 2 * nf + 1, nf + 1 : 2 * nf + 1] = -Minv @ C
        A[nf + 1 : 2 * nf + 1, nf] += Minv[:, ia] * kc
        A[nf + 1 : 2 * nf + 1, ia] -= Minv[:, ia] * kc
        A[2 * nf + 1, nf] -= kc / m
        A[2 * nf + 1, ia] += kc / m
        b = np.zeros(2 * nf + 2)
        b[nf + 1 : 2 * nf + 1] = -Minv[:, ia] * kc
        b[2 * nf + 1] = kc / m
        return A, b  # y' = A y + b·δ0 + gravity

    delta, rate = np.zeros(2 * nf + 2), np.zeros(2 * nf + 2)
    delta[nf], delta[ia], rate[2 * nf + 1], rate[nf + 1 + ia] = 1.0, -1.0, 1.0, -1.0
    t = np.linspace(0.0, duration, samples)
    Y, N = np.zeros((2 * nf + 2, t.size)), np.zeros(t.size)
    y = np.zeros(2 * nf + 2)
    y[2 * nf + 1] = v0
    t0, i, state, d_max = 0.0, 0, "load", 0.0  # i: the first sample at or after t0
    while i < t.size:
        dp = d_max * (1 - nu**2)
        if state == "load":
            kc, d0 = k, 0.0
            events = {"apart": (delta, -dp, -1)}
            if nu < 1:
                events["unload"] = (rate, 0.0, -1)
        elif state == "unload":
            kc, d0 = k / nu**2, dp
            events = {"apart": (delta, -dp, -1), "load": (delta, -d_max, 1)}
        else:
            kc, d0 = 0.0, 0.0
            events = {"contact": (delta, -dp, 1)}
        A, b = system(kc)
        b0 = b * d0
        b0[2 * nf + 1] += g
        end = _affine_phase(A, b0, t, i, t0, y, events.values(), Y)
        N[i : end[0]] = kc * (Y[nf, i : end[0]] - Y[ia, i : end[0]] - d0)
        i, t0, y, fired = end
        if fired is not None:
            state = list(events)[fired]
            if state == "unload":
                d_max = float(delta @ y)
            if state == "contact":
                state = "load" if d_max == 0.0 or nu == 1 else "unload"
    u, ud = Y[:nf], Y[nf + 1 : 2 * nf + 1]
    F = np.zeros((nf, t.size))
    F[ia] = N
    udd = Minv @ (F - C @ ud - Kf @ u)
    us = np.linalg.solve(Kf, F - Mf @ udd)  # the member's state under the contact and inertia forces
    U, Acc = np.zeros((nd, t.size)), np.zeros((nd, t.size))
    U[free], Acc[free] = us, udd
    trans = [d for d in held if d % 2 == 0]
    R = -(K[trans] @ U + M[trans] @ Acc)
    moment = []
    for e, (ke, me) in enumerate(els):
        f = ke @ U[2 * e : 2 * e + 4] + me @ Acc[2 * e : 2 * e + 4]
        if e == 0:
            moment.append(-f[1])
        moment.append(f[3])
    return {
        "N": N.max(),
        "R": np.abs(R).max(axis=1),
        "M": np.abs(np.array(moment)).max(axis=1),
        "x": x,
        "w": np.abs(u[ia]).max(),
    }


@pytest.mark.slow
@pytest.mark.parametrize(
    "support, a, nu",
    [("pinned-pinned", 3.0, 1.0), ("pinned-pinned", 1.5, 1.0), ("cantilever", 6.0, 1.0), ("pinned-pinned", 2.0, 0.6)],
)
def test_against_full_finite_element_time_integration(support, a, nu):
    ref = full_fe_reference(support, a, 20.0, 5e5, 0.02, 10.0, nu=nu)
    fe = multimode.member_fe(support, EI, MU, L, a)
    run = multimode.select_modes(fe, "auto", 20.0, 5e5, nu, 0.02, 10.0).used
    assert run.contact_force == pytest.approx(ref["N"], rel=0.01)
    np.testing.assert_allclose(run.reactions, ref["R"], rtol=0.01)
    assert run.max_moment == pytest.approx(ref["M"].max(), rel=0.01)
    envelope = np.maximum(run.moment_max, -run.moment_min)
    np.testing.assert_allclose(np.interp(ref["x"], fe.x, envelope), ref["M"], atol=0.01 * ref["M"].max())


def test_the_exact_phase_of_the_reference_is_solve_ivps():
    """The reference's exact phase (matrix exponential, brentq events) against solve_ivp (DOP853) on
    a damped two-mass chain under a constant load, to the first fall of the first mass's speed
    through zero, the event the reference's unloading uses."""
    k1, k2, m1, m2, c, f = 4.0e5, 2.0e5, 30.0, 10.0, 40.0, 1.0e3
    A = np.array(
        [
            [0, 0, 1, 0],
            [0, 0, 0, 1],
            [-(k1 + k2) / m1, k2 / m1, -c / m1, c / m1],
            [k2 / m2, -k2 / m2, c / m2, -c / m2],
        ]
    )
    b0 = np.array([0.0, 0.0, 0.0, f / m2])
    y0 = np.array([0.0, 0.0, 2.0, -1.0])
    t = np.linspace(0.0, 0.05, 2001)
    Y = np.zeros((4, t.size))
    speed = np.array([0.0, 0.0, 1.0, 0.0])
    end, t_event, y_event, fired = _affine_phase(A, b0, t, 0, 0.0, y0, [(speed, 0.0, -1)], Y)

    def falls(t, y):
        return y[2]

    falls.terminal, falls.direction = True, -1
    sol = solve_ivp(
        lambda t, y: A @ y + b0,
        (0.0, 0.05),
        y0,
        method="DOP853",
        rtol=1e-11,
        atol=1e-13,
        events=falls,
        dense_output=True,
    )
    assert fired == 0 and t_event == pytest.approx(sol.t_events[0][0], rel=1e-9)
    np.testing.assert_allclose(y_event, sol.y_events[0][0], rtol=1e-8, atol=1e-11)
    assert t[end - 1] <= t_event < t[end]
    np.testing.assert_allclose(Y[:, :end], sol.sol(t[:end]), rtol=1e-8, atol=1e-11)


def test_reference_beam_of_the_brief():
    """20 kg at 10 m/s, k = 500 kN/m, ν = 1 at midspan, ζ = 2 %: the independent fine-mesh values
    29.6 kN (contact), 59.4 kN·m (moment); reactions 29.0 kN (this finite-element reference, 12 elements:
    29.03 kN)."""
    fe = multimode.member_fe("pinned-pinned", EI, MU, L, 3.0)
    run = multimode.select_modes(fe, "auto", 20.0, 5e5, 1.0, 0.02, 10.0).used
    assert run.contact_force == pytest.approx(29.6e3, rel=0.005)
    assert run.max_moment == pytest.approx(59.4e3, rel=0.005)
    assert run.max_moment_at == pytest.approx(3.0)
    np.testing.assert_allclose(run.reactions, 29.03e3, rtol=0.002)


@pytest.mark.parametrize("nu", [1.0, 0.6])
def test_one_mode_is_the_single_mode_engine(nu):
    """Without the static correction one mode is the modal idealisation (M₁, K₁) of the single-mode engine."""
    fe = multimode.member_fe("pinned-pinned", EI, MU, L, 2.0)
    mode = modes.fundamental_mode("pinned-pinned", EI, MU, L, 2.0)
    run = multimode.multimode_impact(fe, 1, 20.0, 5e5, nu, 0.03, 10.0, static_correction=False)
    sdof = contact.hysteretic_contact(20.0, 5e5, mode.mass, mode.stiffness, 0.03, 10.0, nu)
    assert run.contact_force == pytest.approx(sdof.contact_force, rel=1e-7)
    assert run.displacement == pytest.approx(sdof.displacement, rel=1e-7)


def test_one_mode_with_static_correction_is_a_series_contact_spring():
    """With the static correction (ν = 1) the modes left out are a spring in series with the contact."""
    fe = multimode.member_fe("cantilever", EI, MU, L, 4.0)
    r_a = fe.flexibility - fe.phi_a[0] ** 2 / fe.omega[0] ** 2
    M1, K1 = 1.0 / fe.phi_a[0] ** 2, fe.omega[0] ** 2 / fe.phi_a[0] ** 2
    run = multimode.multimode_impact(fe, 1, 20.0, 5e5, 1.0, 0.02, 10.0)
    sdof = contact.hysteretic_contact(20.0, 5e5 / (1.0 + 5e5 * r_a), M1, K1, 0.02, 10.0, 1.0)
    assert run.contact_force == pytest.approx(sdof.contact_force, rel=1e-7)


@pytest.mark.parametrize("support, a", [("pinned-pinned", 2.0), ("fixed-fixed", 1.5), ("propped", 4.0)])
def test_very_soft_projectile_tends_to_the_static_solution(support, a):
    """Tm ≫ T1: the member responds statically to the contact force (Roark's point-load cases)."""
    fe = multimode.member_fe(support, EI, MU, L, a)
    m = 200.0
    k = m * (2 * np.pi / (60 * 2 * np.pi / fe.omega[0])) ** 2  # Tm = 60 T1
    run = multimode.multimode_impact(fe, 4, m, k, 1.0, 0.05, 0.5)
    static = beams.point_load_effects(support, run.contact_force, L, a)
    np.testing.assert_allclose(run.reactions, np.abs(static.reactions), rtol=0.01)
    assert run.max_moment == pytest.approx(abs(static.max_moment), rel=0.01)


def test_energy_balance_undamped():
    fe = multimode.member_fe("pinned-pinned", EI, MU, L, 2.5)
    m, k, v0 = 20.0, 5e5, 10.0
    run = multimode.multimode_impact(fe, 6, m, k, 1.0, 0.0, v0, duration=0.08)
    t = np.linspace(0.0, 0.08, 2001)
    th = run.time_history(t)
    w = fe.omega[:6][:, None]
    modal = 0.5 * (th["q_dot"] ** 2 + w**2 * th["q"] ** 2).sum(axis=0)
    vp = np.gradient(th["x_projectile"], t)
    r_a = fe.flexibility - np.sum(fe.phi_a[:6] ** 2 / fe.omega[:6] ** 2)
    spring = 0.5 * th["contact_force"] ** 2 * (1.0 / k + r_a)  # contact spring and the modes left out
    total = 0.5 * m * vp**2 + modal + spring
    np.testing.assert_allclose(total[5:-5], 0.5 * m * v0**2, rtol=2e-4)


def test_reactions_and_inertia_balance_the_contact_force():
    """At every instant ΣR + ∫μẅ dx = N (the inertia integrated here from the nodal accelerations)."""
    fe = multimode.member_fe("pinned-pinned", EI, MU, L, 1.5)
    run = multimode.multimode_impact(fe, 5, 20.0, 5e5, 0.7, 0.02, 10.0)
    t = np.linspace(0.0, run.end_time, 400)
    th = run.time_history(t)
    w_dd = fe.node_shapes[:5].T @ th["q_ddot"]  # node × time
    inertia = MU * simpson(w_dd, x=fe.x, axis=0)
    np.testing.assert_allclose(
        th["reactions"].sum(axis=0) + inertia, th["contact_force"], atol=2e-3 * run.contact_force
    )


def test_undamped_free_vibration_fails_loudly(monkeypatch):
    monkeypatch.setattr(multimode, "MAX_WINDOWS", 2_000)  # the limit is reached as with 20 000, sooner
    fe = multimode.member_fe("pinned-pinned", EI, MU, L, 3.0)
    with pytest.raises(contact.IncompleteRunError, match="undamped"):
        multimode.multimode_impact(fe, 3, 20.0, 5e5, 1.0, 0.0, 10.0)


MEMBER = (
    "{support: simply-supported, length: 6 m, impact_at: 3 m, material: steel, "
    "section: {shape: properties, second_moment: 86.4e6 mm^4, area: 5210 mm^2}%s}"
)


@pytest.mark.parametrize(
    "projectile, member, fragments",
    [
        (
            "{mass: 20 kg, velocity: 10 m/s, restitution: 1}",
            MEMBER % ", analysis: multi-mode",
            ["target.member.analysis", "needs a soft projectile", "no finite answer", "'stiffness' or 'period'"],
        ),
        (
            "{mass: 20 kg, velocity: 10 m/s, restitution: 1, stiffness: 500 kN/m}",
            MEMBER % ", modes: 4",
            ["cases[0].target.member", "'modes' is for a multi-mode analysis"],
        ),
        (
            "{mass: 20 kg, velocity: 10 m/s, restitution: 1, stiffness: 500 kN/m}",
            MEMBER % ", analysis: multi-mode, modes: 0",
            ["cases[0].target.member.modes"],
        ),
    ],
    ids=["hard-projectile", "modes-without-multi-mode", "zero-modes"],
)
def test_bad_multi_mode_input_exits_2(tmp_path, cli, projectile, member, fragments):
    from conftest import assert_rejected

    path = tmp_path / "bad.yaml"
    path.write_text(
        f"command: impact\ncases:\n  - name: c\n    projectile: {projectile}\n    target: {{member: {member}}}\n",
        encoding="utf-8",
    )
    out = tmp_path / "reports"
    assert_rejected(cli("impact", path, "-o", out), path, out, fragments)


def test_multi_mode_sheet_design_values_are_the_envelope(cli, tmp_path):
    """The beam example: static reactions F/2 below the multi-mode ones (warned), static moment above."""
    import json

    from conftest import EXAMPLES

    result = cli("impact", EXAMPLES / "impact" / "multi-mode-soft-projectile-on-beam.yaml", "--json", "-o", tmp_path)
    data = json.JSONDecoder().raw_decode(result.stdout)[0]
    case = data["cases"][0] if "cases" in data else data
    res = case["results"]
    modal = [r["value"] for r in res["modal_support_reactions"]]
    assert [r["value"] for r in res["support_reactions"]] == modal
    assert res["max_moment"]["value"] > res["modal_max_moment"]["value"]
    # the design shear: the larger of the static shear (the reactions' F/2) and the multi-mode max |V|
    assert res["max_shear"]["value"] == res["modal_shear"]["value"] > res["reaction_force"]["value"] / 2
    assert sum("reaction at support" in w and "below the multi-mode one" in w for w in case["warnings"]) == 2
    assert sum("equivalent static shear" in w for w in case["warnings"]) == 1


G = 9.80665


@pytest.mark.parametrize("nu, v0, zeta", [(1.0, 3.0, 0.03), (0.6, 10.0, 0.03), (0.3, 5.0, 0.05)])
def test_one_mode_with_weight_is_the_single_mode_engine(nu, v0, zeta):
    """A downward projectile: one mode without the static correction is the single-mode engine with
    the weight m·g in every phase (contact and flight), bounce for bounce, to rest."""
    fe = multimode.member_fe("pinned-pinned", EI, MU, L, 2.0)
    mode = modes.fundamental_mode("pinned-pinned", EI, MU, L, 2.0)
    run = multimode.multimode_impact(fe, 1, 20.0, 5e5, nu, zeta, v0, static_correction=False, g=G)
    sdof = contact.hysteretic_contact(20.0, 5e5, mode.mass, mode.stiffness, zeta, v0, nu, g=G)
    assert run.settled and sdof.settled
    assert run.contacts == sdof.contacts > 1
    assert run.contact_force == pytest.approx(sdof.contact_force, rel=1e-7)
    assert run.displacement == pytest.approx(sdof.displacement, rel=1e-7)


def test_a_projectile_at_rest_on_the_member_is_its_static_state():
    """The contact phase's particular solution is the member at rest under N = mg: a projectile
    placed there with no speed stays (the phase is affine, solved exactly)."""
    fe = multimode.member_fe("cantilever", EI, MU, L, 4.0)
    s = multimode._Model(20.0, fe.omega[:4].copy(), fe.phi_a[:4].copy(), 0.02, 0.0, G)
    y0 = np.zeros(10)
    phase = multimode._spring(s, y0, 5e5, 0.0)
    y_eq = phase.c0
    rest = multimode._spring(s, y_eq, 5e5, 0.0)
    y, yd, _ = rest.derivs(np.linspace(0.0, 0.5, 7))
    np.testing.assert_allclose(y, np.tile(y_eq, (7, 1)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(yd, 0.0, atol=1e-12)
    assert rest.contact_force(y_eq[None, :])[0] == pytest.approx(20.0 * G, rel=1e-12)
    static = np.sum(fe.phi_a[:4] ** 2 / fe.omega[:4] ** 2) * 20.0 * G  # w(a) of the modes kept under mg
    assert float(y_eq[1:5] @ fe.phi_a[:4]) == pytest.approx(static, rel=1e-12)


@pytest.mark.slow
def test_weight_against_full_finite_element_time_integration():
    """The canopy example's dropped bundle (weight in every phase) against the exact time history of the full model."""
    EI_c, mu_c, v0 = 200e9 * 23.6e-6, 7850 * 3230e-6 + 25.0, (2 * G * 4.0) ** 0.5
    ref = full_fe_reference("cantilever", 3.0, 15.0, 1.5e5, 0.02, v0, 0.5, EI_c, mu_c, 3.0, duration=0.5, g=G)
    fe = multimode.member_fe("cantilever", EI_c, mu_c, 3.0, 3.0)
    run = multimode.select_modes(fe, "auto", 15.0, 1.5e5, 0.5, 0.02, v0, g=G).used
    assert run.settled and run.contacts > 2
    assert run.contact_force == pytest.approx(ref["N"], rel=0.005)
    np.testing.assert_allclose(run.reactions, ref["R"], rtol=0.01)
    assert run.max_moment == pytest.approx(ref["M"].max(), rel=0.01)
    assert run.displacement == pytest.approx(ref["w"], rel=0.005)
    weightless = multimode.select_modes(fe, "auto", 15.0, 1.5e5, 0.5, 0.02, v0).used
    assert run.contact_force > weightless.contact_force * 1.005  # the weight moves it


def test_a_downward_projectile_keeps_its_weight_on_the_multi_mode_sheet():
    """A dropped projectile's multi-mode run carries m·g in every phase: no warning that it is left
    out, and the run-end step says it acts."""
    from conftest import EXAMPLES

    from actions_cli import runner

    loaded = runner.load_file(EXAMPLES / "impact" / "multi-mode-canopy-cantilever.yaml", None)
    (sheet,) = runner.compute(loaded)
    assert not [w for w in sheet.warnings if "weight" in w and "multi-mode" in w]
    step = next(s for s in sheet.steps if s.title == "Peak contact force, multi-mode")
    assert "m·g = 0.1471 kN acts in every phase" in step.note  # 15 kg × 9.80665 m/s²
    assert "rests on the member for good" in step.note
    # the histories figure is drawn to twice the latest peak's time, not through every bounce to rest
    from actions_cli.commands.impact import multimode as sheet_multimode

    run = sheet.solution.multimode.run
    assert run.settled and run.time_of_last_peak < sheet_multimode.history_end(run) < run.end_time
    assert sheet_multimode.history_end(run) == pytest.approx(2 * run.time_of_last_peak)
    assert any("the smaller bounces that follow, down to rest, are not drawn" in f.caption for f in sheet.figures)


def test_a_dropped_projectile_that_never_rests_fails_loudly(monkeypatch):
    """ζ = 0 and ν = 1: the projectile bounces on the member for ever; the run never reports a peak."""
    monkeypatch.setattr(multimode, "MAX_PHASES", 60)
    fe = multimode.member_fe("pinned-pinned", EI, MU, L, 3.0)
    with pytest.raises(contact.IncompleteRunError, match="still bouncing on the member"):
        multimode.multimode_impact(fe, 2, 20.0, 5e5, 1.0, 0.0, 3.0, g=G)
