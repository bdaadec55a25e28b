"""Water pair terms (core/fluid_wcsph.c) on two or three particles, checked against values
worked out by hand from the equations of the file header, each written out below in Python
from the equation (not from the C code): the symmetric pressure term of the momentum
equation, Monaghan's artificial viscosity Pi_ij, the laminar viscosity term of Morris, Fox &
Zhu (1997), the continuity density rate, the XSPH velocity correction, and a no-slip dummy
wall particle (its pressure extrapolated from the fluid, Adami, Hu & Adams 2012, and the
velocity extrapolated with beta = min(beta_max, 1 + d_B/d_A) in the viscous term, Morris et al.
1997 / Bui et al. 2008).

Particles sit in the middle of a 0.1 m box with open sides (no ghosts), dx = 0.01 m,
h = 0.012 m, rho0 = 1000 kg/m3, c0 = 20 m/s, gamma = 7; masses rho0 dx^2 (the second one 1.3
times that, so that a term taking m_i for m_j shows).  The rates are those of sph_prepare's
initial evaluation (its kick has zero length, so nothing moves); sph_prepare may reorder the
particles, so they are found again by id.  Sign convention: x_ij = x_i - x_j and
grad_i W_ij = W'(r) x_ij / r, W' < 0.

Tolerance: relative 1e-9.  Every expected value is a closed-form expression of a few dozen
floating-point operations on the same inputs, evaluated in a different order (and with ** in
place of the C code's repeated products), so the two differ by round-off only: 1e-16 to 1e-14
relative for the rates and pressures (the largest where a term is read as the difference of
two runs), ~2e-12 for the XSPH correction, read back from a drifted position (x ~ 0.05 m moved
by ~1e-6 m).  1e-9 is loose for that and still far below any change of a formula (a missing
factor, a wrong density in rho_bar, m_i for m_j, the 0.01 h^2: >= 1e-3 relative).
"""
import math

import pytest

from scoursph._core import ffi, lib

DX, H = 0.01, 0.012
RHO0, C0, GAMMA = 1000.0, 20.0, 7.0
B_TAIT = RHO0 * C0**2 / GAMMA            # Tait B = rho0 c0^2 / gamma (eos_tait.h)
M = RHO0 * DX * DX
X0, Y0 = 0.05, 0.05
REL = 1e-9

# ---------------------------------------------------------------------------------------------
# the formulas, written from the equations (core/kernel_cubic.h, eos_tait.h, fluid_wcsph.c)

A_D = 15.0 / (7.0 * math.pi * H * H)     # 2D normalisation of the cubic spline (kernel_cubic.h)


def kernel_w(r):
    """Cubic B-spline W(r) (Monaghan & Lattanzio 1985; kernel_cubic.h)."""
    q = r / H
    if q < 1.0:
        return A_D * (2.0 / 3.0 - q**2 + 0.5 * q**3)
    if q < 2.0:
        return A_D * (2.0 - q) ** 3 / 6.0
    return 0.0


def kernel_dwdr(r):
    """dW/dr = (a_d / h) w'(q), w' = -2q + 3q^2/2 (q < 1), -(2 - q)^2/2 (1 <= q < 2)."""
    q = r / H
    if q < 1.0:
        return A_D / H * (-2.0 * q + 1.5 * q**2)
    if q < 2.0:
        return -A_D / H * 0.5 * (2.0 - q) ** 2
    return 0.0


def grad_w(xij, yij):
    """grad_i W_ij = W'(r) x_ij / r, with x_ij = x_i - x_j."""
    r = math.hypot(xij, yij)
    return kernel_dwdr(r) * xij / r, kernel_dwdr(r) * yij / r


def tait(rho):
    """p = B [(rho/rho0)^gamma - 1] (Monaghan 1994 Eq. 3.3; eos_tait.h), no background pressure."""
    return B_TAIT * ((rho / RHO0) ** GAMMA - 1.0)


def tait_inverse(p):
    return RHO0 * (1.0 + p / B_TAIT) ** (1.0 / GAMMA)


