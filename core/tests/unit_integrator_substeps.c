/*
 * unit_integrator_substeps.c -- unit test of the multi-rate stepping of
 * core/integrator_substeps.c (integrator_substeps.h; r-RESPA, Tuckerman, Berne & Martyna 1992),
 * an internal module the public API does not expose.  It is linked with the core's C files,
 * prepares a coupled scene through the public API (params.soil_substeps = 4, so the arrays afx,
 * afy, kax, kay exist) and then calls the module's functions on fields set by hand.
 *
 * The scene: isolated particles (each farther than 2h from every other and from the domain's
 * sides, which are open, so there are no ghosts): 3 soil and 2 water, gravity g = (1.25, -9.81).
 * An isolated soil particle's only force is gravity, so its own acceleration af = g stays constant through the
 * substeps, and the substeps' kick-drift-kick with the constant af - fbar is exact:
 *   v = v0 + dt (af - fbar),   x = x0 + dt v0 + dt^2 / 2 (af - fbar).
 *
 * Sections:
 *   start       integrator_substeps_start: kax, kay = ax, ay (after sph_prepare, and by hand).
 *   own         integrator_substeps_own_forces: afx, afy = ax, ay for soil, 0 for water.
 *   outer kick  integrator_substeps_outer_kick against the header's formula worked by hand.
 *   substeps    integrator_substeps_soil + integrator_substeps_finish of the isolated soil with
 *               fbar != af: the exact constant-acceleration result within 1e-12 relative, the
 *               water untouched, kax after finish = a - af + fbar (soil), a (water), vxh = v;
 *               a soil particle that leaves the domain stops the substeps (SPH_EUNSTABLE).
 *
 * Prints one line per failed check and "N passed, M failed"; exits 1 when M > 0.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../scoursph.h"
#include "../sim.h"
#include "../integrator_substeps.h"

#include "check.h"

static int close_rel(double a, double b, double tol) { return fabs(a - b) <= tol * fabs(b); }

#define NP 5
#define K_SUB 4
static const double GX = 1.25, G = -9.81; /* gravity, tilted so that af_x != 0 */
/* slots 0..2 soil, 3..4 water, at least 0.1 m (> 2h = 0.024 m) apart and from the sides */
static const int ptype[NP] = { SPH_SOIL, SPH_SOIL, SPH_SOIL, SPH_FLUID, SPH_FLUID };
static const double px[NP] = { 0.2, 0.5, 0.8, 0.3, 0.7 };
static const double py[NP] = { 0.5, 0.6, 0.4, 0.2, 0.8 };

static struct sim *make_scene(void)
{
    struct sph_params p;
    sph_params_default(&p);
    p.dx = 0.01;
    p.h = 0.012;
    p.gravity[0] = GX;
    p.gravity[1] = G;
    p.soil = 1;
    p.soil_E = 1e7; p.soil_nu = 0.3; p.soil_phi = 30.0; p.soil_rho = 1608.0; p.soil_av_alpha = 0.1;
    p.seepage = 1; p.seepage_porosity = 0.4; p.seepage_k = 1e-4;
    p.soil_substeps = K_SUB;
    struct sim *s = sph_create();
    int rc = sph_configure(s, &p);
    if (!rc) rc = sph_alloc_particles(s, NP, 0);
    if (!rc) {
        double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
        double *rho = sph_field_f64(s, "rho");
        int *type = sph_field_i32(s, "type");
        for (int i = 0; i < NP; i++) {
            x[i] = px[i];
            y[i] = py[i];
            type[i] = ptype[i];
            rho[i] = ptype[i] == SPH_SOIL ? p.soil_rho : p.rho0;
            m[i] = rho[i] * p.dx * p.dx;
        }
        rc = sph_prepare(s);
    }
    CHECK(rc == 0, "prepare failed (%d): %s", rc, sph_errmsg(s));
    if (rc) { sph_destroy(s); return NULL; }
    CHECK(sim_multirate(s) && s->afx && s->afy && s->kax && s->kay, "multi-rate arrays missing");
    CHECK(s->n == NP && s->n_ghost == 0, "scene: %ld particles, %ld ghosts; not %d, 0", s->n, s->n_ghost, NP);
    return s;
}

/* The slot of the particle placed at (px[i], py[i]) (sph_prepare reorders by cell). */
static long slot_of(const struct sim *s, int i)
{
    for (long j = 0; j < s->n; j++)
        if (s->x[j] == px[i] && s->y[j] == py[i]) return j;
    return -1;
}

