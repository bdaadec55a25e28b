/*
 * unit_pair_views.c -- unit test of the pair-record views of core/pair_views.c (pair_views.h),
 * an internal module of coupled water-soil scenes that the public API does not expose.  It is
 * linked with the core's C files and reads and writes struct sim (sim.h) directly.
 *
 * Sections:
 *   codes   pair_views_source_code of real and ghost slots (flip bits 0..3) and the round trip
 *           PAIR_SRC / PAIR_FLIP / PAIR_GHOST.
 *   hand    eight pair records placed by hand in s->pd (every kind: fluid, soil, wall, screen,
 *           repulsive wall, and a soil and a wall ghost slot) on a configured coupled scene:
 *           pair_views_get NULL before the first build; each view's pre[] and records (the
 *           records of its kinds in record order); the soil view's V = m / rho, porosity
 *           nf = 1 - vs_frac rho and source codes; the wall view's V = m_w / rho0;
 *           pair_views_moved (only the soil loop's view takes the new pd positions);
 *           pair_views_walls_for_soil (a screen becomes a wall, a wall's mass m_w rho_s0 / rho0).
 *   scene   a prepared coupled scene (periodic x, free-slip top, walls, screens): the views of
 *           its real pair records, built by the coupling's pair search, against the records.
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
#include "../pair_views.h"

#include "check.h"

static int close_rel(double a, double b, double tol) { return fabs(a - b) <= tol * fabs(b); }

static const char *view_name[PAIR_NVIEW] = { "WATER", "SOIL", "WALL", "FLUID_LOOP", "SOIL_LOOP" };

/* Whether a record of kind t belongs to view v (pair_views.h). */
static int in_view(int v, int t)
{
    switch (v) {
    case PAIR_VIEW_WATER: return t == SPH_FLUID;
    case PAIR_VIEW_SOIL: return t == SPH_SOIL;
    case PAIR_VIEW_WALL: return t == SPH_WALL;
    case PAIR_VIEW_FLUID_LOOP: return t == SPH_FLUID || t == SPH_WALL || t == SPH_WALL_REPULSIVE;
    case PAIR_VIEW_SOIL_LOOP: return t == SPH_SOIL || t == SPH_WALL || t == SPH_SCREEN;
    }
    return 0;
}

/* A coupled water-soil configuration (the soil values of core/tests/selftest.c test_seepage). */
static void coupled_params(struct sph_params *p)
{
    sph_params_default(p);
    p->dx = 0.01;
    p->h = 0.012;
    p->gravity[1] = -9.81;
    p->soil = 1;
    p->soil_E = 5e5; p->soil_nu = 0.3; p->soil_phi = 30.0; p->soil_rho = 1608.0; p->soil_av_alpha = 0.1;
    p->seepage = 1; p->seepage_porosity = 0.4; p->seepage_k = 1e-4;
}

static void test_codes(void)
{
    /* n = 100 real slots; ghost slots 100, 101, 102, 103 of sources 9, 1234567, 0, 3 with
     * flips 3 (vx and vy negated), 0, 1 (vx), 2 (vy) */
    const long gsrc[4] = { 9, 1234567, 0, 3 };
    const int gflip[4] = { 3, 0, 1, 2 };
    const long n = 100;
    /* real slot j: j << 3 = 8 j */
    CHECK(pair_views_source_code(n, gsrc, gflip, 0) == 0, "source code of real slot 0: %d, not 0",
          pair_views_source_code(n, gsrc, gflip, 0));
    CHECK(pair_views_source_code(n, gsrc, gflip, 37) == 296, "source code of real slot 37: %d, not 8 x 37 = 296",
          pair_views_source_code(n, gsrc, gflip, 37));
    /* ghost j: src << 3 | 4 | flip: 9 -> 72 + 4 + 3 = 79; 1234567 -> 9876536 + 4 = 9876540;
     * 0 -> 0 + 4 + 1 = 5; 3 -> 24 + 4 + 2 = 30 */
    const int want[4] = { 79, 9876540, 5, 30 };
    for (int g = 0; g < 4; g++) {
        int sf = pair_views_source_code(n, gsrc, gflip, n + g);
        CHECK(sf == want[g], "source code of ghost slot %ld: %d, not %d", n + g, sf, want[g]);
        CHECK(PAIR_SRC(sf) == gsrc[g], "PAIR_SRC(%d) = %ld, not %ld", sf, PAIR_SRC(sf), gsrc[g]);
        CHECK(PAIR_FLIP(sf) == gflip[g], "PAIR_FLIP(%d) = %d, not %d", sf, PAIR_FLIP(sf), gflip[g]);
        CHECK(PAIR_GHOST(sf) != 0, "PAIR_GHOST(%d) = 0 for a ghost slot", sf);
    }
    const long real[3] = { 0, 37, 99 };
    for (int r = 0; r < 3; r++) {
        int sf = pair_views_source_code(n, gsrc, gflip, real[r]);
        CHECK(PAIR_SRC(sf) == real[r] && PAIR_FLIP(sf) == 0 && PAIR_GHOST(sf) == 0,
              "real slot %ld: code %d gives src %ld, flip %d, ghost %d (want %ld, 0, 0)", real[r], sf, PAIR_SRC(sf),
              PAIR_FLIP(sf), PAIR_GHOST(sf), real[r]);
    }
}

