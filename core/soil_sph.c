/*
 * soil_sph.c -- SPH discretisation of elastic-plastic Drucker-Prager soil (SPH_SOIL).
 *
 * REF1 Bui, Fukagawa, Sako & Ohno (2008), Int. J. Numer. Anal. Meth. Geomech. 32:1537.
 * REF2 Monaghan (1992), Annu. Rev. Astron. Astrophys. 30:543.
 * REF3 Monaghan (2000), J. Comput. Phys. 159:290 (artificial stress).
 * REF4 Gray, Monaghan & Swift (2001), Comput. Methods Appl. Mech. Engrg. 190:6641.
 *
 * Velocity gradient over soil neighbours (REF1 Eq. 33):
 *   L^{ab}_i = \sum_j (m_j/\rho_j) (v^a_j - v^a_i) \partial_b W_{ij}
 *   strain rate \dot\varepsilon^{ab} = (L^{ab} + L^{ba})/2,  spin w_xy = (L^{xy} - L^{yx})/2.
 * Stress rate: the Jaumann-rate Drucker-Prager law of soil_drucker_prager.h (REF1 Eq. 27).
 * Density by continuity (REF2 Eq. 2.14): d\rho_i/dt = \sum_j m_j v_{ij} . \nabla_i W_{ij}.
 * Momentum (REF1 Eq. 35):
 *   dv^a_i/dt = \sum_j m_j (\sigma^{ab}_i/\rho_i^2 + \sigma^{ab}_j/\rho_j^2 - \Pi_{ij}\delta^{ab}
 *               + f_{ij}^n (R^{ab}_i + R^{ab}_j)) \partial_b W_{ij} + g^a
 *   Pi_ij: Monaghan artificial viscosity (REF2 Eq. 4.1) with the soil's alpha, beta and the
 *   P-wave speed c_p = sqrt((K + 4G/3)/rho_s) as sound speed (the fastest elastic wave).
 *   Its length is h in phi = h v.x / (r^2 + eta^2), or a fixed length l (soil_av_length): the
 *   alpha term is then a viscosity ~ alpha c_p l that stays the same when dx is refined, a
 *   regularisation of the rate-independent law with a length of the material's own.
 *   Artificial stress (REF3 Eq. 4.5; REF4 Eqs. 4.7-4.12): f_ij = W(r_ij)/W(dx), and R is
 *   built in the principal frame, R'^{aa} = -eps sigma'^{aa}/rho^2 where sigma'^{aa} > 0, else
 *   0, rotated back by theta with tan 2 theta = 2 s_xy/(s_xx - s_yy).
 * Positions move with v (no XSPH for soil).
 *
 * Boundaries: a no-slip dummy wall particle j seen by soil particle i takes i's stress,
 * density and artificial stress, and the velocity v_j = v_i - beta (v_i - v_wall),
 * beta = min(beta_max, 1 + d_B/d_A) as for water (REF1 Eq. 38).  The pair terms of wall
 * particles that belong to a rigid body are also recorded per soil particle for the body's
 * contact force (rigid_body.h).  Mirror and periodic ghosts
 * carry the stress of their source (boundary_ghosts.c: shear negated by a mirror).
 *
 * Time integration (integrator_leapfrog.c): the stress is kicked like the density, with the
 * rate evaluated once per step at the predicted state:
 *   sigma^{n+1/2} = R(sigma^n + dt/2 dsigma^n),  sigma^{n+1} = R(sigma^{n+1/2} + dt/2 dsigma^{n+1})
 * R the return corrections (tension cracking, then scaling back; soil_dp_return).
 *
 * Loop structure (every sum over a particle's neighbours in cell order, a gather, so the
 * result does not depend on the thread count): the neighbours of the three rows of cells in one
 * batch (soil_select), the kernel values (kernel_cubic_pairs), a scalar gather of the
 * neighbours' values, the pair terms in a vectorised pass (soil_pair_terms), the ordered sums;
 * then the stress rates of all soil particles in a vectorised pass (soil_stress_rates).
 *
 * Water in the pores acts through coupling_seepage.c (seepage force, pore pressure).  Soil
 * against repulsive wall particles is refused by sph_prepare.
 *
 * Units: stress [Pa], strain [1], rates [s-1], densities [kg m-3], E [Pa], c_p [m s-1].
 */