static void test_start_own(struct sim *s)
{
    /* after sph_prepare: fbar = af at the start, so kax, kay = ax, ay; isolated particles: soil
     * a = g = (1.25, -9.81), water a = g (no neighbour, no pressure) */
    for (long i = 0; i < s->n; i++) {
        CHECK(s->kax[i] == s->ax[i] && s->kay[i] == s->ay[i], "prepare: slot %ld kax, kay = (%g, %g), not a = (%g, %g)",
              i, s->kax[i], s->kay[i], s->ax[i], s->ay[i]);
        CHECK(s->ax[i] == GX && s->ay[i] == G, "prepare: isolated slot %ld (type %d) has a = (%g, %g), not (%g, %g)",
              i, s->type[i], s->ax[i], s->ay[i], GX, G);
        if (s->type[i] == SPH_SOIL)
            CHECK(s->afx[i] == GX && s->afy[i] == G, "prepare: soil slot %ld af = (%g, %g), not g", i, s->afx[i],
                  s->afy[i]);
    }
    /* by hand: a_i = (1.5 i - 2, 0.25 i + 3) -> kax, kay the same; afx = a for soil, 0 for water */
    for (long i = 0; i < s->n; i++) {
        s->ax[i] = 1.5 * (double)i - 2.0;
        s->ay[i] = 0.25 * (double)i + 3.0;
        s->kax[i] = s->kay[i] = -77.0;
        s->afx[i] = s->afy[i] = -55.0;
    }
    integrator_substeps_start(s);
    integrator_substeps_own_forces(s);
    for (long i = 0; i < s->n; i++) {
        const double ax = 1.5 * (double)i - 2.0, ay = 0.25 * (double)i + 3.0;
        CHECK(s->kax[i] == ax && s->kay[i] == ay, "start: slot %ld kax, kay = (%g, %g), not (%g, %g)", i, s->kax[i],
              s->kay[i], ax, ay);
        const int soil = s->type[i] == SPH_SOIL;
        CHECK(s->afx[i] == (soil ? ax : 0.0) && s->afy[i] == (soil ? ay : 0.0),
              "own_forces: slot %ld (type %d) af = (%g, %g), not (%g, %g)", i, s->type[i], s->afx[i], s->afy[i],
              soil ? ax : 0.0, soil ? ay : 0.0);
        CHECK(s->ax[i] == ax && s->ay[i] == ay, "start / own_forces changed a of slot %ld", i);
    }
}

static void test_outer_kick(struct sim *s)
{
    const long i = slot_of(s, 0);
    CHECK(i >= 0, "outer kick: soil particle 0 not found");
    if (i < 0) return;
    /* x: kax = 2, ax = 5, afx = 1, vx = 0.5, half = 0.01, cx = 0.002:
     *   b = kax - (ax - afx) = 2 - 4 = -2;  f = b + 0.1 (afx - b) = -2 + 0.1 x 3 = -1.7;
     *   vx = 0.5 + 0.01 (ax - afx + f) + cx = 0.5 + 0.01 (4 - 1.7) + 0.002 = 0.5 + 0.023 + 0.002 = 0.525;
     *   kax = f = -1.7.
     * y: kay = -9, ay = -10, afy = -9.81, vy = 0, cy = -0.001:
     *   b = -9 - (-10 + 9.81) = -9 + 0.19 = -8.81;  f = -8.81 + 0.1 (-9.81 + 8.81) = -8.81 - 0.1 = -8.91;
     *   vy = 0 + 0.01 (-0.19 - 8.91) - 0.001 = -0.091 - 0.001 = -0.092;  kay = -8.91. */
    s->kax[i] = 2.0; s->ax[i] = 5.0; s->afx[i] = 1.0; s->vx[i] = 0.5;
    s->kay[i] = -9.0; s->ay[i] = -10.0; s->afy[i] = -9.81; s->vy[i] = 0.0;
    const double x0 = s->x[i], y0 = s->y[i];
    integrator_substeps_outer_kick(s, i, 0.01, 0.002, -0.001);
    CHECK(close_rel(s->vx[i], 0.525, 1e-13), "outer kick: vx = %.17g, not 0.525", s->vx[i]);
    CHECK(close_rel(s->vy[i], -0.092, 1e-13), "outer kick: vy = %.17g, not -0.092", s->vy[i]);
    CHECK(close_rel(s->kax[i], -1.7, 1e-13), "outer kick: kax = %.17g, not -1.7", s->kax[i]);
    CHECK(close_rel(s->kay[i], -8.91, 1e-13), "outer kick: kay = %.17g, not -8.91", s->kay[i]);
    CHECK(s->ax[i] == 5.0 && s->afx[i] == 1.0 && s->x[i] == x0 && s->y[i] == y0,
          "outer kick: changed a, af or the position");
    /* at rest in balance, fbar = af: a = af (no coupling share), kax = af: b = af, f = af,
     * v += half (0 + af) = half af; kax stays af.  afx = 3, half = 0.5 -> vx = 1.5, kax = 3 */
    s->kax[i] = 3.0; s->ax[i] = 3.0; s->afx[i] = 3.0; s->vx[i] = 0.0;
    integrator_substeps_outer_kick(s, i, 0.5, 0.0, 0.0);
    CHECK(s->vx[i] == 1.5 && s->kax[i] == 3.0, "outer kick at fbar = af = a = 3: vx = %.17g, kax = %.17g; not 1.5, 3",
          s->vx[i], s->kax[i]);
}

