/*
 * coupling_seepage.c -- water-soil coupling in saturated soil: water (SPH_FLUID) and soil
 * skeleton (SPH_SOIL) particles overlap as two interpenetrating continua (mixture theory).
 *
 * REF1 Bui, Sako & Fukagawa (2007), J. Terramechanics 44:339 (seepage force between SPH phases).
 * REF2 Bui & Fukagawa (2013), Int. J. Numer. Anal. Meth. Geomech. 37:31 (pore pressure on the
 *      skeleton of a soil of saturated density).
 * REF3 Zienkiewicz, Chan, Pastor, Schrefler & Shiomi (1999), Computational Geomechanics, Wiley,
 *      ch. 2 (two-phase equations of a saturated porous medium).
 *
 * Two-phase momentum per unit volume of the mixture (REF3; porosity n, water density rho_w,
 * skeleton partial density rho_s = rho_sat - n rho_w, effective stress s', pore pressure p):
 *   pore water:  n rho_w dv_w/dt = -n grad p + n rho_w g - F_d
 *   skeleton:    rho_s dv_s/dt   = div s' - (1 - n) grad p + rho_s g + F_d
 *   F_d = n f,   f = gamma_w n (v_w - v_s) / k = gamma_w q / k   (seepage force, REF1)
 * with q = n (v_w - v_s) the Darcy flux and gamma_w = rho_w |g|.  Steady consequences: Darcy
 * q = k i; still water: p hydrostatic and d s'_yy/dy = (rho_sat - rho_w) g = gamma' (effective
 * stress gamma' z); upward gradient i: d s'_yy/dy = gamma' - gamma_w i, heave at i_c = gamma'/gamma_w.
 * Summed, the two equations are REF2's mixture equation rho_sat dv/dt = div (s' - p I) + rho_sat g,
 * in which a skeleton of saturated density carries the pore-pressure gradient; here the config's
 * rho_sat is split between the particle sets (skeleton particles carry rho_sat - n rho_w, so dry
 * soil weighs right too) and the skeleton gets its (1 - n) grad p and the drag explicitly.
 *
 * Representation of the pore water (superficial velocity): a water particle keeps its own
 * density rho_w, Tait pressure and volume everywhere, and inside the soil moves with the Darcy
 * flux relative to the skeleton, v_a = v_s + q = v_s + n (v_w - v_s).  So water crossing a soil
 * surface neither changes volume nor needs rearranging (with an apparent density n rho_w and the
 * porosity in the equation of state instead, water leaving the soil would have to pack 1/n
 * times denser, and the stiff Tait law turns the lag into suction jets).  The particle stands
 * for the pore water of its volume: it weighs n_a m_a g, keeps n_a of its internal force A_a
 * (pressure, viscosity, artificial viscosity of fluid_wcsph, ~ -grad p / rho_w per unit mass)
 * and hands F_a = (1 - n_a) m_a A_a to the skeleton.  Its inertia is m_a rather than n_a m_a: the
 * water's acceleration relative to the skeleton weighs 1/n too much, which matters only outside
 * Darcy's regime; its storage (compressibility) is that of free water.  Still water is then
 * hydrostatic whatever the porosity field, since n_a (-grad p + rho_w g) = 0.
 *
 * SPH forms (gathers in fixed neighbour order; every exchange is one pair value applied with
 * opposite signs, so total momentum changes only by the external forces, to round-off):
 *   porosity at water particle a: n_a = 1 - (1 - nbar_a) chi_a (see fill_record)
 *   pore pressure on the skeleton: soil i gets sum_a F_a V_i W_ia / S_a, S_a = sum_i V_i W_ia,
 *     i.e. -(1 - n) grad p per unit volume.
 *   drag (a pair form with the pore water's mass n_a m_a and f_ia = gamma_w n (v_w - v_s)/k
 *     = gamma_w (v_a - v_i)/k): soil i gains sum_a n_a m_a f_ia W_ia / (rho_i rho_a), water a loses
 *     sum_i m_i f_ia W_ia n_a / (rho_i rho_a), each W_ia weighted by omega_a = chi_a / S_a so that
 *     the water's total drag is the continuum n f chi_a even where a wall truncates its soil
 *     kernel (an unweighted sum loses the truncated part, and the water flows too fast along
 *     walls); pair coefficient C_ia = (gamma_w/k) n_a omega_a V_a V_i W_ia [kg s-1 per unit
 *     depth], force C_ia (v_a - v_i).
 *
 * Stiff drag: the explicit limit dt < k / (g n) is far below the CFL step for small k, so the drag
 * is not part of the leapfrog accelerations.  Each kick of length tau (integrator_leapfrog.c)
 * adds tau a of the other forces, v* = v + tau a, and solves the drag implicitly (backward Euler)
 * pair by pair for the relative velocity u* = v*_self - v*_q:
 *   dv_self = -(tau / m_self) sum_q C u* / (1 + tau lambda),  lambda = r_a + r_i,
 *   r_a = sum_i C_ia / m_a,  r_i = sum_a C_ia / m_i
 * (lambda: the local relaxation rate of the relative velocity of the two continua).  This is
 * unconditionally stable, conserves momentum pair by pair and gives the exact steady state
 * u = (relative non-drag acceleration) / lambda, Darcy's law, at any tau.  The first kick also
 * gives the predicted full-step velocity (tau2 = dt) for the rate evaluation.
 *
 * Walls: the skeleton sees no-slip dummy walls with its own dry density (wall mass x rho_s/rho_w);
 * SPH_SCREEN particles are dummy walls for the soil that water does not see (the records as the
 * soil sees them: pair_views_walls_for_soil; coupling_seepage_soil turns screens back).
 *
 * The pair search runs over the views of the pair records by kind (pair_views.c), which
 * coupling_seepage_pairs rebuilds after each pack.
 *
 * Units: densities [kg m-3], k [m s-1], gamma_w [N m-3], C [kg m-1 s-1] (2D), rates [s-1].
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "sim.h"
#include "kernel_cubic.h"
#include "pair_views.h"
#include "coupling_seepage.h"

#define SEEP_N_MIN 0.05   /* floor of the porosity seen by the water [1] */
#define SEEP_G_STD 9.81   /* |g| for gamma_w when the scene has no gravity [m s-2] */