def artificial_viscosity(vij, xij, rho_i, rho_j, alpha, beta):
    """Pi_ij = (-alpha c0 phi + beta phi^2) / rho_bar for v_ij . x_ij < 0, else 0, with
    phi = h v_ij . x_ij / (r^2 + 0.01 h^2) and rho_bar = (rho_i + rho_j)/2 (Monaghan 1992 Eq. 4.1)."""
    vdotr = vij[0] * xij[0] + vij[1] * xij[1]
    if vdotr >= 0.0:
        return 0.0
    phi = H * vdotr / (xij[0] ** 2 + xij[1] ** 2 + 0.01 * H * H)
    return (-alpha * C0 * phi + beta * phi * phi) / (0.5 * (rho_i + rho_j))


def laminar(m_j, rho_i, rho_j, nu, xij, vij):
    """Morris, Fox & Zhu (1997) Eq. 8: m_j (mu_i + mu_j) x_ij . grad_i W_ij v_ij
    / (rho_i rho_j (r^2 + 0.01 h^2)), mu = rho nu."""
    gx, gy = grad_w(*xij)
    r2 = xij[0] ** 2 + xij[1] ** 2
    c = m_j * (rho_i * nu + rho_j * nu) * (xij[0] * gx + xij[1] * gy) / (rho_i * rho_j * (r2 + 0.01 * H * H))
    return c * vij[0], c * vij[1]


# ---------------------------------------------------------------------------------------------
# scenes


def particle(kind, x, y, *, v=(0.0, 0.0), rho=RHO0, m=M, n=(0.0, 0.0), d=0.0):
    return dict(kind=kind, x=x, y=y, v=v, rho=rho, m=m, n=n, d=d)


def prepared(parts, *, alpha=0.0, beta=0.0, nu=0.0, xsph=0.0, gravity=(0.0, 0.0), beta_max=None, dt=0.0):
    """A prepared simulation of the particles `parts` (dicts of particle()); returns the sim and
    a function giving a field's value of particle k (its index in parts) by id."""
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.dx, p.h, p.rho0, p.c0, p.gamma = DX, H, RHO0, C0, GAMMA
    p.domain_hi[0] = p.domain_hi[1] = 0.1
    p.av_alpha, p.av_beta, p.nu, p.xsph_eps = alpha, beta, nu, xsph
    p.gravity[0], p.gravity[1] = gravity
    p.dt_fixed = dt
    if beta_max is not None:
        p.wall_beta_max = beta_max
    assert lib.sph_configure(sim, p) == 0, ffi.string(lib.sph_errmsg(sim))
    walls = any(q["kind"] == lib.SPH_WALL for q in parts)
    assert lib.sph_alloc_particles(sim, len(parts), 1 if walls else 0) == 0
    names = ("x", "y", "vx", "vy", "rho", "mass") + (("wall_nx", "wall_ny", "wall_d") if walls else ())
    f = {k: lib.sph_field_f64(sim, k.encode()) for k in names}
    typ, ids = lib.sph_field_i32(sim, b"type"), lib.sph_field_i32(sim, b"id")
    for k, q in enumerate(parts):
        f["x"][k], f["y"][k], f["vx"][k], f["vy"][k] = q["x"], q["y"], q["v"][0], q["v"][1]
        f["rho"][k], f["mass"][k] = q["rho"], q["m"]
        if walls:
            f["wall_nx"][k], f["wall_ny"][k], f["wall_d"][k] = q["n"][0], q["n"][1], q["d"]
        typ[k], ids[k] = q["kind"], k
    assert lib.sph_prepare(sim) == 0, ffi.string(lib.sph_errmsg(sim))

    def value(name, k):
        ids = lib.sph_field_i32(sim, b"id")
        at = [i for i in range(len(parts)) if ids[i] == k]
        assert len(at) == 1
        return lib.sph_field_f64(sim, name.encode())[at[0]]

    return sim, value


FLUID = lib.SPH_FLUID
# the neighbour j of the two-particle cases, off the axes so that both components are tested:
# x_j - x_i = (0.5, 0.7) dx, r = 0.860 dx, q = 0.717 (inner branch of the kernel)
XJ, YJ = X0 + 0.5 * DX, Y0 + 0.7 * DX
XIJ = (X0 - XJ, Y0 - YJ)
MJ = 1.3 * M


def rates(value, k):
    return value("ax", k), value("ay", k), value("drho", k)


# ---------------------------------------------------------------------------------------------
# fluid pairs