static void test_substeps(struct sim *s)
{
    const double dt = 2e-3; /* d = dt / 4 = 5e-4 */
    /* the isolated soil: v0, fbar (kax, kay) deliberately != af = g; the water at rest */
    const double v0x[3] = { 0.3, -0.1, 0.0 }, v0y[3] = { -0.2, 0.05, 0.4 };
    const double fbx[3] = { 1.5, -0.75, 1.25 }, fby[3] = { -4.0, -12.5, 2.0 };
    long sl[NP];
    double x0[NP], y0[NP], rho0[NP];
    for (int i = 0; i < NP; i++) {
        sl[i] = slot_of(s, i);
        CHECK(sl[i] >= 0, "substeps: particle %d not found", i);
        if (sl[i] < 0) return;
    }
    /* the state of a full rate evaluation of isolated particles: a = af = g */
    for (long j = 0; j < s->n; j++) {
        s->ax[j] = GX;
        s->ay[j] = G;
        s->vx[j] = s->vy[j] = 0.0;
        s->vxh[j] = s->vyh[j] = 0.0;
    }
    integrator_substeps_own_forces(s);
    for (int i = 0; i < NP; i++) {
        const long j = sl[i];
        x0[i] = s->x[j];
        y0[i] = s->y[j];
        rho0[i] = s->rho[j];
        if (i < 3) {
            s->vx[j] = v0x[i];
            s->vy[j] = v0y[i];
            s->kax[j] = fbx[i];
            s->kay[j] = fby[i];
        } else {
            s->kax[j] = s->ax[j];
            s->kay[j] = s->ay[j];
        }
    }
    int rc = integrator_substeps_soil(s, dt);
    CHECK(rc == 0, "substeps: integrator_substeps_soil failed (%d): %s", rc, sph_errmsg(s));
    if (rc) return;
    /* the substeps' rate evaluations saw isolated soil: af = a = g still */
    for (int i = 0; i < 3; i++) {
        const long j = sl[i];
        CHECK(s->afx[j] == GX && s->afy[j] == G && s->ax[j] == GX && s->ay[j] == G,
              "substeps: isolated soil %d has af (%g, %g), a (%g, %g); not g", i, s->afx[j], s->afy[j], s->ax[j],
              s->ay[j]);
    }
    /* the full evaluation at the step's end, by hand: a = g + a coupling share (0.25, 0.5) on
     * the soil, af = g (integrator_substeps_own_forces before the coupling adds its share);
     * water a = (0.125, -9.5) */
    for (int i = 0; i < NP; i++) {
        const long j = sl[i];
        if (i < 3) {
            s->ax[j] = GX + 0.25;
            s->ay[j] = G + 0.5;
        } else {
            s->ax[j] = 0.125;
            s->ay[j] = -9.5;
        }
    }
    integrator_substeps_finish(s, dt);
    for (int i = 0; i < 3; i++) {
        const long j = sl[i];
        /* c = af - fbar: particle 0 (1.25 - 1.5, -9.81 + 4) = (-0.25, -5.81); 1 (2, 2.69);
         * 2 (0, -11.81) (fbar_x = af_x, v0x = 0: no motion in x).  k = 4 kick-drift-kick substeps
         * d = dt / 4 with the constant c:
         *   v_j = v0 + j d c;  x_k = x0 + sum_{j=1..k} d (v0 + (j - 1/2) d c) = x0 + dt v0 + dt^2 / 2 c
         *   (sum_{j=1..k} (j - 1/2) = k^2 / 2);
         * particle 0, dt = 2e-3: vx = 0.3 - 2e-3 x 0.25 = 0.2995, vy = -0.2 - 2e-3 x 5.81 = -0.21162;
         *   x = 0.2 + 2e-3 x 0.3 - 2e-6 x 0.25 = 0.2005995, y = 0.5 - 4e-4 - 2e-6 x 5.81 = 0.49958838 */
        const double cx = GX - fbx[i], cy = G - fby[i];
        const double dxe = dt * v0x[i] + 0.5 * dt * dt * cx, dye = dt * v0y[i] + 0.5 * dt * dt * cy;
        CHECK(close_rel(s->vx[j] - v0x[i], dt * cx, 1e-12) || (cx == 0.0 && s->vx[j] == v0x[i]),
              "substeps: soil %d dvx = %.17g, not dt (afx - fbar_x) = %.17g", i, s->vx[j] - v0x[i], dt * cx);
        CHECK(close_rel(s->vy[j] - v0y[i], dt * cy, 1e-12), "substeps: soil %d dvy = %.17g, not dt (afy - fbar_y) = %.17g",
              i, s->vy[j] - v0y[i], dt * cy);
        CHECK(close_rel(s->x[j] - x0[i], dxe, 1e-12) || (dxe == 0.0 && s->x[j] == x0[i]),
              "substeps: soil %d dx = %.17g, not dt v0 + dt^2/2 (afx - fbar_x) = %.17g", i, s->x[j] - x0[i], dxe);
        CHECK(close_rel(s->y[j] - y0[i], dye, 1e-12), "substeps: soil %d dy = %.17g, not dt v0 + dt^2/2 c = %.17g", i,
              s->y[j] - y0[i], dye);
        CHECK(s->vxh[j] == s->vx[j] && s->vyh[j] == s->vy[j], "finish: soil %d vxh, vyh (%.17g, %.17g) != v (%.17g, %.17g)",
              i, s->vxh[j], s->vyh[j], s->vx[j], s->vy[j]);
        /* kax after finish: a - af + fbar = (0.25 + fbar_x, 0.5 + fbar_y) */
        CHECK(close_rel(s->kax[j], 0.25 + fbx[i], 1e-14), "finish: soil %d kax = %.17g, not a - af + fbar = %.17g", i,
              s->kax[j], 0.25 + fbx[i]);
        CHECK(close_rel(s->kay[j], 0.5 + fby[i], 1e-14), "finish: soil %d kay = %.17g, not a - af + fbar = %.17g", i,
              s->kay[j], 0.5 + fby[i]);
        CHECK(s->rho[j] == rho0[i], "substeps: isolated soil %d density %.17g, not %.17g (no neighbour)", i, s->rho[j],
              rho0[i]);
        CHECK(s->sxx[j] == 0.0 && s->syy[j] == 0.0 && s->szz[j] == 0.0 && s->sxy[j] == 0.0,
              "substeps: isolated soil %d gained stress", i);
    }
    /* the hand values of particle 0 */
    CHECK(close_rel(s->vx[sl[0]], 0.2995, 1e-13) && close_rel(s->vy[sl[0]], -0.21162, 1e-13),
          "substeps: soil 0 v = (%.17g, %.17g), not (0.2995, -0.21162)", s->vx[sl[0]], s->vy[sl[0]]);
    CHECK(close_rel(s->x[sl[0]], 0.2005995, 1e-14) && close_rel(s->y[sl[0]], 0.49958838, 1e-14),
          "substeps: soil 0 at (%.17g, %.17g), not (0.2005995, 0.49958838)", s->x[sl[0]], s->y[sl[0]]);
    for (int i = 3; i < NP; i++) {
        const long j = sl[i];
        CHECK(s->x[j] == x0[i] && s->y[j] == y0[i] && s->vx[j] == 0.0 && s->vy[j] == 0.0,
              "substeps: water %d moved to (%g, %g) or changed v (%g, %g)", i, s->x[j], s->y[j], s->vx[j], s->vy[j]);
        CHECK(s->kax[j] == 0.125 && s->kay[j] == -9.5, "finish: water %d kax, kay = (%g, %g), not a = (0.125, -9.5)",
              i, s->kax[j], s->kay[j]);
    }
    /* a soil particle that leaves the domain [0, 1]^2 (open sides): vx = 1e4 m/s drifts it
     * 1e4 x 5e-4 = 5 m in the first substep */
    s->vx[sl[1]] = 1e4;
    rc = integrator_substeps_soil(s, dt);
    CHECK(rc == SPH_EUNSTABLE, "substeps: a soil particle 5 m out of the domain gave %d, not SPH_EUNSTABLE", rc);
    CHECK(strstr(sph_errmsg(s), "soil particle") != NULL, "substeps: message \"%s\" does not name the soil particle",
          sph_errmsg(s));
}

int main(void)
{
    struct sim *s = make_scene();
    if (s) {
        test_start_own(s);
        test_outer_kick(s);
        test_substeps(s);
        sph_destroy(s);
    }
    printf("unit_integrator_substeps: %d passed, %d failed\n", n_pass, n_fail);
    return n_fail ? 1 : 0;
}