/* One water-soil pair seen from one side: neighbour record, source_code of the neighbour's slot
 * (its real slot and flip bits, for the kicks), W_ij [m-2], drag coefficient C_ij [kg s-1 per
 * unit depth] (set after the rates, coupling_seepage_water / _soil; on the water side it holds
 * the soil's V_i = m_i / rho_i from fill_record until then). */
struct seep_pair { int k, sf; double w, c; };

struct coupling_seepage {
    long cap;                 /* slots of the per-slot arrays */
    double *por;              /* porosity n (water slots; soil: 1 - rho/rho_g; walls 0) [1] */
    double *cov;              /* S_a = sum_i V_i W_ai at water slots [1] */
    double *omg;              /* drag weight omega_a = chi_a / S_a at water slots [1] */
    double *rate;             /* drag relaxation rate r [s-1] */
    double *fx, *fy;          /* pressure force handed by water to the skeleton [N m-1] */
    double *dv[4];            /* kick velocity changes dvh x, y; dvp x, y [m s-1] */
    double *vp[4];            /* kick: v + tau a x, y; v + tau2 a x, y of the real slots [m s-1] */
    long rec_cap;             /* records of off, cnt, tid */
    long *off;                /* pairs of record k: buf[tid[k]].p[off[k] .. off[k] + cnt[k]) */
    int *cnt, *tid;           /* tid: the thread whose buffer holds the record's pairs */
    struct seep_buf { struct seep_pair *p; long n, cap; } *buf; /* one pair buffer per thread */
    int nbuf;
    double kfac;              /* gamma_w / k of this evaluation [kg m-3 s-1] (coupling_seepage_pairs) */
    double kfac_base;         /* gamma_w / k with the configured k */
    double vs_frac;           /* solid volume per soil mass (1 - n) / rho_s0 [m3 kg-1] */
};

int coupling_seepage_init(struct sim *s)
{
    struct coupling_seepage *c = calloc(1, sizeof *c);
    if (!c) return sim_error(s, SPH_ENOMEM, "coupling_seepage_init: out of memory");
    const struct sph_params *p = &s->par;
    double g = sqrt(p->gravity[0] * p->gravity[0] + p->gravity[1] * p->gravity[1]);
    double gamma_w = p->rho0 * (g > 0.0 ? g : SEEP_G_STD);             /* gamma_w = rho_w g */
    c->kfac_base = gamma_w / p->seepage_k;                            /* f / q */
    c->kfac = c->kfac_base;
    c->vs_frac = (1.0 - p->seepage_porosity) / p->soil_rho;
    s->seep = c;
    return 0;
}