def test_pressure_term_is_symmetric():
    """Momentum, REF1 (Monaghan 1992) Eq. 3.3: dv_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2)
    grad_i W_ij, with the Tait pressures of rho_i = 1010 and rho_j = 1005 (p_i = B (1.01^7 - 1)
    = 4122.02 Pa, p_j = B (1.005^7 - 1) = 2030.25 Pa, B = 4e5/7 Pa).  Both particles at rest: no
    viscosity, no density rate.  The pair conserves momentum: m_i a_i = -m_j a_j."""
    rho_i, rho_j = 1010.0, 1005.0
    _, value = prepared([particle(FLUID, X0, Y0, rho=rho_i), particle(FLUID, XJ, YJ, rho=rho_j, m=MJ)])
    p_i, p_j = tait(rho_i), tait(rho_j)
    assert p_i == pytest.approx(4122.02, abs=0.01) and p_j == pytest.approx(2030.25, abs=0.01)   # by hand
    assert value("p", 0) == pytest.approx(p_i, rel=REL) and value("p", 1) == pytest.approx(p_j, rel=REL)
    f = p_i / rho_i**2 + p_j / rho_j**2
    gx, gy = grad_w(*XIJ)
    ax, ay, drho = rates(value, 0)
    assert ax == pytest.approx(-MJ * f * gx, rel=REL)
    assert ay == pytest.approx(-MJ * f * gy, rel=REL)
    assert ax < 0 and ay < 0          # i is pushed away from j (which lies up and to the right)
    assert drho == 0.0
    axj, ayj, _ = rates(value, 1)
    assert axj == pytest.approx(-M * f * -gx, rel=REL)   # grad_j W_ji = -grad_i W_ij
    assert ayj == pytest.approx(-M * f * -gy, rel=REL)
    assert M * ax == pytest.approx(-MJ * axj, rel=REL) and M * ay == pytest.approx(-MJ * ayj, rel=REL)


@pytest.mark.parametrize("rho_i, rho_j", [(RHO0, RHO0), (1010.0, 1005.0)], ids=["p0", "pressure"])
def test_artificial_viscosity_of_an_approaching_pair(rho_i, rho_j):
    """REF1 Eq. 4.1: Pi_ij = (-alpha c0 phi_ij + beta phi_ij^2) / rho_bar_ij for
    v_ij . x_ij < 0, phi_ij = h v_ij . x_ij / (r_ij^2 + 0.01 h^2), rho_bar = (rho_i + rho_j)/2,
    entering the momentum equation (REF1 Eq. 3.3) beside the pressure term:
    dv_i/dt = -m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij.  alpha = 0.2, beta = 0.3,
    j moving at (-1, -0.3) m/s towards i at rest, so the beta term is ~10 % of Pi; without and
    with pressure (rho_bar then 1007.5)."""
    alpha, beta = 0.2, 0.3
    vj = (-1.0, -0.3)
    _, value = prepared([particle(FLUID, X0, Y0, rho=rho_i), particle(FLUID, XJ, YJ, v=vj, rho=rho_j, m=MJ)],
                        alpha=alpha, beta=beta)
    vij = (0.0 - vj[0], 0.0 - vj[1])
    pi = artificial_viscosity(vij, XIJ, rho_i, rho_j, alpha, beta)
    phi = H * (vij[0] * XIJ[0] + vij[1] * XIJ[1]) / (XIJ[0] ** 2 + XIJ[1] ** 2 + 0.01 * H * H)
    assert phi < 0 and pi > 0 and beta * phi**2 > 0.05 * -alpha * C0 * phi   # both parts matter
    f = tait(rho_i) / rho_i**2 + tait(rho_j) / rho_j**2 + pi
    gx, gy = grad_w(*XIJ)
    ax, ay, _ = rates(value, 0)
    assert ax == pytest.approx(-MJ * f * gx, rel=REL)
    assert ay == pytest.approx(-MJ * f * gy, rel=REL)
    assert ax < 0 and ay < 0          # pushed away from the approaching neighbour


def test_artificial_viscosity_is_zero_for_a_receding_pair():
    """REF1 Eq. 4.1 applies only where v_ij . x_ij < 0; j moving away from i (v_j = (1, 0.3) m/s,
    v_ij . x_ij > 0) gives Pi_ij = 0.  At rho0 the pressures are 0 too, so the acceleration is
    exactly zero; the density rate m_j v_ij . grad_i W_ij is negative (expansion)."""
    vj = (1.0, 0.3)
    _, value = prepared([particle(FLUID, X0, Y0), particle(FLUID, XJ, YJ, v=vj, m=MJ)], alpha=0.2, beta=0.3)
    assert artificial_viscosity((-vj[0], -vj[1]), XIJ, RHO0, RHO0, 0.2, 0.3) == 0.0
    ax, ay, drho = rates(value, 0)
    assert ax == 0.0 and ay == 0.0
    gx, gy = grad_w(*XIJ)
    assert drho == pytest.approx(MJ * (-vj[0] * gx - vj[1] * gy), rel=REL)
    assert drho < 0


