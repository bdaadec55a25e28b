/*
 * fluid_wcsph.c -- weakly compressible SPH for water.
 *
 * REF1 Monaghan (1992), Annu. Rev. Astron. Astrophys. 30:543.
 * REF2 Morris, Fox & Zhu (1997), J. Comput. Phys. 136:214.
 * REF3 Monaghan (1994), J. Comput. Phys. 110:399.
 * REF4 Bui, Fukagawa, Sako & Ohno (2008), Int. J. Numer. Anal. Meth. Geomech. 32:1537.
 *
 * Continuity (REF1 Eq. 2.14):  d rho_i/dt = sum_j m_j v_ij . grad_i W_ij
 * Summation (REF1 Eq. 2.3):     rho_i = sum_j m_j W_ij over fluid and no-slip wall particles.
 *   (The Shepard-normalised ratio sum_j m_j W_ij / sum_j (m_j/rho_j) W_ij is not used as the
 *   density: with equal masses and equal rho_j it returns rho_j whatever the positions, so the
 *   fluid would never feel compression.  The scene builder instead scales the masses by the
 *   lattice kernel sum so that the initial lattice has rho = rho0 exactly.)
 * Momentum (REF1 Eq. 3.3):      dv_i/dt = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij
 *                                         + sum_j m_j (mu_i + mu_j) x_ij.grad_i W_ij v_ij
 *                                           / (rho_i rho_j (r_ij^2 + 0.01 h^2))   (REF2 Eq. 8)
 *                                         + g
 * Artificial viscosity (REF1 Eq. 4.1): Pi_ij = (-alpha c0 phi_ij + beta phi_ij^2) / rho_bar_ij
 *   for v_ij.x_ij < 0, phi_ij = h v_ij.x_ij / (r_ij^2 + 0.01 h^2).
 * XSPH (REF1 Eq. 4.3):          dx_i/dt = v_i - eps sum_j (m_j / rho_bar_ij) v_ij W_ij
 * Repulsive wall particles (REF3 Eq. 4.2): f = D [(r0/r)^n1 - (r0/r)^n2] x_ij / r^2, r < r0.
 * No-slip dummy walls (REF2; REF4 Eq. 38): the viscous term sees v_ij = beta (v_i - v_wall),
 *   beta = min(beta_max, 1 + d_B/d_A) (beta_max = 1.5 in REF2, REF4).  Each wall particle
 *   takes the pressure of the fluid around it, kernel-averaged, plus the hydrostatic part
 *   (REF5 Eq. 27):  p_w = [sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf] / sum_f W_wf,
 *   and the density of that pressure from the inverse Tait equation (REF5 Eq. 28), not the
 *   pressure of each interacting fluid particle pair by pair (REF4), which is unstable in a
 *   tank at rest.  A wall pushes but never pulls: p_w >= 0, and in wall pairs the fluid's own
 *   pressure is clipped at zero too, else tension at a free-surface front sucks fluid through
 *   the wall.
 * REF5 Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057.
 *
 * Data layout: every rate evaluation first packs what a pair needs of each particle (position,
 * velocity, density, p/rho^2, mass, kind) into one 64-byte record per particle, in cell order
 * (`struct pair_data`), so a neighbour row is one contiguous run of records.  All loops are
 * gathers: particle i writes only its own slots and visits its neighbours in cell order, so
 * results do not depend on the number of threads.
 */
#include <math.h>
#include <stdlib.h>
#include "sim.h"
#include "kernel_cubic.h"
#include "eos_tait.h"
#include "fluid_wcsph.h"
#include "pair_views.h"

/* Pressure of the stored density, p/rho^2 (for output and the pair records). */
void fluid_wcsph_eos(struct sim *s)
{
    const long nall = s->n + s->n_ghost;
    const double rho0 = s->par.rho0, b = s->tait_b, gam = s->par.gamma, pb = s->par.p_background;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nall; i++) {
        if (s->type[i] != SPH_FLUID) continue;
        double r = s->rho[i];
        double p = eos_tait_pressure(r, rho0, b, gam, pb);
        s->p[i] = p;
        s->pr2[i] = p / (r * r);
    }
}