void coupling_seepage_free(struct sim *s)
{
    struct coupling_seepage *c = s->seep;
    if (!c) return;
    free(c->por);
    free(c->cov);
    free(c->omg);
    free(c->rate);
    free(c->fx);
    free(c->fy);
    for (int k = 0; k < 4; k++) free(c->dv[k]);
    for (int k = 0; k < 4; k++) free(c->vp[k]);
    free(c->off);
    free(c->cnt);
    free(c->tid);
    for (int t = 0; t < c->nbuf; t++) free(c->buf[t].p);
    free(c->buf);
    free(c);
    s->seep = NULL;
    s->porosity = NULL;
}

static int grow(void **ptr, long n, size_t size)
{
    void *q = realloc(*ptr, (size_t)n * size);
    if (!q) return -1;
    *ptr = q;
    return 0;
}

/* Per-slot arrays for every slot (real + ghost), records' pair offsets. */
static int reserve(struct sim *s, struct coupling_seepage *c, long nall)
{
    int bad = 0;
    if (s->cap > c->cap) {
        double **a[] = { &c->por, &c->cov, &c->omg, &c->rate, &c->fx, &c->fy, &c->dv[0], &c->dv[1], &c->dv[2],
                         &c->dv[3], &c->vp[0], &c->vp[1], &c->vp[2], &c->vp[3] };
        for (size_t k = 0; k < sizeof a / sizeof a[0]; k++) bad |= grow((void **)a[k], s->cap, sizeof(double));
        if (!bad) c->cap = s->cap;
    }
    if (!bad && nall > c->rec_cap) {
        long cap = nall + nall / 4 + 64;
        bad |= grow((void **)&c->off, cap, sizeof(long)) | grow((void **)&c->cnt, cap, sizeof(int)) |
               grow((void **)&c->tid, cap, sizeof(int));
        if (!bad) c->rec_cap = cap;
    }
#ifdef _OPENMP
    int nt = omp_get_max_threads();
#else
    int nt = 1;
#endif
    if (!bad && nt > c->nbuf) {
        struct seep_buf *b = realloc(c->buf, (size_t)nt * sizeof *b);
        if (!b) bad = 1;
        else {
            memset(b + c->nbuf, 0, (size_t)(nt - c->nbuf) * sizeof *b);
            c->buf = b;
            c->nbuf = nt;
        }
    }
    s->porosity = c->por;
    return bad ? sim_error(s, SPH_ENOMEM, "coupling_seepage_pairs: out of memory for %ld slots", s->cap) : 0;
}

/* pair_views_source_code of slot j (PAIR_SRC, PAIR_FLIP, PAIR_GHOST). */
static inline int source_code(const struct sim *s, long j)
{
    return pair_views_source_code(s->n, s->ghost_src, s->ghost_flip, j);
}

/* Porosity seen by water: n_a = 1 - (1 - nbar_a) chi_a, with nbar_a the Shepard mean of the
 * skeleton's porosity n_i = 1 - (1 - n0) rho_i / rho_s0 (exactly n0 in undisturbed soil, whatever
 * the water particle's place among the soil particles) and chi_a = min(1, S_a / (theta (1 - B_a)))
 * the soil's presence: its kernel coverage S_a = sum_i V_i W_ai over the part of the kernel not
 * inside a no-slip wall (B_a = sum_w V_w W_aw over dummy wall particles; mirror and periodic walls
 * are completed by ghosts).  chi is 1 inside the soil, also next to walls, and falls to 0 across
 * the soil surface.  (A plain kernel sum of the solid volume ripples by ~0.1 % with the water's
 * place between soil particles, and a plain S_a falls towards walls: drag and weight would
 * vary with both.) */
#define SEEP_THETA 0.9

#define SEEP_HIT_CHUNK 256

static inline struct seep_pair *pairs_of(const struct coupling_seepage *c, long k, int *np)
{
    *np = c->cnt[k];
    return c->buf[c->tid[k]].p + c->off[k];
}