def test_laminar_viscosity_morris_form():
    """REF2 (Morris, Fox & Zhu 1997) Eq. 8, the file's form:
    dv_i/dt += sum_j m_j (mu_i + mu_j) x_ij . grad_i W_ij v_ij / (rho_i rho_j (r_ij^2 + 0.01 h^2)),
    mu = rho nu, nu = 1e-3 m2/s, beside the pressure term (rho_i = 1010, rho_j = 1005); no
    artificial viscosity.  j moves at (0.2, 1) m/s, i at rest: x_ij . grad W < 0 and
    v_ij = -v_j, so i is dragged along with j."""
    rho_i, rho_j, nu = 1010.0, 1005.0, 1e-3
    vj = (0.2, 1.0)
    _, value = prepared([particle(FLUID, X0, Y0, rho=rho_i), particle(FLUID, XJ, YJ, v=vj, rho=rho_j, m=MJ)], nu=nu)
    _, value0 = prepared([particle(FLUID, X0, Y0, rho=rho_i), particle(FLUID, XJ, YJ, v=vj, rho=rho_j, m=MJ)])
    vij = (-vj[0], -vj[1])
    vx, vy = laminar(MJ, rho_i, rho_j, nu, XIJ, vij)
    f = tait(rho_i) / rho_i**2 + tait(rho_j) / rho_j**2
    gx, gy = grad_w(*XIJ)
    ax, ay, _ = rates(value, 0)
    assert ax == pytest.approx(-MJ * f * gx + vx, rel=REL)
    assert ay == pytest.approx(-MJ * f * gy + vy, rel=REL)
    # the viscous part alone (the same scene without nu): along v_j, the drag of the neighbour
    dvx, dvy = ax - value0("ax", 0), ay - value0("ay", 0)
    # (~8 m/s2 out of ~1e2: the difference carries ~1e-14 relative round-off)
    assert dvx == pytest.approx(vx, rel=REL) and dvy == pytest.approx(vy, rel=REL)
    assert vx > 0 and vy > 0


def test_continuity_density_rate():
    """REF1 Eq. 2.14: d rho_i/dt = sum_j m_j v_ij . grad_i W_ij, with both particles moving
    (v_i = (0.3, -0.1), v_j = (-0.2, -0.4) m/s) and unequal masses: each particle's rate takes
    its neighbour's mass, and v_ij . grad_i W_ij = v_ji . grad_j W_ji."""
    vi, vj = (0.3, -0.1), (-0.2, -0.4)
    _, value = prepared([particle(FLUID, X0, Y0, v=vi), particle(FLUID, XJ, YJ, v=vj, m=MJ)])
    gx, gy = grad_w(*XIJ)
    vg = (vi[0] - vj[0]) * gx + (vi[1] - vj[1]) * gy
    assert value("drho", 0) == pytest.approx(MJ * vg, rel=REL)
    assert value("drho", 1) == pytest.approx(M * vg, rel=REL)
    assert vg > 0                     # v_ij . x_ij = -0.5*0.5 dx - 0.3*0.7 dx < 0: approaching, compression