int fluid_wcsph_pack(struct sim *s)
{
    const long nall = s->n + s->n_ghost;
    if (nall > s->pd_cap) {
        long cap = nall + nall / 4 + 64;
        free(s->pd);
        free(s->pdx);
        free(s->pdy);
        free(s->pdsel);
        s->pd = malloc((size_t)cap * sizeof *s->pd);
        s->pdx = malloc((size_t)cap * sizeof *s->pdx);
        s->pdy = malloc((size_t)cap * sizeof *s->pdy);
        s->pdsel = malloc((size_t)cap * sizeof *s->pdsel);
        if (!s->pd || !s->pdx || !s->pdy || !s->pdsel) {
            s->pd_cap = 0;
            return sim_error(s, SPH_ENOMEM, "fluid_wcsph_pack: out of memory for %ld pair records", cap);
        }
        s->pd_cap = cap;
    }
    const double rho0 = s->par.rho0, b = s->tait_b, gam = s->par.gamma, pb = s->par.p_background;
    const long *list = s->grid.list;
#pragma omp parallel for schedule(static)
    for (long k = 0; k < nall; k++) {
        long j = list[k];
        struct pair_data *d = &s->pd[k];
        d->x = s->x[j];
        d->y = s->y[j];
        d->vx = s->vx[j];
        d->vy = s->vy[j];
        d->rho = s->rho[j];
        d->m = s->mass[j];
        d->type = s->type[j];
        d->idx = (int)j;
        s->pdx[k] = d->x;
        s->pdy[k] = d->y;
        s->pdsel[k] = d->type <= SPH_WALL_REPULSIVE; /* not soil, screens */
        if (d->type == SPH_FLUID) { /* Tait equation of state */
            double p = eos_tait_pressure(d->rho, rho0, b, gam, pb);
            s->p[j] = p;
            d->pr2 = p / (d->rho * d->rho);
        } else {
            d->pr2 = 0.0;
        }
    }
    return 0;
}

/* Pressure of the wall record kw from the fluid around it (REF5 Eq. 27, 28). */
static inline __attribute__((always_inline)) void wall_pressure_one(struct sim *s, const struct kernel_cubic *k,
                                                                    long kw, const struct pair_view *vw)
{
    const struct pair_data *pd = s->pd;
    const double xi = pd[kw].x, yi = pd[kw].y, supp2 = s->support * s->support;
    const double gx = s->par.gravity[0], gy = s->par.gravity[1];
    double sw = 0.0, spw = 0.0, srw = 0.0;
    long rb[3], re[3];
    neighbour_cells_rows_of(&s->grid, kw, rb, re);
    for (int r = 0; r < 3; r++) {
        long b = rb[r], e = re[r];
        if (vw) { /* coupled: the water records of the row, in the same order */
            b = vw->pre[b];
            e = vw->pre[e];
        }
        for (long kk = b; kk < e; kk++) {
            const struct pair_data *q = &pd[vw ? vw->rec[kk].k : kk];
            if (q->type != SPH_FLUID) continue;
            double ddx = xi - q->x, ddy = yi - q->y, r2 = ddx * ddx + ddy * ddy;
            if (r2 >= supp2) continue;
            double w = kernel_cubic_w(k, sqrt(r2) * k->inv_h);
            double p = q->pr2 * q->rho * q->rho;
            sw += w;
            spw += p * w;
            srw += q->rho * (gx * ddx + gy * ddy) * w;
        }
    }
    double p = sw > 0.0 ? fmax((spw + srw) / sw, 0.0) : 0.0;
    double rho = eos_tait_density(fmax(p, s->par.p_background), s->par.rho0, s->tait_b, s->par.gamma,
                                  s->par.p_background);
    long j = pd[kw].idx;
    s->p[j] = p;
    s->rho[j] = rho;
    s->pd[kw].rho = rho;
    s->pd[kw].pr2 = p / (rho * rho);
}

void fluid_wcsph_wall_pressure(struct sim *s)
{
    struct kernel_cubic k;
    kernel_cubic_init(&k, s->par.h, s->par.dim);
    const long nall = s->n + s->n_ghost;
    /* two passes so no record is read while another thread writes it; coupled scenes visit the
     * water records only (pair_views_get), compiled apart so the others keep their loop */
    const struct pair_view *vw = pair_views_get(s, PAIR_VIEW_WATER);
    if (vw) {
#pragma omp parallel for schedule(static, 64)
        for (long kw = 0; kw < nall; kw++)
            if (s->pd[kw].type == SPH_WALL) wall_pressure_one(s, &k, kw, vw);
        return;
    }
#pragma omp parallel for schedule(static, 64)
    for (long kw = 0; kw < nall; kw++)
        if (s->pd[kw].type == SPH_WALL) wall_pressure_one(s, &k, kw, NULL);
}

