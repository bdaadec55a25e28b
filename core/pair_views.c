/*
 * pair_views.c -- views of the pair records by particle kind (coupled scenes, params.seepage).
 *
 * The pair records s->pd (fluid_wcsph_pack) hold every slot, real and ghost, in cell order, so
 * a neighbour row of cells is one run of records [r0, re).  A view lists the records of some
 * kinds in the same order, with pre[k] the number of them before record k: the ones of the row
 * are rec[pre[r0] .. pre[re]), in the order of a scan of the row, so a loop over the view visits
 * the same pairs in the same order as a scan of the row that skips the other kinds, and its sums
 * are the same bitwise.  The views (PAIR_VIEW_*):
 *   WATER       SPH_FLUID: the wall pressure of fluid_wcsph_wall_pressure;
 *   SOIL        SPH_SOIL, with V = m / rho, the soil's porosity n_i = 1 - vs_frac rho_i
 *               (vs_frac = (1 - n0) / rho_s0) and the source code of the slot: the coupling's
 *               pair search from the water (coupling_seepage.c);
 *   WALL        SPH_WALL, with V_w = m_w / rho0: the wall coverage B_a of the water;
 *   FLUID_LOOP  SPH_FLUID, SPH_WALL, SPH_WALL_REPULSIVE: fluid_wcsph_rates;
 *   SOIL_LOOP   SPH_SOIL, SPH_WALL, SPH_SCREEN: soil_sph_rates (screens are walls for the soil,
 *               nothing for the water).
 * The per-record values are the same operations as each pair did with the record.
 *
 * The soil sees the no-slip dummy walls with its own dry density: before the soil rates a wall
 * record's mass is m_w rho_s0 / rho0 and a screen record is a wall (pair_views_walls_for_soil).
 */
#include <stdlib.h>
#include "sim.h"
#include "pair_views.h"

struct pair_views {
    long cap;                        /* slots of the views' arrays (at least nall + 1) */
    struct pair_view view[PAIR_NVIEW];
};

int pair_views_init(struct sim *s)
{
    s->views = calloc(1, sizeof *s->views);
    return s->views ? 0 : sim_error(s, SPH_ENOMEM, "pair_views_init: out of memory");
}

void pair_views_free(struct sim *s)
{
    struct pair_views *pv = s->views;
    if (!pv) return;
    for (int v = 0; v < PAIR_NVIEW; v++) {
        free(pv->view[v].pre);
        free(pv->view[v].rec);
        free(pv->view[v].v);
        free(pv->view[v].nf);
        free(pv->view[v].sf);
    }
    free(pv);
    s->views = NULL;
}

static int grow(void **ptr, long n, size_t size)
{
    void *q = realloc(*ptr, (size_t)n * size);
    if (!q) return -1;
    *ptr = q;
    return 0;
}

/* Room for nall records in every view. */
static int reserve(struct sim *s, struct pair_views *pv, long nall)
{
    if (nall + 1 <= pv->cap) return 0;
    long cap = nall + nall / 4 + 64;
    int bad = 0;
    for (int v = 0; v < PAIR_NVIEW; v++) {
        struct pair_view *w = &pv->view[v];
        bad |= grow((void **)&w->pre, cap, sizeof(long)) | grow((void **)&w->rec, cap, sizeof(struct pair_vrec));
        if (v == PAIR_VIEW_SOIL || v == PAIR_VIEW_WALL) bad |= grow((void **)&w->v, cap, sizeof(double));
        if (v == PAIR_VIEW_SOIL)
            bad |= grow((void **)&w->nf, cap, sizeof(double)) | grow((void **)&w->sf, cap, sizeof(int));
    }
    if (bad) return sim_error(s, SPH_ENOMEM, "pair_views_build: out of memory for %ld records", nall);
    pv->cap = cap;
    return 0;
}

int pair_views_build(struct sim *s, double vs_frac)
{
    struct pair_views *pv = s->views;
    const long nall = s->n + s->n_ghost;
    int rc = reserve(s, pv, nall);
    if (rc) return rc;
    const struct pair_data *pd = s->pd;
    long m[PAIR_NVIEW] = { 0 };
    struct pair_view *vw = &pv->view[PAIR_VIEW_WATER], *vs = &pv->view[PAIR_VIEW_SOIL];
    struct pair_view *vwl = &pv->view[PAIR_VIEW_WALL];
    struct pair_view *vf = &pv->view[PAIR_VIEW_FLUID_LOOP], *vsl = &pv->view[PAIR_VIEW_SOIL_LOOP];
    const double rho0 = s->par.rho0;
    for (long k = 0; k < nall; k++) {
        const struct pair_data *d = &pd[k];
        const int t = d->type;
        for (int v = 0; v < PAIR_NVIEW; v++) pv->view[v].pre[k] = m[v];
        const struct pair_vrec e = { d->x, d->y, (int)k, t };
        if (t == SPH_FLUID) vw->rec[m[PAIR_VIEW_WATER]++] = e;
        if (t == SPH_SOIL) {
            long j = m[PAIR_VIEW_SOIL]++;
            vs->rec[j] = e;
            vs->v[j] = d->m / d->rho;
            vs->nf[j] = 1.0 - vs_frac * d->rho;
            vs->sf[j] = pair_views_source_code(s->n, s->ghost_src, s->ghost_flip, d->idx);
        }
        if (t == SPH_WALL) {
            long j = m[PAIR_VIEW_WALL]++;
            vwl->rec[j] = e;
            vwl->v[j] = s->mass[d->idx] / rho0;
        }
        if (t == SPH_FLUID || t == SPH_WALL || t == SPH_WALL_REPULSIVE) vf->rec[m[PAIR_VIEW_FLUID_LOOP]++] = e;
        if (t == SPH_SOIL || t == SPH_WALL || t == SPH_SCREEN) vsl->rec[m[PAIR_VIEW_SOIL_LOOP]++] = e;
    }
    for (int v = 0; v < PAIR_NVIEW; v++) pv->view[v].pre[nall] = m[v];
    return 0;
}

const struct pair_view *pair_views_get(const struct sim *s, int which)
{
    return s->views && s->views->cap > 0 ? &s->views->view[which] : NULL;
}

void pair_views_walls_for_soil(struct sim *s)
{
    const double f = s->par.soil_rho / s->par.rho0; /* wall mass seen by the soil per wall mass */
    const long nall = s->n + s->n_ghost;
#pragma omp parallel for schedule(static)
    for (long k = 0; k < nall; k++) {
        struct pair_data *d = &s->pd[k];
        if (d->type == SPH_SCREEN) d->type = SPH_WALL; /* a screen is a wall for the soil */
        if (d->type == SPH_WALL) d->m = s->mass[d->idx] * f; /* soil sees V_w rho_s0 */
    }
}

void pair_views_moved(struct sim *s)
{
    struct pair_view *w = &s->views->view[PAIR_VIEW_SOIL_LOOP];
    const long nv = w->pre[s->n + s->n_ghost];
#pragma omp parallel for schedule(static)
    for (long v = 0; v < nv; v++) {
        const struct pair_data *d = &s->pd[w->rec[v].k];
        w->rec[v].x = d->x;
        w->rec[v].y = d->y;
    }
}