/* The hand-placed records.  Real slots 0..5, ghost slots 6 (of soil slot 5, vy flipped) and 7
 * (of wall slot 2, vx flipped); the records in this (cell) order:
 *   record  slot  kind             m      rho
 *     0      3    SPH_SCREEN       0.10   1000
 *     1      1    SPH_SOIL         0.20   1600
 *     2      0    SPH_FLUID        0.10   1000
 *     3      6    SPH_SOIL (ghost) 0.15   1500   (source 5, flip 2)
 *     4      2    SPH_WALL         0.12   1000
 *     5      4    SPH_WALL_REPULSIVE 0.09 1000
 *     6      7    SPH_WALL (ghost) 0.12   1000   (source 2, flip 1)
 *     7      5    SPH_SOIL         0.15   1500
 */
enum { HAND_N = 6, HAND_NG = 2, HAND_NALL = 8 };
static const int hand_slot[HAND_NALL] = { 3, 1, 0, 6, 2, 4, 7, 5 };
static const int hand_type[HAND_NALL] = { SPH_SCREEN, SPH_SOIL, SPH_FLUID, SPH_SOIL,
                                          SPH_WALL, SPH_WALL_REPULSIVE, SPH_WALL, SPH_SOIL };
static const double hand_m[HAND_NALL] = { 0.10, 0.20, 0.10, 0.15, 0.12, 0.09, 0.12, 0.15 };
static const double hand_rho[HAND_NALL] = { 1000.0, 1600.0, 1000.0, 1500.0, 1000.0, 1000.0, 1000.0, 1500.0 };

static double hand_x(int k) { return 0.1 + 0.01 * k; }
static double hand_y(int k) { return 0.5 - 0.02 * k; }