static double density_one(const struct sim *s, const struct kernel_cubic *k, long ki)
{
    const struct pair_data *pd = s->pd;
    const double xi = pd[ki].x, yi = pd[ki].y, supp2 = s->support * s->support;
    double num = 0.0;
    long rb[3], re[3];
    neighbour_cells_rows_of(&s->grid, ki, rb, re);
    for (int r = 0; r < 3; r++) {
        long b = rb[r], e = re[r];
        for (long kk = b; kk < e; kk++) {
            const struct pair_data *q = &pd[kk];
            double ddx = xi - q->x, ddy = yi - q->y, r2 = ddx * ddx + ddy * ddy;
            if (r2 >= supp2 || q->type == SPH_WALL_REPULSIVE) continue;
            num += kernel_cubic_w(k, sqrt(r2) * k->inv_h) * q->m;
        }
    }
    return num;
}

void fluid_wcsph_density_summation(struct sim *s)
{
    struct kernel_cubic k;
    kernel_cubic_init(&k, s->par.h, s->par.dim);
    const long nall = s->n + s->n_ghost;
#pragma omp parallel for schedule(static)
    for (long ki = 0; ki < nall; ki++) {
        long i = s->pd[ki].idx;
        if (i < s->n && s->pd[ki].type == SPH_FLUID) s->rho[i] = density_one(s, &k, ki);
    }
}

/* Constants of the rate loop, derived once per call. */
struct rate_ctx {
    struct kernel_cubic k;
    double supp2, h, eta2;      /* eta2 = 0.01 h^2 */
    double alpha_c0, beta_av;   /* artificial viscosity */
    double nu, gx, gy;
    double rep_d, rep_r0;
    double beta_max;            /* cap of the no-slip extrapolation factor */
    int rep_n1, rep_n2;
    const long *vpre;           /* coupled scenes: the records the loop sees (pair_views_get) */
    const struct pair_vrec *vrec;
};

static inline double ipow(double a, int n)
{
    double r = 1.0;
    for (int k = 0; k < n; k++) r *= a;
    return r;
}

/* Monaghan (1994) repulsive force per unit mass on i from boundary particle j, REF3 Eq. 4.2. */
static inline void repulsive_pair(const struct rate_ctx *c, double dx, double dy, double r2,
                                  double *axi, double *ayi)
{
    double r = sqrt(r2);
    if (r >= c->rep_r0) return;
    double q = c->rep_r0 / r;
    double f = c->rep_d * (ipow(q, c->rep_n1) - ipow(q, c->rep_n2)) / r2;
    *axi += f * dx;
    *ayi += f * dy;
}

/* Which terms are on; rates_one is compiled once per combination (RATE_VARIANT), so the
 * pair loop carries no test of switched-off terms. */
enum { RATE_CONT = 1, RATE_AV = 2, RATE_VISC = 4, RATE_XSPH = 8, RATE_VIEW = 16 }; /* VIEW: coupled scene */

/* Accumulated rates of one particle. */
struct rate_acc { double ax, ay, drho, xsx, xsy; };

#define HIT_CHUNK 128

/* The hits of one fluid record, in order: their record numbers; repulsive or not; the pair
 * terms of fluid_pair_terms (continuity, pressure + AV force, viscous force, XSPH). */
struct fluid_hits {
    int k[HIT_CHUNK];
    int ok[HIT_CHUNK]; /* gather_hits' flags of a run of candidates */
    int rep[HIT_CHUNK];
    double drho[HIT_CHUNK], fx[HIT_CHUNK], fy[HIT_CHUNK], vx[HIT_CHUNK], vy[HIT_CHUNK], xsx[HIT_CHUNK], xsy[HIT_CHUNK];
};

/* Records of [b, e) within the kernel support of (xi, yi) that water interacts with (fluid,
 * dummy and repulsive walls), excluding r = 0 (the particle itself): their numbers appended to
 * the nh hits of h (returns the new count).  The flags come from a vectorised pass over the
 * records' positions (s->pdx, pdy, pdsel of fluid_wcsph_pack), the hits are then picked without
 * branches.  e - b <= HIT_CHUNK - nh. */