/* Make room in buffer b for m more pairs; -1 when memory runs out. */
static int buf_room(struct seep_buf *b, long m)
{
    if (b->n + m <= b->cap) return 0;
    long cap = 2 * (b->n + m) + 256;
    struct seep_pair *p = realloc(b->p, (size_t)cap * sizeof *p);
    if (!p) return -1;
    b->p = p;
    b->cap = cap;
    return 0;
}

/* The hits of a run of candidates: offsets in the run, x_ij, then W (seep_hit_weights). */
struct seep_hits {
    int off[SEEP_HIT_CHUNK];
    double dx[SEEP_HIT_CHUNK], dy[SEEP_HIT_CHUNK], w[SEEP_HIT_CHUNK];
};

/* Soil neighbours of real water record k within the support (r = 0 included: overlapping
 * lattices) appended to b in cell order with W, and n, S and the drag weight omega = chi / S.
 * Only the soil records are tested, then (where the record has soil neighbours: B_a is not
 * needed otherwise) the no-slip wall records: those of a neighbour row
 * [r0, re) are one run of the soil view and of the wall view (pair_views.c), in the same order, so
 * the hits, the pairs and each of the sums (S_a, n, B_a accumulate apart) are those of a scan of
 * the whole row.  Candidates are selected without branches, then only the hits are weighed.  The
 * soil records' lists hold the same pairs seen from the soil (fill_soil_record). */
static inline int row_hits(const struct pair_vrec *cand, long cb, long ce, double x, double y, double supp2,
                           struct seep_hits *h)
{
    int nh = 0;
    for (long kk = cb; kk < ce; kk++) {
        double ddx = x - cand[kk].x, ddy = y - cand[kk].y;
        h->off[nh] = (int)(kk - cb);
        h->dx[nh] = ddx;
        h->dy[nh] = ddy;
        nh += ddx * ddx + ddy * ddy < supp2;
    }
    return nh;
}

/* W of the hits, on plain arrays, so it vectorises (square roots 4 per AVX2 instruction). */
SPH_SIMD_CLONES
static void seep_hit_weights(const struct kernel_cubic *kc, int nh, struct seep_hits *h)
{
    const struct kernel_cubic k = *kc;
#pragma omp simd
    for (int hh = 0; hh < nh; hh++)
        h->w[hh] = kernel_cubic_w_select(&k, sqrt(h->dx[hh] * h->dx[hh] + h->dy[hh] * h->dy[hh]) * k.inv_h);
}

static int fill_record(struct sim *s, const struct kernel_cubic *kc, long k, struct seep_buf *b)
{
    struct coupling_seepage *c = s->seep;
    const struct pair_data *a = &s->pd[k];
    const double supp2 = s->support * s->support;
    const struct pair_view *vs = pair_views_get(s, PAIR_VIEW_SOIL), *vw = pair_views_get(s, PAIR_VIEW_WALL);
    double nsum = 0.0, cov = 0.0, wall = 0.0;
    long m0 = b->n;
    long rb[3], re[3];
    struct seep_hits hs;
    neighbour_cells_rows_of(&s->grid, k, rb, re);
    for (int r = 0; r < 3; r++) {
        const long r0 = vs->pre[rb[r]], r1 = vs->pre[re[r]];
        if (buf_room(b, r1 - r0)) return -1;
        for (long cb = r0; cb < r1; cb += SEEP_HIT_CHUNK) {
            long ce = r1 - cb > SEEP_HIT_CHUNK ? cb + SEEP_HIT_CHUNK : r1;
            int nh = row_hits(vs->rec, cb, ce, a->x, a->y, supp2, &hs);
            seep_hit_weights(kc, nh, &hs);
            for (int h = 0; h < nh; h++) {
                const long kq = cb + hs.off[h];
                const struct pair_vrec *q = &vs->rec[kq];
                const double w = hs.w[h];
                b->p[b->n++] = (struct seep_pair){ q->k, vs->sf[kq], w, vs->v[kq] }; /* c: V_i until _water */
                double vol_w = vs->v[kq] * w;             /* V_i W_ai */
                cov += vol_w;                             /* S_a */
                nsum += vs->nf[kq] * vol_w;               /* n_i V_i W_ai */
            }
        }
    }
    c->off[k] = m0;
    c->cnt[k] = (int)(b->n - m0);
    if (c->cnt[k] == 0) return 0;
    for (int r = 0; r < 3; r++) {
        const long r0 = vw->pre[rb[r]], r1 = vw->pre[re[r]];
        for (long cb = r0; cb < r1; cb += SEEP_HIT_CHUNK) {
            long ce = r1 - cb > SEEP_HIT_CHUNK ? cb + SEEP_HIT_CHUNK : r1;
            int nh = row_hits(vw->rec, cb, ce, a->x, a->y, supp2, &hs);
            seep_hit_weights(kc, nh, &hs);
            for (int h = 0; h < nh; h++) {
                const long kq = cb + hs.off[h];
                const double w = hs.w[h];
                wall += vw->v[kq] * w;                    /* B_a (V_w = m_w / rho0) */
            }
        }
    }
    double free = 1.0 - wall;
    double chi = free > 0.0 ? cov / (SEEP_THETA * free) : 1.0;
    chi = chi < 1.0 ? chi : 1.0;
    double n = 1.0 - (1.0 - nsum / cov) * chi;
    c->por[a->idx] = n > SEEP_N_MIN ? n : SEEP_N_MIN;
    c->cov[a->idx] = cov;
    c->omg[a->idx] = chi / cov;
    return 0;
}