static void check_views_hand(struct sim *s, const char *when)
{
    /* pre[k] = the view's records before record k, k = 0..8 (the records of each view from the
     * table above: WATER {2}; SOIL {1, 3, 7}; WALL {4, 6}; FLUID_LOOP {2, 4, 5, 6};
     * SOIL_LOOP {0, 1, 3, 4, 6, 7}) */
    static const long pre[PAIR_NVIEW][HAND_NALL + 1] = {
        { 0, 0, 0, 1, 1, 1, 1, 1, 1 },
        { 0, 0, 1, 1, 2, 2, 2, 2, 3 },
        { 0, 0, 0, 0, 0, 1, 1, 2, 2 },
        { 0, 0, 0, 1, 1, 2, 3, 4, 4 },
        { 0, 1, 2, 2, 3, 4, 4, 5, 6 },
    };
    static const int recs[PAIR_NVIEW][6] = {
        { 2 }, { 1, 3, 7 }, { 4, 6 }, { 2, 4, 5, 6 }, { 0, 1, 3, 4, 6, 7 },
    };
    static const int nrec[PAIR_NVIEW] = { 1, 3, 2, 4, 6 };
    for (int v = 0; v < PAIR_NVIEW; v++) {
        const struct pair_view *w = pair_views_get(s, v);
        CHECK(w != NULL, "%s: view %s is NULL after a build", when, view_name[v]);
        if (!w) continue;
        for (int k = 0; k <= HAND_NALL; k++)
            CHECK(w->pre[k] == pre[v][k], "%s: view %s pre[%d] = %ld, not %ld", when, view_name[v], k, w->pre[k],
                  pre[v][k]);
        for (int j = 0; j < nrec[v]; j++) {
            const int k = recs[v][j];
            const struct pair_vrec *r = &w->rec[j];
            CHECK(r->k == k && r->type == hand_type[k] && r->x == hand_x(k) && r->y == hand_y(k),
                  "%s: view %s rec[%d] = (k %d, type %d, %g, %g), not record %d (type %d, %g, %g)", when,
                  view_name[v], j, r->k, r->type, r->x, r->y, k, hand_type[k], hand_x(k), hand_y(k));
        }
    }
    const struct pair_view *vs = pair_views_get(s, PAIR_VIEW_SOIL), *vw = pair_views_get(s, PAIR_VIEW_WALL);
    if (!vs || !vw) return;
    /* soil view: V = m / rho: 0.20 / 1600 = 1.25e-4; 0.15 / 1500 = 1e-4 (ghost and its source);
     * nf = 1 - vs_frac rho with vs_frac = (1 - 0.4) / 1600 = 3.75e-4:
     *   1 - 3.75e-4 x 1600 = 1 - 0.6 = 0.4;  1 - 3.75e-4 x 1500 = 1 - 0.5625 = 0.4375;
     * sf: record 1 (real slot 1) 1 << 3 = 8; record 3 (ghost slot 6: source 5, flip 2)
     *   5 << 3 | 4 | 2 = 46; record 7 (real slot 5) 5 << 3 = 40 */
    const double v_soil[3] = { 1.25e-4, 1e-4, 1e-4 }, nf_soil[3] = { 0.4, 0.4375, 0.4375 };
    const int sf_soil[3] = { 8, 46, 40 };
    for (int j = 0; j < 3; j++) {
        CHECK(close_rel(vs->v[j], v_soil[j], 1e-14), "%s: soil view v[%d] = %.17g, not %.17g", when, j, vs->v[j],
              v_soil[j]);
        CHECK(close_rel(vs->nf[j], nf_soil[j], 1e-14), "%s: soil view nf[%d] = %.17g, not %.17g", when, j,
              vs->nf[j], nf_soil[j]);
        CHECK(vs->sf[j] == sf_soil[j], "%s: soil view sf[%d] = %d, not %d", when, j, vs->sf[j], sf_soil[j]);
    }
    CHECK(PAIR_SRC(vs->sf[1]) == 5 && PAIR_FLIP(vs->sf[1]) == 2 && PAIR_GHOST(vs->sf[1]),
          "%s: soil ghost record: src %ld flip %d ghost %d, not 5, 2, set", when, PAIR_SRC(vs->sf[1]),
          PAIR_FLIP(vs->sf[1]), PAIR_GHOST(vs->sf[1]));
    /* wall view: V = m_w / rho0 of s->mass: 0.12 / 1000 = 1.2e-4 (slot 2 and its ghost slot 7) */
    for (int j = 0; j < 2; j++)
        CHECK(close_rel(vw->v[j], 1.2e-4, 1e-14), "%s: wall view v[%d] = %.17g, not 1.2e-4", when, j, vw->v[j]);
}