static inline int gather_hits(const struct sim *s, long b, long e, double xi, double yi, double supp2,
                              struct fluid_hits *h, int nh)
{
    int *ok = h->ok;
    neighbour_cells_near(s->pdx + b, s->pdy + b, s->pdsel + b, xi, yi, supp2, e - b, ok);
    for (long v = 0; v < e - b; v++) {
        h->k[nh] = (int)(b + v);
        nh += ok[v];
    }
    return nh;
}

/* The same over the view records [b, e) (only water and wall records, positions copied in
 * record order from the pack, so the same as s->pdx, pdy; their numbers). */
static inline int gather_hits_view(const struct pair_vrec *vr, long b, long e, double xi, double yi, double supp2,
                                   struct fluid_hits *h, int nh)
{
    for (long kk = b; kk < e; kk++) {
        double ddx = xi - vr[kk].x, ddy = yi - vr[kk].y, r2 = ddx * ddx + ddy * ddy;
        h->k[nh] = vr[kk].k;
        nh += (r2 < supp2) & (r2 > 0.0);
    }
    return nh;
}

/* The pair terms (REF1, REF2 Eq. 8, XSPH) of the hits of fluid record a, on plain arrays so they
 * vectorise (the neighbours' records and positions read with gathers); fl is a constant where it
 * is inlined.  x_ij, r and the kernel values (one square root, one division) are computed here
 * as kernel_cubic_pairs does, the same IEEE operations, so the same values.
 * A dummy wall neighbour has its pressure from fluid_wcsph_wall_pressure, a's pressure term
 * clamped at 0 and, for the viscous term, v_ij scaled by beta (REF4 Eq. 38).  AV only for
 * approaching pairs: phi = 0 when v_ij . x_ij >= 0 (no branch), and one division. */
static inline __attribute__((always_inline)) void fluid_terms_loop(const struct sim *s, const struct rate_ctx *c,
                                                                   const struct pair_data *a, int nh,
                                                                   struct fluid_hits *h, const int fl)
{
    const struct pair_data *pd = s->pd;
    const struct kernel_cubic kc = c->k;
    const double *pdx = s->pdx, *pdy = s->pdy, xi = a->x, yi = a->y;
    const double *wnx = s->wall_nx, *wny = s->wall_ny, *wd = s->wall_d;
    const double hh_av = c->h, eta2 = c->eta2, alpha_c0 = c->alpha_c0, beta_av = c->beta_av, nu = c->nu;
    const double beta_max = c->beta_max, rhoi = a->rho, vxi = a->vx, vyi = a->vy;
    const double pr2a = a->pr2, pr2w = pr2a > 0.0 ? pr2a : 0.0;
#pragma omp simd
    for (int hh = 0; hh < nh; hh++) {
        const int kk = h->k[hh];
        const struct pair_data *q = &pd[kk];
        const int fluid = q->type == SPH_FLUID;
        const double dx = xi - pdx[kk], dy = yi - pdy[kk]; /* x_ij */
        const double r2 = dx * dx + dy * dy, r = sqrt(r2), qh = r * kc.inv_h;
        const double fw = kernel_cubic_pair_fw(&kc, qh, 1.0 / r); /* dW/dr / r */
        const double vijx = vxi - q->vx, vijy = vyi - q->vy, rhoj = q->rho, mj = q->m;
        const double vdotr = vijx * dx + vijy * dy;
        h->rep[hh] = q->type == SPH_WALL_REPULSIVE;
        if (fl & RATE_CONT) h->drho[hh] = mj * vdotr * fw;
        double f = (fluid ? pr2a : pr2w) + q->pr2;
        if (fl & RATE_AV) {
            double rbar = 0.5 * (rhoi + rhoj);
            double phi_rbar = hh_av * (vdotr < 0.0 ? vdotr : 0.0) / ((r2 + eta2) * rbar); /* phi / rho_bar */
            f += phi_rbar * (-alpha_c0 + beta_av * phi_rbar * rbar);
        }
        h->fx[hh] = mj * f * fw * dx;
        h->fy[hh] = mj * f * fw * dy;
        if (fl & RATE_VISC) { /* mu = rho nu, REF2 Eq. 8 */
            double beta = 1.0;
            if (!fluid) { /* Eq. 38, REF4 */
                const long j = q->idx;
                double da = dx * wnx[j] + dy * wny[j] - wd[j];
                beta = da > 0.0 ? 1.0 + wd[j] / da : beta_max;
                beta = beta < beta_max ? beta : beta_max;
            }
            double v = mj * nu * (rhoi + rhoj) / (rhoi * rhoj) * r2 * fw / (r2 + eta2) * beta;
            h->vx[hh] = v * vijx;
            h->vy[hh] = v * vijy;
        }
        if (fl & RATE_XSPH) { /* fluid neighbours only: 0 for walls (subtracting 0 is exact) */
            double w = kernel_cubic_pair_w(&kc, qh) * mj / (0.5 * (rhoi + rhoj));
            h->xsx[hh] = fluid ? w * vijx : 0.0;
            h->xsy[hh] = fluid ? w * vijy : 0.0;
        }
    }
}