/* Pair list of real soil record k: the water records (real and ghost) within its support, in
 * ascending record order, with W, searched from the soil record over the water view (a gather:
 * the record writes only its own list).  That is the transpose of the water records' lists
 * (fill_record): a soil record's neighbour rows are ascending, disjoint runs of records, and the
 * pair test is symmetric (same cells; x_i - x_a = -(x_a - x_i) exactly, so the same r^2 and the
 * same W).  c is set by coupling_seepage_soil. */
static int fill_soil_record(struct sim *s, const struct kernel_cubic *kc, long k, struct seep_buf *b)
{
    struct coupling_seepage *c = s->seep;
    const struct pair_data *a = &s->pd[k];
    const double supp2 = s->support * s->support;
    const struct pair_view *vw = pair_views_get(s, PAIR_VIEW_WATER);
    long m0 = b->n;
    long rb[3], re[3];
    struct seep_hits hs;
    neighbour_cells_rows_of(&s->grid, k, rb, re);
    for (int r = 0; r < 3; r++) {
        const long r0 = vw->pre[rb[r]], r1 = vw->pre[re[r]];
        if (buf_room(b, r1 - r0)) return -1;
        for (long cb = r0; cb < r1; cb += SEEP_HIT_CHUNK) {
            long ce = r1 - cb > SEEP_HIT_CHUNK ? cb + SEEP_HIT_CHUNK : r1;
            int nh = row_hits(vw->rec, cb, ce, a->x, a->y, supp2, &hs);
            seep_hit_weights(kc, nh, &hs);
            for (int h = 0; h < nh; h++) {
                const long kw = vw->rec[cb + hs.off[h]].k;
                b->p[b->n++] = (struct seep_pair){ (int)kw, source_code(s, s->pd[kw].idx), hs.w[h], 0.0 };
            }
        }
    }
    c->off[k] = m0;
    c->cnt[k] = (int)(b->n - m0);
    return 0;
}

/* Ghost slots take n and S of their source: a ghost far out in the mirror / periodic band has
 * a truncated neighbourhood, so its own sums would be wrong.  Inside a parallel region, after
 * the real slots' values are set. */
static void sync_ghosts(struct sim *s, struct coupling_seepage *c)
{
    const long n = s->n, nall = s->n + s->n_ghost;
#pragma omp for schedule(static) nowait
    for (long g = n; g < nall; g++) {
        long src = s->ghost_src[g - n];
        c->por[g] = c->por[src];
        c->cov[g] = c->cov[src];
        c->omg[g] = c->omg[src];
    }
}

/* Defaults of record k's slot and its pair list: a real water record's soil neighbours (with n,
 * S, omega) or a real soil record's water neighbours; ghost records have no list. */
