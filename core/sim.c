/*
 * sim.c -- life cycle of `struct sim`: creation, parameter checks, particle storage.
 *
 * Fields are registered in one table (field_table) so that growing, permuting and looking
 * fields up by name all walk the same list.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "sim.h"
#include "output_hdf5.h"
#include "rigid_body.h"
#include "emitter.h"
#include "coupling_seepage.h"
#include "probes.h"
#include "gauges.h"

int sim_error(struct sim *s, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->errmsg, sizeof s->errmsg, fmt, ap);
    va_end(ap);
    return code;
}

const char *sph_errmsg(const struct sim *s) { return s ? s->errmsg : "no simulation"; }

void sph_params_default(struct sph_params *p)
{
    memset(p, 0, sizeof *p);
    p->dim = 2;
    p->dx = 0.01;
    p->h = 0.012;
    p->rho0 = 1000.0;
    p->c0 = 20.0;
    p->gamma = 7.0;
    p->av_alpha = 0.1;
    p->xsph_eps = 0.0;
    p->density_mode = SPH_DENSITY_CONTINUITY;
    p->cfl = 1.0;
    p->domain_hi[0] = p->domain_hi[1] = p->domain_hi[2] = 1.0;
    p->wall_beta_max = 1.5;
    p->repulsive_n1 = 12;
    p->repulsive_n2 = 6;
    p->max_density_error = 0.1;
    p->max_energy_gain = 0.0;
    p->reorder_every = 10;
}

struct sim *sph_create(void)
{
    struct sim *s = calloc(1, sizeof *s);
    if (s) sph_params_default(&s->par);
    return s;
}

/* One entry per per-particle array (struct sim_field, sim.h); its key is the member name. */

static int field_table(struct sim *s, struct sim_field *f)
{
    int k = 0;
#define F(p, sz, car, nm, isint) f[k++] = (struct sim_field){ (void **)&s->p, sz, car, nm, isint, #p }
    F(x, sizeof(double), 1, "x", 0);
    F(y, sizeof(double), 1, "y", 0);
    F(vx, sizeof(double), 1, "vx", 0);
    F(vy, sizeof(double), 1, "vy", 0);
    F(rho, sizeof(double), 1, "rho", 0);
    F(p, sizeof(double), 1, "p", 0);
    F(mass, sizeof(double), 1, "mass", 0);
    F(type, sizeof(int), 1, "type", 1);
    F(id, sizeof(int), 1, "id", 1);
    F(ax, sizeof(double), 1, "ax", 0);
    F(ay, sizeof(double), 1, "ay", 0);
    F(drho, sizeof(double), 1, "drho", 0);
    F(vxh, sizeof(double), 1, NULL, 0);
    F(vyh, sizeof(double), 1, NULL, 0);
    F(rhoh, sizeof(double), 1, NULL, 0);
    F(xsx, sizeof(double), 1, NULL, 0);
    F(xsy, sizeof(double), 1, NULL, 0);
    F(pr2, sizeof(double), 0, NULL, 0);
    F(wall_nx, sizeof(double), 1, "wall_nx", 0);
    F(wall_ny, sizeof(double), 1, "wall_ny", 0);
    F(wall_d, sizeof(double), 1, "wall_d", 0);
    F(sxx, sizeof(double), 1, "sxx", 0);
    F(syy, sizeof(double), 1, "syy", 0);
    F(szz, sizeof(double), 1, "szz", 0);
    F(sxy, sizeof(double), 1, "sxy", 0);
    F(sxxh, sizeof(double), 1, NULL, 0);
    F(syyh, sizeof(double), 1, NULL, 0);
    F(szzh, sizeof(double), 1, NULL, 0);
    F(sxyh, sizeof(double), 1, NULL, 0);
    F(dsxx, sizeof(double), 1, NULL, 0);
    F(dsyy, sizeof(double), 1, NULL, 0);
    F(dszz, sizeof(double), 1, NULL, 0);
    F(dsxy, sizeof(double), 1, NULL, 0);
    F(exx, sizeof(double), 1, "exx", 0);
    F(eyy, sizeof(double), 1, "eyy", 0);
    F(exy, sizeof(double), 1, "exy", 0);
    F(dexx, sizeof(double), 1, NULL, 0);
    F(deyy, sizeof(double), 1, NULL, 0);
    F(dexy, sizeof(double), 1, NULL, 0);
    F(wxy, sizeof(double), 0, NULL, 0);
    F(gamma_max, sizeof(double), 1, "gamma_max", 0);
    F(body, sizeof(int), 1, "body", 1);
    F(rho_rates, sizeof(double), 1, NULL, 0);
    F(afx, sizeof(double), 1, NULL, 0);
    F(afy, sizeof(double), 1, NULL, 0);
    F(kax, sizeof(double), 1, NULL, 0);
    F(kay, sizeof(double), 1, NULL, 0);
#undef F
    return k;
}
#define FIELD_MAX SIM_FIELD_MAX