/* fluid_terms_loop with the flags as constants (4 hits per AVX2 instruction). */
SPH_SIMD_CLONES
static void fluid_pair_terms(const struct sim *s, const struct rate_ctx *c, const struct pair_data *a, int nh,
                             struct fluid_hits *h, int fl)
{
    switch (fl & (RATE_CONT | RATE_AV | RATE_VISC | RATE_XSPH)) {
#define TERMS_CASE(F) case F: fluid_terms_loop(s, c, a, nh, h, F); break;
    TERMS_CASE(0) TERMS_CASE(1) TERMS_CASE(2) TERMS_CASE(3) TERMS_CASE(4) TERMS_CASE(5) TERMS_CASE(6)
    TERMS_CASE(7) TERMS_CASE(8) TERMS_CASE(9) TERMS_CASE(10) TERMS_CASE(11) TERMS_CASE(12) TERMS_CASE(13)
    TERMS_CASE(14) TERMS_CASE(15)
#undef TERMS_CASE
    }
}

/* The pair terms of the nh hits of fluid record a, summed in their order (each term as the
 * one-pair expression did: a -= m f grad W, then the viscous and XSPH terms). */
static inline __attribute__((always_inline)) void fluid_hits_sum(struct sim *s, const struct rate_ctx *c,
                                                                 const struct pair_data *a, struct fluid_hits *h,
                                                                 int nh, struct rate_acc *acc, const int fl)
{
    fluid_pair_terms(s, c, a, nh, h, fl);
    int nrep = 0;
    for (int hh = 0; hh < nh; hh++) nrep += h->rep[hh];
    struct rate_acc l = *acc;
    for (int hh = 0; hh < nh; hh++) {
        if (nrep && h->rep[hh]) { /* repulsive wall particle (scenes with none skip the test) */
            const double dx = a->x - s->pdx[h->k[hh]], dy = a->y - s->pdy[h->k[hh]];
            repulsive_pair(c, dx, dy, dx * dx + dy * dy, &l.ax, &l.ay);
            continue;
        }
        if (fl & RATE_CONT) l.drho += h->drho[hh];
        l.ax -= h->fx[hh];
        l.ay -= h->fy[hh];
        if (fl & RATE_VISC) {
            l.ax += h->vx[hh];
            l.ay += h->vy[hh];
        }
        if (fl & RATE_XSPH) {
            l.xsx -= h->xsx[hh];
            l.xsy -= h->xsy[hh];
        }
    }
    *acc = l;
}

/* Gather over the neighbours of fluid record ki (fixed cell order).  The hits of the three rows
 * of cells go into one batch (summed whenever it would overflow), so the vectorised passes see all
 * of them at once; each sum still runs in the neighbours' order. */
static inline __attribute__((always_inline)) void rates_one(struct sim *s, const struct rate_ctx *c, long ki,
                                                            const int fl)
{
    const struct pair_data *pd = s->pd, *a = &pd[ki];
    const double xi = a->x, yi = a->y;
    const struct pair_vrec *vr = (fl & RATE_VIEW) ? c->vrec : NULL; /* NULL at compile time without */
    struct rate_acc acc = { 0, 0, 0, 0, 0 };
    struct fluid_hits h;
    long rb[3], re[3];
    int nh = 0;
    neighbour_cells_rows_of(&s->grid, ki, rb, re);
    for (int r = 0; r < 3; r++) {
        long b = rb[r], e = re[r];
        if (vr) { /* coupled: only water and wall records, the same ones in the same order */
            b = c->vpre[b];
            e = c->vpre[e];
        }
        while (b < e) {
            if (nh > HIT_CHUNK - HIT_CHUNK / 4) { /* little room left: sum the batch */
                fluid_hits_sum(s, c, a, &h, nh, &acc, fl);
                nh = 0;
            }
            const long room = HIT_CHUNK - nh, ee = e - b > room ? b + room : e;
            nh = vr ? gather_hits_view(vr, b, ee, xi, yi, c->supp2, &h, nh)
                    : gather_hits(s, b, ee, xi, yi, c->supp2, &h, nh);
            b = ee;
        }
    }
    if (nh) fluid_hits_sum(s, c, a, &h, nh, &acc, fl);
    long i = a->idx;
    s->ax[i] = acc.ax + c->gx;
    s->ay[i] = acc.ay + c->gy;
    if (fl & RATE_CONT) s->drho[i] = acc.drho;
    if (fl & RATE_XSPH) {
        s->xsx[i] = s->par.xsph_eps * acc.xsx;
        s->xsy[i] = s->par.xsph_eps * acc.xsy;
    }
}