#include <math.h>
#include <stdlib.h>
#include "sim.h"
#include "kernel_cubic.h"
#include "soil_drucker_prager.h"
#include "soil_sph.h"
#include "rigid_body.h"
#include "pair_views.h"

struct soil_ctx {
    struct kernel_cubic k;
    double supp2, eta2;
    double l_av, alpha_c, beta_av;  /* artificial viscosity: length l (h or fixed), c = c_p */
    double beta_max, gx, gy;
    double as_eps, as_n, inv_wdx; /* artificial stress; 1 / W(dx) */
    const struct pair_view *view; /* coupled scenes: the records the loop sees (pair_views_get) */
};

/* R of one stress state in the principal frame, rotated back (REF4 Eqs. 4.8-4.12). */
static void artificial_stress_one(double eps, double rho, const double sig[4], double r[3])
{
    double sxx = sig[0], syy = sig[1], sxy = sig[3];
    double hd = 0.5 * (sxx - syy);
    if (0.5 * (sxx + syy) + sqrt(hd * hd + sxy * sxy) <= 0.0) { /* largest principal stress <= 0 */
        r[0] = r[1] = r[2] = 0.0;
        return;
    }
    double th = 0.5 * atan2(2.0 * sxy, sxx - syy);
    double c = cos(th), sn = sin(th), c2 = c * c, s2 = sn * sn, cs = c * sn;
    double s1 = c2 * sxx + 2.0 * cs * sxy + s2 * syy;   /* principal stresses */
    double s2p = s2 * sxx - 2.0 * cs * sxy + c2 * syy;
    double k = -eps / (rho * rho);
    double r1 = s1 > 0.0 ? k * s1 : 0.0, r2 = s2p > 0.0 ? k * s2p : 0.0;
    r[0] = c2 * r1 + s2 * r2;
    r[1] = s2 * r1 + c2 * r2;
    r[2] = cs * (r1 - r2);
}

/* Accumulated sums of one soil particle. */
struct soil_acc { double ax, ay, drho, lxx, lxy, lyx, lyy; };

/* Soil pair records in cell order (one per pair record; only soil ones are filled, with the
 * artificial stress R of their slot), and the positions and selection flags of all records for
 * soil_select. */
static int soil_pack(struct sim *s, int with_as)
{
    const long nall = s->n + s->n_ghost;
    if (nall > s->spd_cap) {
        long cap = nall + nall / 4 + 64;
        free(s->spd);
        free(s->spx);
        free(s->spy);
        free(s->spsel);
        s->spd = malloc((size_t)cap * sizeof *s->spd);
        s->spx = malloc((size_t)cap * sizeof *s->spx);
        s->spy = malloc((size_t)cap * sizeof *s->spy);
        s->spsel = malloc((size_t)cap * sizeof *s->spsel);
        if (!s->spd || !s->spx || !s->spy || !s->spsel) {
            s->spd_cap = 0;
            return sim_error(s, SPH_ENOMEM, "soil_sph_rates: out of memory for %ld soil records", cap);
        }
        s->spd_cap = cap;
    }
#pragma omp parallel for schedule(static, 64)
    for (long k = 0; k < nall; k++) {
        const struct pair_data *d = &s->pd[k];
        s->spx[k] = d->x;
        s->spy[k] = d->y;
        s->spsel[k] = d->type == SPH_SOIL || d->type == SPH_WALL;
        struct soil_pair_data *o = &s->spd[k];
        if (d->type != SPH_SOIL) { /* read by soil_hits_gather, then replaced for walls */
            *o = (struct soil_pair_data){ 0 };
            continue;
        }
        long j = d->idx;
        double ir2 = 1.0 / (d->rho * d->rho);
        o->sxx = s->sxx[j] * ir2;
        o->syy = s->syy[j] * ir2;
        o->sxy = s->sxy[j] * ir2;
        double r[3] = { 0.0, 0.0, 0.0 };
        if (with_as) { /* R of the record's own slot (a ghost's from its own stress) */
            const double sig[4] = { s->sxx[j], s->syy[j], s->szz[j], s->sxy[j] };
            artificial_stress_one(s->par.soil_as_eps, s->rho[j], sig, r);
        }
        o->rxx = r[0];
        o->ryy = r[1];
        o->rxy = r[2];
        o->has_r = o->rxx != 0.0 || o->ryy != 0.0 || o->rxy != 0.0; /* R = 0 unless in tension */
        o->vol = d->m / d->rho;
        o->pad = 0;
    }
    return 0;
}