def test_xsph_velocity_correction():
    """REF1 Eq. 4.3: dx_i/dt = v_i - eps sum_j (m_j / rho_bar_ij) v_ij W_ij, rho_bar the mean
    density, eps = 0.5.  The correction is not a field, so it is read from one step of fixed
    dt = 1e-4 s: the drift is x^1 = x^0 + dt (v^0 + dt/2 a^0 + dv_XSPH^0)
    (integrator_leapfrog.c), with v_i^0 = 0 and a_i^0 the pressure acceleration (by hand, as in
    test_pressure_term_is_symmetric; rho_i = 1010, rho_j = 1005).  The drift's round-off,
    ~1e-17 m in x ~ 0.05 m, is ~1e-11 of the correction's dt dv_XSPH ~ 6e-7 m."""
    rho_i, rho_j, eps, dt = 1010.0, 1005.0, 0.5, 1e-4
    vj = (0.1, -0.05)
    sim, value = prepared([particle(FLUID, X0, Y0, rho=rho_i), particle(FLUID, XJ, YJ, v=vj, rho=rho_j, m=MJ)],
                          xsph=eps, dt=dt)
    f = tait(rho_i) / rho_i**2 + tait(rho_j) / rho_j**2
    gx, gy = grad_w(*XIJ)
    a = (-MJ * f * gx, -MJ * f * gy)
    w = kernel_w(math.hypot(*XIJ))
    c = -eps * MJ / (0.5 * (rho_i + rho_j)) * w
    xs = (c * (0.0 - vj[0]), c * (0.0 - vj[1]))
    assert xs[0] > 0 and xs[1] < 0    # i is carried along with j's velocity
    assert lib.sph_step(sim, 1) == 0, ffi.string(lib.sph_errmsg(sim))
    for name, x0, ak, xk in (("x", X0, a[0], xs[0]), ("y", Y0, a[1], xs[1])):
        measured = (value(name, 0) - x0) / dt - 0.5 * dt * ak
        assert measured == pytest.approx(xk, rel=1e-9)
    # without XSPH the same step moves i by dt^2/2 a only
    sim, value = prepared([particle(FLUID, X0, Y0, rho=rho_i), particle(FLUID, XJ, YJ, v=vj, rho=rho_j, m=MJ)], dt=dt)
    assert lib.sph_step(sim, 1) == 0
    assert (value("x", 0) - X0) / dt == pytest.approx(0.5 * dt * a[0], rel=1e-9)


# ---------------------------------------------------------------------------------------------
# no-slip dummy wall particles

WALL = lib.SPH_WALL


def test_dummy_wall_pressure_is_extrapolated_from_the_fluid():
    """Three particles: a wall particle at (X0, Y0), normal (0, 1), and two fluid particles
    above it, f1 at (0, 0.9) dx (rho 1010) and f2 at (0.5, 1.2) dx (rho 1005, r = 1.3 dx from the
    wall: the outer branch of the kernel), gravity (0, -9.81).  Wall pressure REF5 (Adami, Hu &
    Adams 2012) Eq. 27: p_w = [sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf] / sum_f W_wf
    (g . (x_w - x_f) = 9.81 (y_f - y_w) > 0: the wall is deeper), clipped at >= 0; its density
    from the inverse Tait equation, REF5 Eq. 28.  The fluid then feels the wall as a neighbour
    of pressure p_w and density rho_w (REF1 Eq. 3.3) beside its fluid neighbour, plus g."""
    g = (0.0, -9.81)
    rho1, rho2 = 1010.0, 1005.0
    xw, yw = X0, Y0
    x1, y1 = X0, Y0 + 0.9 * DX
    x2, y2 = X0 + 0.5 * DX, Y0 + 1.2 * DX
    parts = [particle(WALL, xw, yw, n=(0.0, 1.0), d=0.5 * DX), particle(FLUID, x1, y1, rho=rho1),
             particle(FLUID, x2, y2, rho=rho2, m=MJ)]
    _, value = prepared(parts, gravity=g)
    w1, w2 = kernel_w(math.hypot(xw - x1, yw - y1)), kernel_w(math.hypot(xw - x2, yw - y2))
    assert w1 > 0 and w2 > 0 and math.hypot(xw - x2, yw - y2) > H
    p1, p2 = tait(rho1), tait(rho2)
    hyd = rho1 * (g[0] * (xw - x1) + g[1] * (yw - y1)) * w1 + rho2 * (g[0] * (xw - x2) + g[1] * (yw - y2)) * w2
    p_w = max((p1 * w1 + p2 * w2 + hyd) / (w1 + w2), 0.0)
    rho_w = tait_inverse(p_w)
    assert p_w > max(p1, p2) * 0.5 and rho_w > RHO0
    assert value("p", 0) == pytest.approx(p_w, rel=REL)
    assert value("rho", 0) == pytest.approx(rho_w, rel=REL)
    pr2 = {0: p_w / rho_w**2, 1: p1 / rho1**2, 2: p2 / rho2**2}
    pos = {0: (xw, yw), 1: (x1, y1), 2: (x2, y2)}
    mass = {0: M, 1: M, 2: MJ}
    for i in (1, 2):
        ax, ay = g
        for j in (0, 1, 2):
            if j == i:
                continue
            gx, gy = grad_w(pos[i][0] - pos[j][0], pos[i][1] - pos[j][1])
            f = pr2[i] + pr2[j]
            ax -= mass[j] * f * gx
            ay -= mass[j] * f * gy
        assert value("ax", i) == pytest.approx(ax, rel=REL)
        assert value("ay", i) == pytest.approx(ay, rel=REL)