int sim_field_at(struct sim *s, int k, struct sim_field *out)
{
    struct sim_field f[FIELD_MAX];
    int nf = field_table(s, f);
    if (k < 0 || k >= nf) return 0;
    *out = f[k];
    return 1;
}

/* Which optional fields this scene needs. */
static int field_wanted(const struct sim *s, void **ptr)
{
    if (ptr == (void **)&s->drho || ptr == (void **)&s->rhoh)
        return s->par.density_mode == SPH_DENSITY_CONTINUITY;
    if (ptr == (void **)&s->xsx || ptr == (void **)&s->xsy) return s->par.xsph_eps > 0.0;
    if (ptr == (void **)&s->wall_nx || ptr == (void **)&s->wall_ny || ptr == (void **)&s->wall_d)
        return s->with_wall_normals;
    if (ptr == (void **)&s->body) return s->par.n_bodies > 0;
    if (ptr == (void **)&s->rho_rates) return s->par.seepage;
    if (ptr == (void **)&s->afx || ptr == (void **)&s->afy || ptr == (void **)&s->kax || ptr == (void **)&s->kay)
        return s->par.seepage && s->par.soil_substeps > 1;
    void **soil[] = { (void **)&s->sxx, (void **)&s->syy, (void **)&s->szz, (void **)&s->sxy,
                      (void **)&s->sxxh, (void **)&s->syyh, (void **)&s->szzh, (void **)&s->sxyh,
                      (void **)&s->dsxx, (void **)&s->dsyy, (void **)&s->dszz, (void **)&s->dsxy,
                      (void **)&s->exx, (void **)&s->eyy, (void **)&s->exy, (void **)&s->dexx,
                      (void **)&s->deyy, (void **)&s->dexy, (void **)&s->wxy, (void **)&s->gamma_max };
    for (size_t k = 0; k < sizeof soil / sizeof soil[0]; k++)
        if (ptr == soil[k]) return s->par.soil;
    return 1;
}

void sph_destroy(struct sim *s)
{
    if (!s) return;
    if (s->out) output_hdf5_abort(s);
    struct sim_field f[FIELD_MAX];
    int nf = field_table(s, f);
    for (int k = 0; k < nf; k++) free(*f[k].ptr);
    coupling_seepage_free(s);
    free(s->probe_xy);
    free(s->probe_acc);
    free(s->gauge_xyy);
    free(s->ghost_src);
    free(s->ghost_flip);
    rigid_body_free(s);
    emitter_free(s);
    neighbour_cells_free(&s->grid);
    free(s->pd);
    free(s->spd);
    free(s->spx);
    free(s->spy);
    free(s->spsel);
    free(s);
}