#define SOIL_HIT_CHUNK 128

/* The neighbours of one soil record, in order: their record numbers, x_ij, r^2, q = r/h,
 * dW/dr / r (kernel_cubic_pairs); what soil_hits_gather reads of each neighbour (v_j - v_i,
 * V_j = m_j/rho_j, m_j, the stress sum t of the momentum equation, 2 rho_bar); then the pair
 * terms of soil_pair_terms: the velocity-gradient and continuity terms and the force. */
struct soil_hits {
    int k[SOIL_HIT_CHUNK];
    int ok[SOIL_HIT_CHUNK]; /* soil_select's flags of a run of candidates */
    double dx[SOIL_HIT_CHUNK], dy[SOIL_HIT_CHUNK], r2[SOIL_HIT_CHUNK], q[SOIL_HIT_CHUNK], fw[SOIL_HIT_CHUNK];
    double vjix[SOIL_HIT_CHUNK], vjiy[SOIL_HIT_CHUNK], volj[SOIL_HIT_CHUNK], mj[SOIL_HIT_CHUNK];
    double txx[SOIL_HIT_CHUNK], tyy[SOIL_HIT_CHUNK], txy[SOIL_HIT_CHUNK], rsum[SOIL_HIT_CHUNK];
    double lxx[SOIL_HIT_CHUNK], lxy[SOIL_HIT_CHUNK], lyx[SOIL_HIT_CHUNK], lyy[SOIL_HIT_CHUNK];
    double drho[SOIL_HIT_CHUNK], fx[SOIL_HIT_CHUNK], fy[SOIL_HIT_CHUNK];
};

/* What soil record a needs of its nh hits, into the hits' arrays, as for soil neighbours: on
 * plain arrays, the records read with gathers, so it vectorises.  Returns the number of wall
 * hits, which soil_hits_walls then redoes.  The artificial stress is not in t here:
 * soil_hits_artificial_stress adds it (a pow) where either side has R. */
SPH_SIMD_CLONES
static int soil_hits_gather(const struct sim *s, long ka, int nh, struct soil_hits *h)
{
    const struct pair_data *pd = s->pd, *a = &pd[ka];
    const struct soil_pair_data *spd = s->spd, *si = &spd[ka];
    const double avx = a->vx, avy = a->vy, arho = a->rho, sixx = si->sxx, siyy = si->syy, sixy = si->sxy;
    int nwall = 0;
#pragma omp simd reduction(+ : nwall)
    for (int hh = 0; hh < nh; hh++) {
        const int kk = h->k[hh];
        const struct pair_data *q = &pd[kk];
        const struct soil_pair_data *sj = &spd[kk]; /* soil_pack fills every record */
        nwall += q->type == SPH_WALL;
        h->vjix[hh] = q->vx - avx; /* v_j - v_i */
        h->vjiy[hh] = q->vy - avy;
        h->volj[hh] = sj->vol;
        h->mj[hh] = q->m;
        h->txx[hh] = sixx + sj->sxx;
        h->tyy[hh] = siyy + sj->syy;
        h->txy[hh] = sixy + sj->sxy;
        h->rsum[hh] = arho + q->rho; /* 2 rho_bar */
    }
    return nwall;
}

/* The hits of soil record a that are no-slip dummy walls: the wall takes a's stress and density
 * and the extrapolated velocity v_j = v_i - beta (v_i - v_wall) (REF1 Eq. 38). */