#define RATE_VARIANT(F)                                                                     \
    static void rates_all_##F(struct sim *s, const struct rate_ctx *c)                      \
    {                                                                                       \
        const long nall = s->n + s->n_ghost, n = s->n;                                      \
        _Pragma("omp parallel for schedule(dynamic, 128)")                                  \
        for (long ki = 0; ki < nall; ki++)                                                  \
            if (s->pd[ki].type == SPH_FLUID && s->pd[ki].idx < n) rates_one(s, c, ki, F);  \
    }
RATE_VARIANT(0) RATE_VARIANT(1) RATE_VARIANT(2) RATE_VARIANT(3) RATE_VARIANT(4) RATE_VARIANT(5)
RATE_VARIANT(6) RATE_VARIANT(7) RATE_VARIANT(8) RATE_VARIANT(9) RATE_VARIANT(10) RATE_VARIANT(11)
RATE_VARIANT(12) RATE_VARIANT(13) RATE_VARIANT(14) RATE_VARIANT(15)
RATE_VARIANT(16) RATE_VARIANT(17) RATE_VARIANT(18) RATE_VARIANT(19) RATE_VARIANT(20) RATE_VARIANT(21)
RATE_VARIANT(22) RATE_VARIANT(23) RATE_VARIANT(24) RATE_VARIANT(25) RATE_VARIANT(26) RATE_VARIANT(27)
RATE_VARIANT(28) RATE_VARIANT(29) RATE_VARIANT(30) RATE_VARIANT(31)
#undef RATE_VARIANT

static void (*const rate_variants[32])(struct sim *, const struct rate_ctx *) = {
    rates_all_0, rates_all_1, rates_all_2, rates_all_3, rates_all_4, rates_all_5, rates_all_6, rates_all_7,
    rates_all_8, rates_all_9, rates_all_10, rates_all_11, rates_all_12, rates_all_13, rates_all_14, rates_all_15,
    rates_all_16, rates_all_17, rates_all_18, rates_all_19, rates_all_20, rates_all_21, rates_all_22, rates_all_23,
    rates_all_24, rates_all_25, rates_all_26, rates_all_27, rates_all_28, rates_all_29, rates_all_30, rates_all_31,
};

void fluid_wcsph_rates(struct sim *s)
{
    const struct sph_params *p = &s->par;
    struct rate_ctx c;
    kernel_cubic_init(&c.k, p->h, p->dim);
    c.supp2 = s->support * s->support;
    c.h = p->h;
    c.eta2 = 0.01 * p->h * p->h;
    c.alpha_c0 = p->av_alpha * p->c0;
    c.beta_av = p->av_beta;
    c.nu = p->nu;
    c.gx = p->gravity[0];
    c.gy = p->gravity[1];
    c.beta_max = p->wall_beta_max;
    c.rep_d = p->repulsive_d;
    c.rep_r0 = p->repulsive_r0;
    c.rep_n1 = p->repulsive_n1;
    c.rep_n2 = p->repulsive_n2;
    const struct pair_view *view = pair_views_get(s, PAIR_VIEW_FLUID_LOOP);
    c.vpre = view ? view->pre : NULL;
    c.vrec = view ? view->rec : NULL;
    const int fl = (p->density_mode == SPH_DENSITY_CONTINUITY ? RATE_CONT : 0) |
                   (p->av_alpha > 0.0 || p->av_beta > 0.0 ? RATE_AV : 0) | (p->nu > 0.0 ? RATE_VISC : 0) |
                   (p->xsph_eps > 0.0 ? RATE_XSPH : 0) | (view ? RATE_VIEW : 0);
    rate_variants[fl](s, &c);
}