def test_dummy_wall_pushes_but_never_pulls():
    """A fluid particle in tension (rho 990, p = B (0.99^7 - 1) = -3881.98 Pa) 0.9 dx above a wall
    particle, no gravity: p_w = max(p_f W / W, 0) = 0 and rho_w = rho0 (fluid_wcsph.c: "a wall pushes but
    never pulls"), and in the wall pair the fluid's own p_i/rho_i^2 is clipped at 0, so the
    acceleration is exactly 0 (unclipped, the tension would pull it into the wall)."""
    parts = [particle(WALL, X0, Y0, n=(0.0, 1.0), d=0.5 * DX), particle(FLUID, X0, Y0 + 0.9 * DX, rho=990.0)]
    _, value = prepared(parts)
    assert tait(990.0) == pytest.approx(-3881.98, abs=0.01)
    assert value("p", 0) == 0.0 and value("rho", 0) == RHO0
    assert value("ax", 1) == 0.0 and value("ay", 1) == 0.0


@pytest.mark.parametrize("d_b, beta_max, beta", [
    (0.5 * DX, None, 1.5),             # d_A = 0.4 dx: 1 + d_B/d_A = 2.25, capped at the default 1.5
    (0.2 * DX, None, 1.0 + 2.0 / 7.0), # d_A = 0.7 dx: 1 + 2/7 (under the cap)
    (0.5 * DX, 3.0, 2.25),             # the cap is the parameter wall_beta_max
    (1.2 * DX, None, 1.5),             # d_A < 0 (the fluid particle behind the wall surface): beta_max
], ids=["capped", "uncapped", "beta_max3", "behind"])
def test_dummy_wall_extrapolates_the_velocity(d_b, beta_max, beta):
    """No-slip dummy wall (REF2 Morris et al. 1997; REF4 Bui et al. 2008 Eq. 38): the viscous
    term (REF2 Eq. 8) sees v_ij = beta (v_i - v_wall), beta = min(beta_max, 1 + d_B/d_A), d_A the
    fluid particle's distance from the wall surface, (x_i - x_w) . n - d_B, and d_B the wall
    particle's.  Fluid at 0.9 dx above a wall particle (normal (0, 1)) moving at (0.1, -0.05) m/s
    past a wall moving at (0.03, 0), both at rho0 (so p = p_w = 0 and rho_w = rho0), nu = 1e-3.
    The continuity rate takes the plain v_i - v_wall (the extrapolation is the viscous term's):
    d rho_i/dt = m_w (v_i - v_w) . grad_i W_iw."""
    nu, vi, vw = 1e-3, (0.1, -0.05), (0.03, 0.0)
    parts = [particle(WALL, X0, Y0, v=vw, n=(0.0, 1.0), d=d_b), particle(FLUID, X0, Y0 + 0.9 * DX, v=vi)]
    _, value = prepared(parts, nu=nu, beta_max=beta_max)
    xiw = (0.0, 0.9 * DX)
    d_a = xiw[1] - d_b
    expect = min(1.5 if beta_max is None else beta_max, 1.0 + d_b / d_a if d_a > 0 else math.inf)
    assert expect == pytest.approx(beta, rel=1e-12)
    assert value("p", 0) == 0.0 and value("rho", 0) == RHO0
    vij = (beta * (vi[0] - vw[0]), beta * (vi[1] - vw[1]))
    vx, vy = laminar(M, RHO0, RHO0, nu, xiw, vij)
    ax, ay, drho = rates(value, 1)
    assert ax == pytest.approx(vx, rel=REL)
    assert ay == pytest.approx(vy, rel=REL)
    assert ax < 0 and ay > 0          # slowed towards the wall's velocity
    gx, gy = grad_w(*xiw)
    assert drho == pytest.approx(M * ((vi[0] - vw[0]) * gx + (vi[1] - vw[1]) * gy), rel=REL)