static void soil_hits_walls(const struct sim *s, const struct soil_ctx *c, const struct pair_data *a,
                            const struct soil_pair_data *si, int nh, struct soil_hits *h)
{
    for (int hh = 0; hh < nh; hh++) {
        const struct pair_data *q = &s->pd[h->k[hh]];
        if (q->type != SPH_WALL) continue;
        long j = q->idx;
        double da = h->dx[hh] * s->wall_nx[j] + h->dy[hh] * s->wall_ny[j] - s->wall_d[j];
        double beta = da > 0.0 ? 1.0 + s->wall_d[j] / da : c->beta_max; /* Eq. 38, REF1 */
        beta = beta < c->beta_max ? beta : c->beta_max;
        double vjx = a->vx - beta * (a->vx - q->vx), vjy = a->vy - beta * (a->vy - q->vy);
        h->vjix[hh] = vjx - a->vx;
        h->vjiy[hh] = vjy - a->vy;
        h->volj[hh] = q->m / a->rho;
        h->txx[hh] = si->sxx + si->sxx;
        h->tyy[hh] = si->syy + si->syy;
        h->txy[hh] = si->sxy + si->sxy;
        h->rsum[hh] = a->rho + a->rho;
    }
}

/* The artificial stress term of the hits where either side has R (REF3 Eq. 4.5), added to t. */
static void soil_hits_artificial_stress(const struct sim *s, const struct soil_ctx *c,
                                        const struct soil_pair_data *si, int nh, struct soil_hits *h)
{
    for (int hh = 0; hh < nh; hh++) {
        const struct pair_data *q = &s->pd[h->k[hh]];
        const struct soil_pair_data *sj = q->type == SPH_WALL ? si : &s->spd[h->k[hh]];
        if (!si->has_r && !sj->has_r) continue;
        double fn = pow(kernel_cubic_pair_w(&c->k, h->q[hh]) * c->inv_wdx, c->as_n);
        h->txx[hh] += fn * (si->rxx + sj->rxx);
        h->tyy[hh] += fn * (si->ryy + sj->ryy);
        h->txy[hh] += fn * (si->rxy + sj->rxy);
    }
}

/* The pair terms of the hits from the gathered values, on plain arrays, so it vectorises (4
 * hits per AVX2 instruction): the velocity-gradient and continuity terms, Monaghan's Pi
 * (REF2 Eq. 4.1, zero for receding pairs, one division: Pi = (-alpha c phi + beta phi^2) /
 * rho_bar, phi = l v.x / D, D = r^2 + eta^2) and the momentum term. */
SPH_SIMD_CLONES
static void soil_pair_terms(const struct soil_ctx *c, int nh, struct soil_hits *h)
{
    const double l_av = c->l_av, eta2 = c->eta2, beta_av = c->beta_av, alpha_c = c->alpha_c;
#pragma omp simd
    for (int hh = 0; hh < nh; hh++) {
        const double dx = h->dx[hh], dy = h->dy[hh], fw = h->fw[hh];
        const double gwx = fw * dx, gwy = fw * dy; /* grad_i W_ij */
        const double vjix = h->vjix[hh], vjiy = h->vjiy[hh], volj = h->volj[hh], mj = h->mj[hh];
        h->lxx[hh] = volj * vjix * gwx;
        h->lxy[hh] = volj * vjix * gwy;
        h->lyx[hh] = volj * vjiy * gwx;
        h->lyy[hh] = volj * vjiy * gwy;
        h->drho[hh] = mj * (vjix * gwx + vjiy * gwy);
        const double vdotr = -(vjix * dx + vjiy * dy); /* v_ij . x_ij */
        const double hv = l_av * (vdotr < 0.0 ? vdotr : 0.0), d2 = h->r2[hh] + eta2;
        const double pi = 2.0 * hv * (beta_av * hv - alpha_c * d2) / (d2 * d2 * h->rsum[hh]);
        const double txx = h->txx[hh] - pi, tyy = h->tyy[hh] - pi, txy = h->txy[hh];
        h->fx[hh] = mj * (txx * gwx + txy * gwy);
        h->fy[hh] = mj * (txy * gwx + tyy * gwy);
    }
}

/* The records of [b, e) (cell order) that soil record a interacts with, appended to the nh hits
 * of h (returns the new count): soil and no-slip wall records within the support, r > 0, in
 * order.  The flags come from a vectorised pass over the records' positions (s->spx, spy), the
 * hits are then picked without branches, and only they get x_ij.  Coupled scenes read the view
 * instead (only soil, wall and screen records, in the same order; the records' own numbers in
 * h->k).  e - b <= SOIL_HIT_CHUNK - nh. */