int sim_reserve(struct sim *s, long need)
{
    if (need <= s->cap) return 0;
    long cap = need + need / 4 + 64;
    struct sim_field f[FIELD_MAX];
    int nf = field_table(s, f);
    for (int k = 0; k < nf; k++) {
        if (!field_wanted(s, f[k].ptr)) continue;
        void *q = realloc(*f[k].ptr, (size_t)cap * f[k].size);
        if (!q) return sim_error(s, SPH_ENOMEM, "sim_reserve: out of memory for %ld particles", cap);
        memset((char *)q + (size_t)s->cap * f[k].size, 0, (size_t)(cap - s->cap) * f[k].size);
        *f[k].ptr = q;
    }
    s->cap = cap;
    return 0;
}

void sim_clear_slot(struct sim *s, long i)
{
    struct sim_field f[FIELD_MAX];
    int nf = field_table(s, f);
    for (int k = 0; k < nf; k++)
        if (*f[k].ptr) memset((char *)*f[k].ptr + (size_t)i * f[k].size, 0, f[k].size);
}

void sim_move_slot(struct sim *s, long dst, long src)
{
    struct sim_field f[FIELD_MAX];
    int nf = field_table(s, f);
    for (int k = 0; k < nf; k++)
        if (*f[k].ptr)
            memcpy((char *)*f[k].ptr + (size_t)dst * f[k].size, (char *)*f[k].ptr + (size_t)src * f[k].size, f[k].size);
}

int sim_permute(struct sim *s, const long *order)
{
    struct sim_field f[FIELD_MAX];
    int nf = field_table(s, f);
    for (int k = 0; k < nf; k++) {
        if (!*f[k].ptr || !f[k].carried) continue;
        char *src = *f[k].ptr;
        char *dst = malloc((size_t)s->cap * f[k].size);
        if (!dst) return sim_error(s, SPH_ENOMEM, "sim_permute: out of memory");
        size_t sz = f[k].size;
        if (sz == sizeof(double)) {
            const double *a = (const double *)src;
            double *b = (double *)dst;
            for (long i = 0; i < s->n; i++) b[i] = a[order[i]];
        } else {
            const int *a = (const int *)src;
            int *b = (int *)dst;
            for (long i = 0; i < s->n; i++) b[i] = a[order[i]];
        }
        free(src);
        *f[k].ptr = dst;
    }
    return 0;
}