static void test_hand(void)
{
    struct sph_params p;
    coupled_params(&p);
    struct sim *s = sph_create();
    int rc = sph_configure(s, &p);
    if (!rc) rc = sph_alloc_particles(s, HAND_N, 1);
    CHECK(rc == 0, "hand: configure / alloc failed (%d): %s", rc, sph_errmsg(s));
    if (rc) { sph_destroy(s); return; }

    CHECK(pair_views_get(s, PAIR_VIEW_SOIL) == NULL, "hand: pair_views_get is not NULL before pair_views_init");
    rc = pair_views_init(s);
    CHECK(rc == 0, "hand: pair_views_init failed (%d)", rc);
    if (rc) { sph_destroy(s); return; }
    for (int v = 0; v < PAIR_NVIEW; v++)
        CHECK(pair_views_get(s, v) == NULL, "hand: view %s is not NULL before the first build", view_name[v]);

    /* the slots behind the records: kinds, masses (ghost slots carry their source's mass) */
    s->n_ghost = HAND_NG;
    s->ghost_src = malloc(HAND_NG * sizeof *s->ghost_src);
    s->ghost_flip = malloc(HAND_NG * sizeof *s->ghost_flip);
    s->pd = calloc(HAND_NALL, sizeof *s->pd);
    if (!s->ghost_src || !s->ghost_flip || !s->pd) { fprintf(stderr, "out of memory\n"); exit(2); }
    s->pd_cap = HAND_NALL;
    s->ghost_src[0] = 5; s->ghost_flip[0] = 2; /* slot 6: the soil of slot 5, vy negated */
    s->ghost_src[1] = 2; s->ghost_flip[1] = 1; /* slot 7: the wall of slot 2, vx negated */
    for (int k = 0; k < HAND_NALL; k++) {
        const int j = hand_slot[k];
        s->type[j] = hand_type[k];
        s->mass[j] = hand_m[k];
        s->rho[j] = hand_rho[k];
        s->x[j] = hand_x(k);
        s->y[j] = hand_y(k);
        s->pd[k] = (struct pair_data){ .x = hand_x(k), .y = hand_y(k), .rho = hand_rho[k], .m = hand_m[k],
                                       .type = hand_type[k], .idx = j };
    }
    const double vs_frac = (1.0 - 0.4) / 1600.0;
    rc = pair_views_build(s, vs_frac);
    CHECK(rc == 0, "hand: pair_views_build failed (%d): %s", rc, sph_errmsg(s));
    if (rc) { sph_destroy(s); return; }
    check_views_hand(s, "hand build");

    /* pair_views_moved: the records move by (+0.25, -0.125); the soil loop's view takes the
     * new positions, the other views keep the ones of the build */
    for (int k = 0; k < HAND_NALL; k++) {
        s->pd[k].x += 0.25;
        s->pd[k].y -= 0.125;
    }
    pair_views_moved(s);
    const struct pair_view *sl = pair_views_get(s, PAIR_VIEW_SOIL_LOOP), *so = pair_views_get(s, PAIR_VIEW_SOIL);
    for (long j = 0; j < sl->pre[HAND_NALL]; j++) {
        const int k = sl->rec[j].k;
        CHECK(sl->rec[j].x == hand_x(k) + 0.25 && sl->rec[j].y == hand_y(k) - 0.125,
              "moved: soil loop rec[%ld] (record %d) at (%.17g, %.17g), not the moved (%.17g, %.17g)", j, k,
              sl->rec[j].x, sl->rec[j].y, hand_x(k) + 0.25, hand_y(k) - 0.125);
        CHECK(sl->rec[j].k == k && sl->rec[j].type == hand_type[k], "moved: soil loop rec[%ld] changed record", j);
    }
    for (long j = 0; j < so->pre[HAND_NALL]; j++) {
        const int k = so->rec[j].k;
        CHECK(so->rec[j].x == hand_x(k) && so->rec[j].y == hand_y(k),
              "moved: soil view rec[%ld] moved to (%g, %g) (only the soil loop's view moves)", j, so->rec[j].x,
              so->rec[j].y);
    }
    for (int k = 0; k < HAND_NALL; k++) { /* back to the build's positions */
        s->pd[k].x = hand_x(k);
        s->pd[k].y = hand_y(k);
    }
    pair_views_moved(s);

    /* pair_views_walls_for_soil: f = soil_rho / rho0 = 1608 / 1000 = 1.608;
     *   record 0 (screen, slot 3, m 0.10) -> SPH_WALL, m = 0.10 x 1.608 = 0.1608;
     *   records 4, 6 (wall slots 2, 7, m 0.12) -> m = 0.12 x 1.608 = 0.19296;
     *   records 1, 2, 3, 5, 7 (soil, fluid, repulsive) keep kind and mass */
    pair_views_walls_for_soil(s);
    static const int type_after[HAND_NALL] = { SPH_WALL, SPH_SOIL, SPH_FLUID, SPH_SOIL,
                                               SPH_WALL, SPH_WALL_REPULSIVE, SPH_WALL, SPH_SOIL };
    static const double m_after[HAND_NALL] = { 0.1608, 0.20, 0.10, 0.15, 0.19296, 0.09, 0.19296, 0.15 };
    for (int k = 0; k < HAND_NALL; k++) {
        CHECK(s->pd[k].type == type_after[k], "walls_for_soil: record %d has kind %d, not %d", k, s->pd[k].type,
              type_after[k]);
        CHECK(close_rel(s->pd[k].m, m_after[k], 1e-14), "walls_for_soil: record %d has mass %.17g, not %.17g", k,
              s->pd[k].m, m_after[k]);
        CHECK(s->pd[k].x == hand_x(k) && s->pd[k].rho == hand_rho[k] && s->pd[k].idx == hand_slot[k],
              "walls_for_soil: record %d changed more than its kind and mass", k);
    }
    CHECK(s->mass[3] == 0.10 && s->mass[2] == 0.12 && s->type[3] == SPH_SCREEN,
          "walls_for_soil: changed the slot arrays (mass[3] %g, mass[2] %g, type[3] %d)", s->mass[3], s->mass[2],
          s->type[3]);
    /* the views are of the last build: unchanged until the next one */
    check_views_hand(s, "after walls_for_soil");

    /* a build of the changed records: the screen record 0 is a wall now, so WALL {0, 4, 6},
     * FLUID_LOOP {0, 2, 4, 5, 6}, SOIL_LOOP unchanged {0, 1, 3, 4, 6, 7} */
    rc = pair_views_build(s, vs_frac);
    const struct pair_view *vw = pair_views_get(s, PAIR_VIEW_WALL), *vf = pair_views_get(s, PAIR_VIEW_FLUID_LOOP);
    CHECK(rc == 0 && vw->pre[HAND_NALL] == 3 && vw->rec[0].k == 0 && vw->rec[1].k == 4 && vw->rec[2].k == 6,
          "rebuild: wall view has %ld records (first %d), not records 0, 4, 6", vw->pre[HAND_NALL], vw->rec[0].k);
    /* the wall view's V is m_w / rho0 of the slot arrays, not of the record: 0.10 / 1000 = 1e-4 */
    CHECK(rc == 0 && close_rel(vw->v[0], 1e-4, 1e-14), "rebuild: wall view v[0] = %.17g, not 1e-4", vw->v[0]);
    CHECK(rc == 0 && vf->pre[HAND_NALL] == 5 && vf->pre[1] == 1 && vf->rec[0].k == 0,
          "rebuild: fluid loop view has %ld records, not 5 starting with record 0", vf->pre[HAND_NALL]);
    /* pair_views_free: the state goes, the views are NULL */
    pair_views_free(s);
    CHECK(s->views == NULL && pair_views_get(s, PAIR_VIEW_SOIL) == NULL, "pair_views_free left views behind");
    sph_destroy(s);
}