static int soil_select(const struct sim *s, const struct pair_view *vw, const struct pair_data *a, long b,
                       long e, double supp2, struct soil_hits *h, int nh)
{
    if (vw) {
        const struct pair_vrec *vr = vw->rec;
        for (long v = b; v < e; v++) {
            double ddx = a->x - vr[v].x, ddy = a->y - vr[v].y, r2 = ddx * ddx + ddy * ddy;
            h->k[nh] = vr[v].k;
            h->dx[nh] = ddx;
            h->dy[nh] = ddy;
            nh += !(r2 >= supp2) & !(r2 <= 0.0);
        }
        return nh;
    }
    int *ok = h->ok;
    neighbour_cells_near(s->spx + b, s->spy + b, s->spsel + b, a->x, a->y, supp2, e - b, ok);
    const int n0 = nh;
    for (long v = 0; v < e - b; v++) {
        h->k[nh] = (int)(b + v);
        nh += ok[v];
    }
    for (int hh = n0; hh < nh; hh++) {
        h->dx[hh] = a->x - s->spx[h->k[hh]];
        h->dy[hh] = a->y - s->spy[h->k[hh]];
    }
    return nh;
}

/* The pair terms of the nh hits of soil record a, summed in their order (in a local copy, so
 * the sums stay in registers: h cannot alias it), and the contact force of a rigid body's wall. */
static void soil_hits_sum(const struct sim *s, const struct soil_ctx *c, const struct pair_data *a,
                          const struct soil_pair_data *si, struct soil_hits *h, int nh, struct soil_acc *acc)
{
    kernel_cubic_pairs(&c->k, nh, h->dx, h->dy, h->r2, h->q, h->fw, NULL);
    if (soil_hits_gather(s, a - s->pd, nh, h)) soil_hits_walls(s, c, a, si, nh, h);
    if (c->as_eps > 0.0) soil_hits_artificial_stress(s, c, si, nh, h); /* else no record has R */
    soil_pair_terms(c, nh, h);
    struct soil_acc l = *acc;
    for (int hh = 0; hh < nh; hh++) {
        l.lxx += h->lxx[hh];
        l.lxy += h->lxy[hh];
        l.lyx += h->lyx[hh];
        l.lyy += h->lyy[hh];
        l.drho -= h->drho[hh];
        l.ax += h->fx[hh];
        l.ay += h->fy[hh];
    }
    *acc = l;
    if (s->body) /* contact with rigid bodies, rigid_body.c */
        for (int hh = 0; hh < nh; hh++) {
            const struct pair_data *q = &s->pd[h->k[hh]];
            if (q->type == SPH_WALL) rigid_body_contact_add(s, a->idx, q->idx, h->fx[hh], h->fy[hh]);
        }
}

/* Gather over the neighbours of soil record ki (fixed cell order), then the rates.  The hits of
 * the three rows of cells go into one batch (summed whenever it would overflow), so the
 * vectorised passes see all of them at once; each sum still runs in the neighbours' order. */
static void soil_rates_one(struct sim *s, const struct soil_ctx *c, long ki, struct soil_hits *h)
{
    const struct pair_data *pd = s->pd, *a = &pd[ki];
    const long i = a->idx;
    const struct soil_pair_data *si = &s->spd[ki];
    struct soil_acc acc = { 0, 0, 0, 0, 0, 0, 0 };
    if (s->body) rigid_body_contact_clear(s, i); /* contact with rigid bodies, rigid_body.c */
    const struct pair_view *vw = c->view;
    int nh = 0;
    long rb[3], re[3];
    neighbour_cells_rows_of(&s->grid, ki, rb, re);
    for (int r = 0; r < 3; r++) {
        long b = rb[r], e = re[r];
        if (vw) {
            b = vw->pre[b];
            e = vw->pre[e];
        }
        for (long cb = b; cb < e;) {
            if (nh > SOIL_HIT_CHUNK - SOIL_HIT_CHUNK / 4) { /* little room left: sum the batch */
                soil_hits_sum(s, c, a, si, h, nh, &acc);
                nh = 0;
            }
            const long room = SOIL_HIT_CHUNK - nh, ce = e - cb > room ? cb + room : e;
            nh = soil_select(s, vw, a, cb, ce, c->supp2, h, nh);
            cb = ce;
        }
    }
    if (nh) soil_hits_sum(s, c, a, si, h, nh, &acc);
    s->ax[i] = acc.ax + c->gx;
    s->ay[i] = acc.ay + c->gy;
    s->drho[i] = acc.drho;
    s->dexx[i] = acc.lxx; /* strain rate and spin; the stress rate follows in soil_stress_rates */
    s->deyy[i] = acc.lyy;
    s->dexy[i] = 0.5 * (acc.lxy + acc.lyx);
    s->wxy[i] = 0.5 * (acc.lxy - acc.lyx);
}