static int check_params(struct sim *s, const struct sph_params *p)
{
    const char *fn = "sph_configure";
    if (p->dim != 2) return sim_error(s, SPH_EINVAL, "%s: dim = %d; only 2 is implemented", fn, p->dim);
    if (!(p->dx > 0)) return sim_error(s, SPH_EINVAL, "%s: dx = %g must be > 0", fn, p->dx);
    if (!(p->h > 0)) return sim_error(s, SPH_EINVAL, "%s: h = %g must be > 0", fn, p->h);
    if (!(p->rho0 > 0)) return sim_error(s, SPH_EINVAL, "%s: rho0 = %g must be > 0", fn, p->rho0);
    if (!(p->c0 > 0)) return sim_error(s, SPH_EINVAL, "%s: c0 = %g must be > 0", fn, p->c0);
    if (!(p->gamma >= 1)) return sim_error(s, SPH_EINVAL, "%s: gamma = %g must be >= 1", fn, p->gamma);
    if (!(p->nu >= 0)) return sim_error(s, SPH_EINVAL, "%s: nu = %g must be >= 0", fn, p->nu);
    if (!(p->av_alpha >= 0 && p->av_beta >= 0))
        return sim_error(s, SPH_EINVAL, "%s: artificial viscosity alpha = %g, beta = %g must be >= 0",
                         fn, p->av_alpha, p->av_beta);
    if (!(p->xsph_eps >= 0 && p->xsph_eps <= 1))
        return sim_error(s, SPH_EINVAL, "%s: xsph_eps = %g must lie in [0, 1]", fn, p->xsph_eps);
    if (p->density_mode != SPH_DENSITY_CONTINUITY && p->density_mode != SPH_DENSITY_SUMMATION)
        return sim_error(s, SPH_EINVAL, "%s: density_mode = %d unknown", fn, p->density_mode);
    if (!(p->cfl > 0 && p->cfl <= 4))
        return sim_error(s, SPH_EINVAL, "%s: cfl = %g must lie in (0, 4]", fn, p->cfl);
    if (!(p->dt_fixed >= 0)) return sim_error(s, SPH_EINVAL, "%s: dt_fixed = %g must be >= 0", fn, p->dt_fixed);
    if (!(p->wall_beta_max >= 1))
        return sim_error(s, SPH_EINVAL, "%s: wall_beta_max = %g must be >= 1", fn, p->wall_beta_max);
    if (!(p->max_energy_gain >= 0) || !isfinite(p->max_energy_gain))
        return sim_error(s, SPH_EINVAL, "%s: max_energy_gain = %g must be finite and >= 0", fn, p->max_energy_gain);
    if (p->max_energy_gain > 0 && (p->n_emitters > 0 || p->n_outflows > 0 || p->n_bodies > 0))
        return sim_error(s, SPH_EINVAL, "%s: max_energy_gain needs a closed scene (no emitters, outflows or bodies)", fn);
    if (!(p->max_density_error > 0))
        return sim_error(s, SPH_EINVAL, "%s: max_density_error = %g must be > 0", fn, p->max_density_error);
    if (p->n_emitters < 0 || p->n_emitters > 16 || p->n_outflows < 0 || p->n_outflows > 16)
        return sim_error(s, SPH_EINVAL, "%s: n_emitters = %d and n_outflows = %d must lie in 0..16", fn,
                         p->n_emitters, p->n_outflows);
    if (p->n_bodies < 0 || p->n_bodies > 64)
        return sim_error(s, SPH_EINVAL, "%s: n_bodies = %d must lie in 0..64", fn, p->n_bodies);
    if (p->reorder_every < 1)
        return sim_error(s, SPH_EINVAL, "%s: reorder_every = %d must be >= 1", fn, p->reorder_every);
    for (int a = 0; a < p->dim; a++) {
        if (!(p->domain_hi[a] - p->domain_lo[a] > 2 * p->h))
            return sim_error(s, SPH_EINVAL, "%s: domain axis %d [%g, %g] is empty or thinner than 2h",
                             fn, a, p->domain_lo[a], p->domain_hi[a]);
        int lo = p->side_lo[a], hi = p->side_hi[a];
        if (lo < SPH_SIDE_OPEN || lo > SPH_SIDE_PERIODIC || hi < SPH_SIDE_OPEN || hi > SPH_SIDE_PERIODIC)
            return sim_error(s, SPH_EINVAL, "%s: side kind of axis %d unknown (%d, %d)", fn, a, lo, hi);
        if ((lo == SPH_SIDE_PERIODIC) != (hi == SPH_SIDE_PERIODIC))
            return sim_error(s, SPH_EINVAL, "%s: axis %d is periodic on one side only", fn, a);
    }
    return 0;
}

#define SIM_DEG (3.14159265358979323846 / 180.0) /* [rad deg-1] */