/* A small coupled scene in the layout of selftest.c test_seepage: 3 rows of walls, 3 of soil with
 * pore water, 1 of free water, a screen row above it; periodic in x, free-slip at the top, 1.5 dx
 * above the top soil row (mirror ghosts with flip 2, periodic images with flip 0). */
static void test_scene(void)
{
    struct sph_params p;
    coupled_params(&p);
    const int nx = 6, ns = 3, nwat = 1, nw = 3;
    p.domain_hi[0] = nx * p.dx;
    p.domain_hi[1] = (ns + nwat) * p.dx;
    p.side_lo[0] = p.side_hi[0] = SPH_SIDE_PERIODIC;
    p.side_hi[1] = SPH_SIDE_FREE_SLIP;
    const long n = (long)nx * (nw + 2 * ns + nwat + 1);
    struct sim *s = sph_create();
    int rc = sph_configure(s, &p);
    if (!rc) rc = sph_alloc_particles(s, n, 1);
    if (!rc) {
        double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
        double *rho = sph_field_f64(s, "rho"), *nyw = sph_field_f64(s, "wall_ny"), *d = sph_field_f64(s, "wall_d");
        int *type = sph_field_i32(s, "type");
        long k = 0;
        for (int j = -nw; j < ns + nwat; j++)
            for (int pass = 0; pass < (j >= 0 && j < ns ? 2 : 1); pass++)
                for (int i = 0; i < nx; i++, k++) {
                    x[k] = (i + 0.5) * p.dx;
                    y[k] = (j + 0.5) * p.dx;
                    int soil = j >= 0 && j < ns && pass == 0;
                    type[k] = j < 0 ? SPH_WALL : soil ? SPH_SOIL : SPH_FLUID;
                    rho[k] = soil ? p.soil_rho : p.rho0;
                    m[k] = rho[k] * p.dx * p.dx;
                    if (j < 0) { nyw[k] = 1.0; d[k] = -y[k]; }
                }
        for (int i = 0; i < nx; i++, k++) {
            x[k] = (i + 0.5) * p.dx;
            y[k] = (ns + nwat - 0.25) * p.dx;
            type[k] = SPH_SCREEN;
            rho[k] = p.rho0;
            m[k] = p.rho0 * p.dx * p.dx;
            nyw[k] = 1.0;
            d[k] = 0.5 * p.dx;
        }
        rc = k == n ? sph_prepare(s) : -100;
    }
    CHECK(rc == 0, "scene: prepare failed (%d): %s", rc, sph_errmsg(s));
    if (rc) { sph_destroy(s); return; }
    /* the views of the last rate evaluation's records: pd still holds them (the kinds as built:
     * coupling_seepage_soil turned the screens back) */
    const long nall = s->n + s->n_ghost;
    const double vs_frac = (1.0 - p.seepage_porosity) / p.soil_rho;
    long count[PAIR_NVIEW] = { 0 }, ghost_soil = 0, flipped_soil = 0;
    for (int v = 0; v < PAIR_NVIEW; v++) {
        const struct pair_view *w = pair_views_get(s, v);
        CHECK(w != NULL, "scene: view %s NULL after prepare", view_name[v]);
        if (!w) continue;
        long m = 0, bad_pre = 0, bad_rec = 0, bad_val = 0;
        for (long k = 0; k < nall; k++) {
            const struct pair_data *q = &s->pd[k];
            bad_pre += w->pre[k] != m;
            if (!in_view(v, q->type)) continue;
            const struct pair_vrec *r = &w->rec[m];
            bad_rec += r->k != k || r->type != q->type || r->x != q->x || r->y != q->y;
            if (v == PAIR_VIEW_SOIL) {
                const int sf = pair_views_source_code(s->n, s->ghost_src, s->ghost_flip, q->idx);
                bad_val += w->v[m] != q->m / q->rho || w->nf[m] != 1.0 - vs_frac * q->rho || w->sf[m] != sf;
                ghost_soil += PAIR_GHOST(w->sf[m]) != 0;
                flipped_soil += PAIR_FLIP(w->sf[m]) != 0;
            }
            if (v == PAIR_VIEW_WALL) bad_val += w->v[m] != s->mass[q->idx] / p.rho0;
            m++;
        }
        bad_pre += w->pre[nall] != m;
        count[v] = m;
        CHECK(!bad_pre, "scene: view %s: %ld of %ld pre[] entries wrong", view_name[v], bad_pre, nall + 1);
        CHECK(!bad_rec, "scene: view %s: %ld of %ld records wrong", view_name[v], bad_rec, m);
        CHECK(!bad_val, "scene: view %s: %ld of %ld values (v, nf, sf) wrong", view_name[v], bad_val, m);
    }
    /* the real particles: water 6 x (3 + 1) = 24, soil 18, walls 18, screens 6, and their ghosts */
    CHECK(count[PAIR_VIEW_WATER] > 24 && count[PAIR_VIEW_SOIL] > 18 && count[PAIR_VIEW_WALL] > 18,
          "scene: views of %ld water, %ld soil, %ld wall records: ghosts missing", count[PAIR_VIEW_WATER],
          count[PAIR_VIEW_SOIL], count[PAIR_VIEW_WALL]);
    CHECK(count[PAIR_VIEW_FLUID_LOOP] == count[PAIR_VIEW_WATER] + count[PAIR_VIEW_WALL],
          "scene: fluid loop %ld records, not water %ld + wall %ld (no repulsive walls)", count[PAIR_VIEW_FLUID_LOOP],
          count[PAIR_VIEW_WATER], count[PAIR_VIEW_WALL]);
    CHECK(count[PAIR_VIEW_SOIL_LOOP] > count[PAIR_VIEW_SOIL] + count[PAIR_VIEW_WALL] + 5,
          "scene: soil loop %ld records: the screens (6 and their images) missing", count[PAIR_VIEW_SOIL_LOOP]);
    CHECK(ghost_soil > 0, "scene: no ghost soil record (periodic images expected)");
    CHECK(flipped_soil > 0, "scene: no soil record with a flip (mirror images at the top expected)");
    sph_destroy(s);
}

int main(void)
{
    test_codes();
    test_hand();
    test_scene();
    printf("unit_pair_views: %d passed, %d failed\n", n_pass, n_fail);
    return n_fail ? 1 : 0;
}