/* The per-particle soil passes (stress rate, stress kick) run over all particles in chunks of
 * this many, one chunk per call of their vectorised range function. */
#define SOIL_PASS_CHUNK 256

/* The Jaumann-rate D-P stress rate (REF1 Eq. 27) of the soil particles of [0, n) from their
 * stress, strain rate and spin, vectorised (branch-free soil_dp_rate; other particles keep
 * their values).  restrict parameters rather than omp simd: omp simd would give each lane its
 * own copy of sig, eps and rate (their addresses are taken), and those copies do not vectorise. */
SPH_SIMD_CLONES
static void stress_rate_range(const struct soil_dp *m, const int *restrict type, const double *restrict sxx,
                              const double *restrict syy, const double *restrict szz, const double *restrict sxy,
                              const double *restrict dexx, const double *restrict deyy,
                              const double *restrict dexy, const double *restrict wxy, double *restrict dsxx,
                              double *restrict dsyy, double *restrict dszz, double *restrict dsxy, long n)
{
    const struct soil_dp mm = *m;
    for (long i = 0; i < n; i++) {
        const int soil = type[i] == SPH_SOIL;
        const double sig[4] = { sxx[i], syy[i], szz[i], sxy[i] }, eps[3] = { dexx[i], deyy[i], dexy[i] };
        double rate[4];
        soil_dp_rate(&mm, sig, eps, wxy[i], rate);
        dsxx[i] = soil ? rate[0] : dsxx[i];
        dsyy[i] = soil ? rate[1] : dsyy[i];
        dszz[i] = soil ? rate[2] : dszz[i];
        dsxy[i] = soil ? rate[3] : dsxy[i];
    }
}

/* Whether [b, e) holds a soil particle (the passes skip chunks of water and walls: the cell
 * order keeps the mound's particles together). */
static int chunk_has_soil(const int *type, long b, long e)
{
    int any = 0;
    for (long i = b; i < e; i++) any |= type[i] == SPH_SOIL;
    return any;
}

static void soil_stress_rates(struct sim *s)
{
    const long n = s->n;
    /* chunks dealt round robin: the soil lies in one part of the cell order */
#pragma omp parallel for schedule(static, 1)
    for (long b = 0; b < n; b += SOIL_PASS_CHUNK) {
        const long m = n - b > SOIL_PASS_CHUNK ? SOIL_PASS_CHUNK : n - b;
        if (chunk_has_soil(s->type, b, b + m))
            stress_rate_range(&s->soil_m, s->type + b, s->sxx + b, s->syy + b, s->szz + b, s->sxy + b, s->dexx + b,
                              s->deyy + b, s->dexy + b, s->wxy + b, s->dsxx + b, s->dsyy + b, s->dszz + b,
                              s->dsxy + b, m);
    }
}