/* Soil parameters (only checked when the scene has soil). */
static int check_soil_params(struct sim *s, const struct sph_params *p)
{
    const char *fn = "sph_configure";
    if (!p->soil) return 0;
    const char *bad = soil_dp_invalid(p->soil_E, p->soil_nu, p->soil_phi * SIM_DEG, p->soil_c,
                                      p->soil_psi * SIM_DEG);
    if (bad) return sim_error(s, SPH_EINVAL, "%s: soil %s", fn, bad);
    if (!(p->soil_rho > 0)) return sim_error(s, SPH_EINVAL, "%s: soil_rho = %g must be > 0", fn, p->soil_rho);
    if (!(p->soil_av_alpha >= 0 && p->soil_av_beta >= 0))
        return sim_error(s, SPH_EINVAL, "%s: soil artificial viscosity alpha = %g, beta = %g must be >= 0", fn,
                         p->soil_av_alpha, p->soil_av_beta);
    if (!(p->soil_av_length >= 0 && isfinite(p->soil_av_length)))
        return sim_error(s, SPH_EINVAL, "%s: soil_av_length = %g must be >= 0 (0: the smoothing length)", fn,
                         p->soil_av_length);
    if (!(p->soil_as_eps >= 0 && p->soil_as_eps <= 1))
        return sim_error(s, SPH_EINVAL, "%s: soil_as_eps = %g must lie in [0, 1]", fn, p->soil_as_eps);
    if (p->soil_as_eps > 0 && !(p->soil_as_n > 0))
        return sim_error(s, SPH_EINVAL, "%s: soil_as_n = %g must be > 0", fn, p->soil_as_n);
    if (!isfinite(p->soil_shear_rate))
        return sim_error(s, SPH_EINVAL, "%s: soil_shear_rate = %g must be finite", fn, p->soil_shear_rate);
    if (p->density_mode != SPH_DENSITY_CONTINUITY)
        return sim_error(s, SPH_EINVAL, "%s: soil needs density_mode continuity (got %d)", fn, p->density_mode);
    return 0;
}

/* Coupling parameters (only checked with seepage). */
static int check_seepage_params(struct sim *s, const struct sph_params *p)
{
    const char *fn = "sph_configure";
    if (!p->seepage) return 0;
    if (!p->soil) return sim_error(s, SPH_EINVAL, "%s: seepage = 1 needs soil = 1", fn);
    if (!(p->seepage_porosity > 0 && p->seepage_porosity < 1))
        return sim_error(s, SPH_EINVAL, "%s: seepage_porosity = %g must lie in (0, 1)", fn, p->seepage_porosity);
    if (!(p->seepage_k > 0 && isfinite(p->seepage_k)))
        return sim_error(s, SPH_EINVAL, "%s: seepage_k = %g m/s must be > 0", fn, p->seepage_k);
    if (!(isfinite(p->seepage_k_startup_factor) && (p->seepage_k_startup_factor == 0.0 ||
                                                    p->seepage_k_startup_factor >= 1.0)))
        return sim_error(s, SPH_EINVAL, "%s: seepage_k_startup_factor = %g must be 0 (none) or >= 1", fn,
                         p->seepage_k_startup_factor);
    if (!(isfinite(p->seepage_k_startup_end) && p->seepage_k_startup_end >= 0.0))
        return sim_error(s, SPH_EINVAL, "%s: seepage_k_startup_end = %g s must be >= 0", fn,
                         p->seepage_k_startup_end);
    for (int a = 0; a < 3; a++)
        if (!isfinite(p->water_body_force[a]))
            return sim_error(s, SPH_EINVAL, "%s: water_body_force[%d] = %g must be finite", fn, a,
                             p->water_body_force[a]);
    if (p->soil_drive) return sim_error(s, SPH_EINVAL, "%s: the kinematic soil driver is not for seepage scenes", fn);
    return 0;
}

/* Multi-rate stepping: a coupled scene's soil substeps. */
static int check_substep_params(struct sim *s, const struct sph_params *p)
{
    const char *fn = "sph_configure";
    if (p->soil_substeps < 0 || p->soil_substeps > 16)
        return sim_error(s, SPH_EINVAL, "%s: soil_substeps = %d must lie in 0..16", fn, p->soil_substeps);
    if (p->soil_substeps > 1 && p->n_bodies > 0)
        return sim_error(s, SPH_EINVAL, "%s: soil_substeps = %d with rigid bodies is not implemented (the substeps "
                         "do not move the body's wall records)", fn, p->soil_substeps);
    if (p->soil_substeps > 1 && !p->seepage)
        return sim_error(s, SPH_EINVAL, "%s: soil_substeps = %d needs a coupled water-soil scene (seepage = 1); a "
                         "scene of one phase has one time-step limit", fn, p->soil_substeps);
    return 0;
}

