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
#ifdef _OPENMP
#include <omp.h>
#endif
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

/* The view a record of type t belongs to, as a bit per view. */
static inline unsigned views_of(int t)
{
    unsigned b = 0;
    if (t == SPH_FLUID) b |= 1u << PAIR_VIEW_WATER;
    if (t == SPH_SOIL) b |= 1u << PAIR_VIEW_SOIL;
    if (t == SPH_WALL) b |= 1u << PAIR_VIEW_WALL;
    if (t == SPH_FLUID || t == SPH_WALL || t == SPH_WALL_REPULSIVE) b |= 1u << PAIR_VIEW_FLUID_LOOP;
    if (t == SPH_SOIL || t == SPH_WALL || t == SPH_SCREEN) b |= 1u << PAIR_VIEW_SOIL_LOOP;
    return b;
}

/* Records [b, e) into the views, m[v] the records of view v before record b. */
static void build_range(struct sim *s, struct pair_views *pv, double vs_frac, long b, long e, long m[PAIR_NVIEW])
{
    const struct pair_data *pd = s->pd;
    struct pair_view *vs = &pv->view[PAIR_VIEW_SOIL], *vwl = &pv->view[PAIR_VIEW_WALL];
    const double rho0 = s->par.rho0;
    for (long k = b; k < e; k++) {
        const struct pair_data *d = &pd[k];
        const unsigned in = views_of(d->type);
        const struct pair_vrec r = { d->x, d->y, (int)k, d->type };
        for (int v = 0; v < PAIR_NVIEW; v++) {
            struct pair_view *w = &pv->view[v];
            w->pre[k] = m[v];
            if (in & (1u << v)) w->rec[m[v]++] = r;
        }
        if (d->type == SPH_SOIL) {
            long j = m[PAIR_VIEW_SOIL] - 1;
            vs->v[j] = d->m / d->rho;
            vs->nf[j] = 1.0 - vs_frac * d->rho;
            vs->sf[j] = pair_views_source_code(s->n, s->ghost_src, s->ghost_flip, d->idx);
        }
        if (d->type == SPH_WALL) vwl->v[m[PAIR_VIEW_WALL] - 1] = s->mass[d->idx] / rho0;
    }
}

/* In parallel without atomics: each thread counts the records of each view in its block of
 * records, then fills its block from the counts of the blocks before it, so every view is in
 * record order whatever the thread count. */
int pair_views_build(struct sim *s, double vs_frac)
{
    struct pair_views *pv = s->views;
    const long nall = s->n + s->n_ghost;
    int rc = reserve(s, pv, nall);
    if (rc) return rc;
#ifdef _OPENMP
    const int ntmax = omp_get_max_threads();
#else
    const int ntmax = 1;
#endif
    long blk[ntmax][PAIR_NVIEW]; /* records of each view in each thread's block */
#pragma omp parallel
    {
#ifdef _OPENMP
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
        const int t = 0, nt = 1;
#endif
        const long b = nall * t / nt, e = nall * (t + 1) / nt;
        long m[PAIR_NVIEW] = { 0 };
        for (long k = b; k < e; k++) {
            const unsigned in = views_of(s->pd[k].type);
            for (int v = 0; v < PAIR_NVIEW; v++) m[v] += (in >> v) & 1u;
        }
        for (int v = 0; v < PAIR_NVIEW; v++) blk[t][v] = m[v];
#pragma omp barrier
        for (int v = 0; v < PAIR_NVIEW; v++) {
            m[v] = 0;
            for (int u = 0; u < t; u++) m[v] += blk[u][v];
        }
        build_range(s, pv, vs_frac, b, e, m);
        if (t == nt - 1)
            for (int v = 0; v < PAIR_NVIEW; v++) pv->view[v].pre[nall] = m[v];
    }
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