int soil_sph_rates(struct sim *s)
{
    const struct sph_params *p = &s->par;
    struct soil_ctx c;
    kernel_cubic_init(&c.k, p->h, p->dim);
    c.supp2 = s->support * s->support;
    c.l_av = p->soil_av_length > 0.0 ? p->soil_av_length : p->h;
    c.eta2 = 0.01 * p->h * p->h;
    c.alpha_c = p->soil_av_alpha * s->soil_cp;
    c.beta_av = p->soil_av_beta;
    c.beta_max = p->wall_beta_max;
    c.gx = p->gravity[0];
    c.gy = p->gravity[1];
    c.as_eps = p->soil_as_eps;
    c.as_n = p->soil_as_n;
    c.inv_wdx = 1.0 / kernel_cubic_w(&c.k, p->dx * c.k.inv_h);
    c.view = pair_views_get(s, PAIR_VIEW_SOIL_LOOP);
    int rc = soil_pack(s, c.as_eps > 0.0);
    if (rc) return rc;
    const long nall = s->n + s->n_ghost, n = s->n;
    /* dynamic: the soil records lie in one part of the cell order (a mound under water), so
     * static halves would give one thread all of them; a gather, so the result is the same */
#pragma omp parallel
    {
        struct soil_hits h; /* per thread */
#pragma omp for schedule(dynamic, 32)
        for (long ki = 0; ki < nall; ki++)
            if (s->pd[ki].type == SPH_SOIL && s->pd[ki].idx < n) soil_rates_one(s, &c, ki, &h);
    }
    soil_stress_rates(s);
    return 0;
}

/* One soil substep (params.soil_substeps, integrator_substeps.c): the pair records of the last
 * full rate evaluation take the moved soil particles, and the soil rates are evaluated again
 * over the same cells.  In a substep d a particle moves by d |v|, far less than a cell (the
 * support 2h); a pair that enters the support in it is found if its cells are adjacent, and one
 * that is not would have r within d |v| of 2h, where W and grad W vanish.  Ghost records move
 * with their source (a mirror negates the component it reflects) and take its velocity, density
 * and stress as boundary_ghosts_sync does.  Water and wall records are not read or moved (params.c
 * refuses rigid bodies with substeps). */
int soil_sph_substep_rates(struct sim *s, double d)
{
    const long nall = s->n + s->n_ghost, n = s->n;
    struct pair_data *pd = s->pd;
#pragma omp parallel for schedule(static, 256)
    for (long k = 0; k < nall; k++) {
        struct pair_data *q = &pd[k];
        if (q->type != SPH_SOIL) continue;
        const long j = q->idx;
        if (j < n) {
            q->x = s->x[j];
            q->y = s->y[j];
            q->vx = s->vx[j];
            q->vy = s->vy[j];
            q->rho = s->rho[j];
            continue;
        }
        const long src = s->ghost_src[j - n]; /* a ghost: its source's displacement of this substep */
        const int f = s->ghost_flip[j - n];
        const double sx = (f & 1) ? -1.0 : 1.0, sy = (f & 2) ? -1.0 : 1.0;
        q->x = s->x[j] = q->x + sx * d * s->vxh[src];
        q->y = s->y[j] = q->y + sy * d * s->vyh[src];
        q->vx = s->vx[j] = sx * s->vx[src];
        q->vy = s->vy[j] = sy * s->vy[src];
        q->rho = s->rho[j] = s->rho[src];
        s->sxx[j] = s->sxx[src]; /* a mirror copies the normal stresses and negates the shear */
        s->syy[j] = s->syy[src];
        s->szz[j] = s->szz[src];
        s->sxy[j] = ((f & 1) ^ (f >> 1)) ? -s->sxy[src] : s->sxy[src];
    }
    pair_views_moved(s);
    pair_views_walls_for_soil(s); /* screens are walls again (coupling_seepage_soil undid it) */
    return soil_sph_rates(s);
}

/* The arrays the stress kick reads and writes. */
struct kick_arrays {
    const int *type;
    double *sxx, *syy, *szz, *sxy, *sxxh, *syyh, *szzh, *sxyh, *p, *exx, *eyy, *exy, *gmax;
    const double *dsxx, *dsyy, *dszz, *dsxy, *dexx, *deyy, *dexy;
};

/* The stress kicks of one particle i, branch-free: a particle that is not soil keeps its
 * values (p is the fluid's too).  First sigma^{n+1/2} = R(sigma^n + half dsigma) (kick_drift
 * only), then sigma = R(sigma^{n+1/2} + half dsigma), the prediction sigma^{n+1} in kick_drift. */