static int pairs_of_record(struct sim *s, const struct kernel_cubic *kc, long k, int t, struct seep_buf *b)
{
    struct coupling_seepage *c = s->seep;
    const struct pair_data *d = &s->pd[k];
    c->tid[k] = t;
    c->off[k] = 0;
    c->cnt[k] = 0;
    if (d->idx >= s->n) return 0; /* a ghost: n, S of its source (sync_ghosts) */
    c->por[d->idx] = d->type == SPH_FLUID ? 1.0 : 0.0; /* free water 1; walls, screens 0 */
    c->cov[d->idx] = c->omg[d->idx] = 0.0;
    s->rho_rates[d->idx] = s->rho[d->idx]; /* the densities of these pairs, for a checkpoint's rebuild */
    if (d->type == SPH_FLUID) return fill_record(s, kc, k, b);
    if (d->type == SPH_SOIL) return fill_soil_record(s, kc, k, b);
    return 0;
}

int coupling_seepage_pairs(struct sim *s)
{
    struct coupling_seepage *c = s->seep;
    const long nall = s->n + s->n_ghost;
    const double f = s->par.seepage_k_startup_factor;
    c->kfac = (f > 1.0 && s->t < s->par.seepage_k_startup_end) ? c->kfac_base / f : c->kfac_base;
    int rc = reserve(s, c, nall), bad = 0;
    if (rc) return rc;
    struct kernel_cubic kc;
    kernel_cubic_init(&kc, s->par.h, s->par.dim);
    if ((rc = pair_views_build(s, c->vs_frac))) return rc;
#pragma omp parallel reduction(| : bad)
    {
#ifdef _OPENMP
        int t = omp_get_thread_num();
#else
        int t = 0;
#endif
        struct seep_buf *b = &c->buf[t];
        b->n = 0;
#pragma omp for schedule(dynamic, 128) /* pairs only near soil: balance them (gather, same result) */
        for (long k = 0; k < nall; k++) bad |= pairs_of_record(s, &kc, k, t, b) != 0;
        sync_ghosts(s, c);
    }
    if (bad) return sim_error(s, SPH_ENOMEM, "coupling_seepage_pairs: out of memory for the pair lists");
    return 0;
}


/* Pair coefficient C_ia = (gamma_w / k) n_a omega_a V_a V_i W_ia, same operands from both sides. */
static inline double pair_coeff(double kfac, double nw_omega, double v_w, double v_s, double w)
{
    return kfac * nw_omega * v_w * v_s * w;
}

/* Drag relaxation rate r_a and pair coefficients of water record k (real slot). */
static inline void water_coeffs(struct coupling_seepage *c, const struct pair_data *d, long k)
{
    const long i = d->idx;
    const double nf = c->por[i];
    c->rate[i] = c->kfac * nf * c->omg[i] * c->cov[i] / d->rho; /* r_a = sum_i C_ia / m_a */
    const double va = d->m / d->rho, nwo = nf * c->omg[i];
    int np;
    struct seep_pair *pp = pairs_of(c, k, &np);
    for (int p = 0; p < np; p++) /* c holds V_i = m_i / rho_i of the soil record (fill_record) */
        pp[p].c = pair_coeff(c->kfac, nwo, va, pp[p].c, pp[p].w);
}

void coupling_seepage_water(struct sim *s)
{
    struct coupling_seepage *c = s->seep;
    const long nall = s->n + s->n_ghost, n = s->n;
    const double gx = s->par.gravity[0], gy = s->par.gravity[1];
    const double bx = s->par.water_body_force[0], by = s->par.water_body_force[1];
#pragma omp parallel for schedule(static, 64) /* water and soil lie in parts of the cell order */
    for (long k = 0; k < nall; k++) {
        const struct pair_data *d = &s->pd[k];
        long i = d->idx;
        if (d->type != SPH_FLUID || i >= n) continue;
        double nf = c->por[i], ax = s->ax[i] - gx, ay = s->ay[i] - gy; /* internal acceleration A_a */
        c->fx[i] = (1.0 - nf) * d->m * ax;    /* F_a = (1 - n_a) m_a A_a, to the skeleton */
        c->fy[i] = (1.0 - nf) * d->m * ay;
        s->ax[i] = nf * (ax + gx + bx);       /* pore water: n_a of the internal force and weight */
        s->ay[i] = nf * (ay + gy + by);
        water_coeffs(c, d, k);
    }
}