int sph_configure(struct sim *s, const struct sph_params *p)
{
    if (s->n > 0) return sim_error(s, SPH_ESTATE, "sph_configure: call before sph_alloc_particles");
    int rc = check_params(s, p);
    if (!rc) rc = check_soil_params(s, p);
    if (!rc) rc = check_seepage_params(s, p);
    if (!rc) rc = check_substep_params(s, p);
    if (rc) return rc;
    s->par = *p;
    s->tait_b = p->rho0 * p->c0 * p->c0 / p->gamma; /* B = rho0 c0^2 / gamma */
    s->support = 2.0 * p->h;
    if (s->par.repulsive_r0 <= 0) s->par.repulsive_r0 = p->dx;
    if (s->par.repulsive_d <= 0) s->par.repulsive_d = 0.025 * p->c0 * p->c0; /* ~5 g H for c0 = 10 sqrt(2 g H) */
    if (p->soil) { /* angles: degrees at the API, radians in soil_dp */
        soil_dp_init(&s->soil_m, p->soil_E, p->soil_nu, p->soil_phi * SIM_DEG, p->soil_c,
                     p->soil_psi * SIM_DEG);
        s->soil_cp = sqrt((s->soil_m.K + 4.0 * s->soil_m.G / 3.0) / p->soil_rho);
    }
    rigid_body_free(s);
    emitter_free(s);
    if (p->n_bodies > 0 && !(s->bodies = calloc((size_t)p->n_bodies, sizeof *s->bodies)))
        return sim_error(s, SPH_ENOMEM, "sph_configure: out of memory for %d bodies", p->n_bodies);
    if ((rc = emitter_configure(s))) return rc;
    s->configured = 1;
    return 0;
}

int sph_alloc_particles(struct sim *s, long n, int with_wall_normals)
{
    if (!s->configured) return sim_error(s, SPH_ESTATE, "sph_alloc_particles: call sph_configure first");
    if (s->n > 0) return sim_error(s, SPH_ESTATE, "sph_alloc_particles: particles already allocated");
    if (n <= 0 || n > 1000000000L) return sim_error(s, SPH_EINVAL, "sph_alloc_particles: n = %ld must be > 0", n);
    s->with_wall_normals = with_wall_normals != 0;
    int rc = sim_reserve(s, n);
    if (rc) return rc;
    s->n = n;
    for (long i = 0; i < n; i++) s->id[i] = (int)i;
    return 0;
}

long sph_count(const struct sim *s) { return s->n; }
double sph_time(const struct sim *s) { return s->t; }
long sph_step_count(const struct sim *s) { return s->step; }

static struct sim_field *find_field(struct sim *s, const char *name, struct sim_field *f)
{
    int nf = field_table(s, f);
    for (int k = 0; k < nf; k++)
        if (f[k].name && strcmp(f[k].name, name) == 0) return &f[k];
    return NULL;
}

double *sph_field_f64(struct sim *s, const char *name)
{
    struct sim_field f[FIELD_MAX];
    struct sim_field *r = find_field(s, name, f);
    if (!r) return coupling_seepage_field(s, name);
    return !r->is_int ? (double *)*r->ptr : NULL;
}

int *sph_field_i32(struct sim *s, const char *name)
{
    struct sim_field f[FIELD_MAX];
    struct sim_field *r = find_field(s, name, f);
    return (r && r->is_int) ? (int *)*r->ptr : NULL;
}