static inline void kick_stress_half(const struct soil_dp *m, const struct kick_arrays a, long i, double half)
{
    const int soil = a.type[i] == SPH_SOIL;
    double h[4] = { a.sxx[i] + half * a.dsxx[i], a.syy[i] + half * a.dsyy[i], a.szz[i] + half * a.dszz[i],
                    a.sxy[i] + half * a.dsxy[i] };
    soil_dp_return(m, h);
    a.sxxh[i] = soil ? h[0] : a.sxxh[i];
    a.syyh[i] = soil ? h[1] : a.syyh[i];
    a.szzh[i] = soil ? h[2] : a.szzh[i];
    a.sxyh[i] = soil ? h[3] : a.sxyh[i];
}

static inline void kick_stress_full(const struct soil_dp *m, const struct kick_arrays a, long i, double half)
{
    const int soil = a.type[i] == SPH_SOIL;
    double sg[4] = { a.sxxh[i] + half * a.dsxx[i], a.syyh[i] + half * a.dsyy[i], a.szzh[i] + half * a.dszz[i],
                     a.sxyh[i] + half * a.dsxy[i] };
    soil_dp_return(m, sg);
    /* accumulated strain: half a step at each kick (it feeds no rate) */
    const double e3[3] = { a.exx[i] + half * a.dexx[i], a.eyy[i] + half * a.deyy[i], a.exy[i] + half * a.dexy[i] };
    a.sxx[i] = soil ? sg[0] : a.sxx[i];
    a.syy[i] = soil ? sg[1] : a.syy[i];
    a.szz[i] = soil ? sg[2] : a.szz[i];
    a.sxy[i] = soil ? sg[3] : a.sxy[i];
    a.p[i] = soil ? -(sg[0] + sg[1] + sg[2]) / 3.0 : a.p[i]; /* mean pressure, kept current */
    a.exx[i] = soil ? e3[0] : a.exx[i];
    a.eyy[i] = soil ? e3[1] : a.eyy[i];
    a.exy[i] = soil ? e3[2] : a.exy[i];
    a.gmax[i] = soil ? soil_dp_max_shear_strain(e3) : a.gmax[i];
}

/* The kicks over particles [b, e), vectorised (4 particles per AVX2 instruction) with the same
 * IEEE operations per particle as a scalar loop.  omp simd: each i touches only its own entries. */
SPH_SIMD_CLONES
static void kick_stress_range(const struct sim *s, long b, long e, double half, int to_half)
{
    const struct kick_arrays a = { s->type, s->sxx, s->syy, s->szz, s->sxy, s->sxxh, s->syyh, s->szzh,
                                   s->sxyh, s->p, s->exx, s->eyy, s->exy, s->gamma_max, s->dsxx, s->dsyy,
                                   s->dszz, s->dsxy, s->dexx, s->deyy, s->dexy };
    const struct soil_dp m = s->soil_m;
    if (to_half) {
#pragma omp simd
        for (long i = b; i < e; i++) kick_stress_half(&m, a, i, half);
    }
#pragma omp simd
    for (long i = b; i < e; i++) kick_stress_full(&m, a, i, half);
}

void soil_sph_kick_stress_loop(struct sim *s, double half, int to_half)
{
    const long n = s->n;
    /* chunks dealt round robin: the soil lies in one part of the cell order */
#pragma omp for schedule(static, 1) nowait
    for (long b = 0; b < n; b += SOIL_PASS_CHUNK) {
        const long e = n - b > SOIL_PASS_CHUNK ? b + SOIL_PASS_CHUNK : n;
        if (chunk_has_soil(s->type, b, e)) kick_stress_range(s, b, e, half, to_half);
    }
}

void soil_sph_kick_stress(struct sim *s, double half, int to_half)
{
#pragma omp parallel
    soil_sph_kick_stress_loop(s, half, to_half);
}

void soil_sph_pressure(struct sim *s)
{
#pragma omp parallel for schedule(static)
    for (long i = 0; i < s->n; i++)
        if (s->type[i] == SPH_SOIL) s->p[i] = -(s->sxx[i] + s->syy[i] + s->szz[i]) / 3.0;
}

void soil_sph_drive(struct sim *s, long i)
{
    s->vx[i] = s->par.soil_shear_rate * s->y[i];
    s->vy[i] = 0.0;
}