/* Pore-pressure share (force: 1) and drag rate of soil record k. */
static inline __attribute__((always_inline)) void soil_one(struct sim *s, struct coupling_seepage *c, long k,
                                                           const int force)
{
    const struct pair_data *pd = s->pd, *a = &pd[k];
    const long i = a->idx;
    double fx = 0.0, fy = 0.0, sr = 0.0;
    int np;
    struct seep_pair *pp = pairs_of(c, k, &np);
    for (int p = 0; p < np; p++) {
        const struct pair_data *q = &pd[pp[p].k];
        const double w = pp[p].w;
        long j = q->idx;
        const int fl = PAIR_FLIP(pp[p].sf);
        const long src = PAIR_SRC(pp[p].sf);
        if (force) {
            double sh = w / c->cov[j];              /* share V_i W_ia / S_a, V_i applied below */
            fx += sh * ((fl & 1) ? -c->fx[src] : c->fx[src]);
            fy += sh * ((fl & 2) ? -c->fy[src] : c->fy[src]);
        }
        double nwo = c->por[j] * c->omg[j], va = q->m / q->rho;
        sr += nwo * va * w;                          /* sum_a n_a omega_a V_a W_ia */
        pp[p].c = pair_coeff(c->kfac, nwo, va, a->m / a->rho, w);
    }
    double vi_mi = 1.0 / a->rho;                    /* V_i / m_i */
    if (force) {
        s->ax[i] += fx * vi_mi;
        s->ay[i] += fy * vi_mi;
    }
    c->rate[i] = c->kfac * sr * vi_mi;              /* r_i = sum_a C_ia / m_i */
}

void coupling_seepage_soil(struct sim *s)
{
    struct coupling_seepage *c = s->seep;
    const long nall = s->n + s->n_ghost, n = s->n;
#pragma omp parallel for schedule(static, 64) /* water and soil lie in parts of the cell order */
    for (long k = 0; k < nall; k++) {
        struct pair_data *d = &s->pd[k];
        if (s->type[d->idx] == SPH_SCREEN) d->type = SPH_SCREEN; /* back to invisible for water */
        if (d->type != SPH_SOIL || d->idx >= n) continue;
        c->rate[d->idx] = 0.0;
        if (c->cnt[k] > 0) soil_one(s, c, k, 1);
        c->por[d->idx] = 1.0 - c->vs_frac * s->rho[d->idx];
    }
}

void coupling_seepage_coefficients(struct sim *s)
{
    struct coupling_seepage *c = s->seep;
    const long nall = s->n + s->n_ghost, n = s->n;
#pragma omp parallel for schedule(static, 64) /* water and soil lie in parts of the cell order */
    for (long k = 0; k < nall; k++) { /* the same arithmetic as coupling_seepage_water and _soil */
        const struct pair_data *d = &s->pd[k];
        if (d->idx >= n) continue;
        if (d->type == SPH_FLUID) water_coeffs(c, d, k);
        if (d->type != SPH_SOIL) continue;
        c->rate[d->idx] = 0.0;
        if (c->cnt[k] > 0) soil_one(s, c, k, 0);
        c->por[d->idx] = 1.0 - c->vs_frac * s->rho[d->idx];
    }
}

#define SEEP_KICK_CHUNK 64

/* f = c / (1 + tau lambda) of n pairs: plain arrays, vectorised (AVX2 clone picked at run time;
 * the same IEEE operations, so the same values as one pair at a time). */
SPH_SIMD_CLONES
static void kick_factors(int n, double tau, const double *restrict cc, const double *restrict lam,
                         double *restrict f)
{
    for (int p = 0; p < n; p++) f[p] = cc[p] / (1.0 + tau * lam[p]); /* backward Euler of the relative velocity */
}

/* Implicit drag of record k over tau (and tau2, nt = 2): dv of its slot into out[0..3].  With
 * u* = v*_self - v*_q for either phase, dv_self = -(tau / m_self) sum C u* / (1 + tau lambda).
 * Compiled for nt = 1 and 2; the self terms v + tau a are the same in every pair. */