/* A copy of n points of `width` coordinates each in place of *dst (probes, gauges). */
static int replace_points(struct sim *s, const char *fn, int n, int width, const double *src, double **dst,
                          int *count)
{
    double *p = n ? malloc((size_t)n * (size_t)width * sizeof *p) : NULL;
    if (n && !p) return sim_error(s, SPH_ENOMEM, "%s: out of memory", fn);
    if (n) memcpy(p, src, (size_t)n * (size_t)width * sizeof *p);
    free(*dst);
    *dst = p;
    *count = n;
    return 0;
}

int sph_set_probes(struct sim *s, int n, const double *xy)
{
    if (s->out) return sim_error(s, SPH_ESTATE, "sph_set_probes: set probes before sph_output_open");
    if (n < 0 || n > 10000 || (n > 0 && !xy))
        return sim_error(s, SPH_EINVAL, "sph_set_probes: n = %d probes (0..10000, with positions)", n);
    for (int k = 0; k < 2 * n; k++)
        if (!isfinite(xy[k])) return sim_error(s, SPH_EINVAL, "sph_set_probes: probe %d position is not finite", k / 2);
    free(s->probe_acc); /* new probes: averaging is off until sph_set_probe_average */
    s->probe_acc = NULL;
    return replace_points(s, "sph_set_probes", n, 2, xy, &s->probe_xy, &s->n_probe);
}

int sph_set_probe_average(struct sim *s, int on)
{
    const char *fn = "sph_set_probe_average";
    if (s->out) return sim_error(s, SPH_ESTATE, "%s: set it before sph_output_open", fn);
    if (on && s->n_probe <= 0) return sim_error(s, SPH_ESTATE, "%s: set the probes first (sph_set_probes)", fn);
    free(s->probe_acc);
    s->probe_acc = NULL;
    if (!on) return 0;
    s->probe_acc = calloc(2 * (size_t)s->n_probe * PROBE_NQ, sizeof *s->probe_acc);
    return s->probe_acc ? 0 : sim_error(s, SPH_ENOMEM, "%s: out of memory", fn);
}

int sph_probe_values(struct sim *s, int k, double *out5)
{
    if (k < 0 || k >= s->n_probe || !out5) return sim_error(s, SPH_EINVAL, "sph_probe_values: no probe %d", k);
    probes_eval(s, k, out5);
    return 0;
}

int sph_set_gauges(struct sim *s, int n, const double *xyy)
{
    const char *fn = "sph_set_gauges";
    if (s->out) return sim_error(s, SPH_ESTATE, "%s: set gauges before sph_output_open", fn);
    if (!s->configured) return sim_error(s, SPH_ESTATE, "%s: configure first (the gauges need dx)", fn);
    if (n < 0 || n > 1000 || (n > 0 && !xyy))
        return sim_error(s, SPH_EINVAL, "%s: n = %d gauges (0..1000, with lines)", fn, n);
    for (int k = 0; k < n; k++) {
        const double *g = xyy + 3 * k;
        if (!isfinite(g[0]) || !isfinite(g[1]) || !isfinite(g[2]) || !(g[2] > g[1]))
            return sim_error(s, SPH_EINVAL, "%s: gauge %d: x = %g, y from %g to %g (finite, y_hi > y_lo)", fn, k,
                             g[0], g[1], g[2]);
        if ((g[2] - g[1]) / s->par.dx > 1e6)
            return sim_error(s, SPH_EINVAL, "%s: gauge %d spans %g m, over 1e6 particle spacings", fn, k, g[2] - g[1]);
    }
    return replace_points(s, fn, n, 3, xyy, &s->gauge_xyy, &s->n_gauge);
}

int sph_gauge_level(struct sim *s, int k, double *level)
{
    if (k < 0 || k >= s->n_gauge || !level) return sim_error(s, SPH_EINVAL, "sph_gauge_level: no gauge %d", k);
    *level = gauges_level(s, k);
    return 0;
}

int sph_set_threads(int n)
{
#ifdef _OPENMP
    if (n > 0) omp_set_num_threads(n);
    return omp_get_max_threads();
#else
    (void)n;
    return 1;
#endif
}