static inline __attribute__((always_inline)) void kick_one(const struct sim *s, const struct coupling_seepage *c,
                                                           long k, double tau, double tau2, double out[4],
                                                           const int nt)
{
    const struct pair_data *a = &s->pd[k];
    const long i = a->idx;
    const double *rate = c->rate, *px0 = c->vp[0], *py0 = c->vp[1], *px1 = c->vp[2], *py1 = c->vp[3];
    const double ri = rate[i];
    const double xi0 = px0[i], yi0 = py0[i];
    const double xi1 = nt == 2 ? px1[i] : 0.0, yi1 = nt == 2 ? py1[i] : 0.0;
    double d0 = 0.0, d1 = 0.0, d2 = 0.0, d3 = 0.0;
    int np;
    const struct seep_pair *pp = pairs_of(c, k, &np);
    double cc[SEEP_KICK_CHUNK], lam[SEEP_KICK_CHUNK], f0[SEEP_KICK_CHUNK], f1[SEEP_KICK_CHUNK];
    for (int p0 = 0; p0 < np; p0 += SEEP_KICK_CHUNK) { /* in chunks: the factors first, then the sums in order */
        const int m = np - p0 < SEEP_KICK_CHUNK ? np - p0 : SEEP_KICK_CHUNK;
        for (int q = 0; q < m; q++) {
            cc[q] = pp[p0 + q].c;
            lam[q] = ri + rate[PAIR_SRC(pp[p0 + q].sf)]; /* lambda_ia = r_a + r_i */
        }
        kick_factors(m, tau, cc, lam, f0);
        if (nt == 2) kick_factors(m, tau2, cc, lam, f1);
        for (int q = 0; q < m; q++) {
            const int fl = PAIR_FLIP(pp[p0 + q].sf);
            const long src = PAIR_SRC(pp[p0 + q].sf);
            const double sx = (fl & 1) ? -1.0 : 1.0, sy = (fl & 2) ? -1.0 : 1.0;
            d0 += f0[q] * (xi0 - sx * px0[src]);
            d1 += f0[q] * (yi0 - sy * py0[src]);
            if (nt == 2) {
                d2 += f1[q] * (xi1 - sx * px1[src]);
                d3 += f1[q] * (yi1 - sy * py1[src]);
            }
        }
    }
    out[0] = -tau * d0 / a->m;
    out[1] = -tau * d1 / a->m;
    out[2] = nt == 2 ? -tau2 * d2 / a->m : 0.0;
    out[3] = nt == 2 ? -tau2 * d3 / a->m : 0.0;
}

void coupling_seepage_kick_loops(struct sim *s, const double *vx, const double *vy, const double *ax,
                                 const double *ay, double tau, double tau2)
{
    struct coupling_seepage *c = s->seep;
    const long nall = s->n + s->n_ghost, n = s->n;
    /* v* = v + tau a of every real slot, once (a pair's other side is always a real slot) */
#pragma omp for schedule(static)
    for (long i = 0; i < n; i++) {
        c->vp[0][i] = vx[i] + tau * ax[i];
        c->vp[1][i] = vy[i] + tau * ay[i];
        if (tau2 > 0.0) {
            c->vp[2][i] = vx[i] + tau2 * ax[i];
            c->vp[3][i] = vy[i] + tau2 * ay[i];
        }
    }
    /* every real slot is one record: its dv, 0 without pairs (and over tau2 without tau2) */
#pragma omp for schedule(dynamic, 64)
    for (long k = 0; k < nall; k++) {
        const struct pair_data *d = &s->pd[k];
        if (d->idx >= n) continue;
        double out[4] = { 0.0, 0.0, 0.0, 0.0 };
        if (c->cnt[k] > 0 && tau2 > 0.0) kick_one(s, c, k, tau, tau2, out, 2);
        else if (c->cnt[k] > 0) kick_one(s, c, k, tau, 0.0, out, 1);
        for (int m = 0; m < 4; m++) c->dv[m][d->idx] = out[m];
    }
}

void coupling_seepage_kick(struct sim *s, const double *vx, const double *vy, const double *ax, const double *ay,
                           double tau, double tau2)
{
#pragma omp parallel
    coupling_seepage_kick_loops(s, vx, vy, ax, ay, tau, tau2);
}

const double *coupling_seepage_dv(const struct sim *s, int which)
{
    return s->seep ? s->seep->dv[which] : NULL;
}

double *coupling_seepage_field(struct sim *s, const char *name)
{
    if (s->seep && s->seep->por && strcmp(name, "porosity") == 0) return s->seep->por;
    return NULL;
}
