/*
 * sim.c -- storage of `struct sim`: the error message, the table of per-particle arrays and
 * the slots they hold (growing, clearing, moving, permuting, freeing).
 *
 * Fields are registered in one table (field_table) so that growing, permuting and looking
 * fields up by name all walk the same list.  The life cycle of a simulation (create,
 * configure, destroy) is api.c's; parameter defaults and checks are params.c's.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sim.h"

int sim_error(struct sim *s, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->errmsg, sizeof s->errmsg, fmt, ap);
    va_end(ap);
    return code;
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
    F(open_flag, sizeof(int), 1, "open_boundary", 1);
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
    if (ptr == (void **)&s->open_flag) return s->par.n_open_boundaries > 0;
    if (ptr == (void **)&s->rho_rates) return s->par.seepage;
    if (ptr == (void **)&s->afx || ptr == (void **)&s->afy || ptr == (void **)&s->kax || ptr == (void **)&s->kay)
        return sim_multirate(s);
    void **soil[] = { (void **)&s->sxx, (void **)&s->syy, (void **)&s->szz, (void **)&s->sxy,
                      (void **)&s->sxxh, (void **)&s->syyh, (void **)&s->szzh, (void **)&s->sxyh,
                      (void **)&s->dsxx, (void **)&s->dsyy, (void **)&s->dszz, (void **)&s->dsxy,
                      (void **)&s->exx, (void **)&s->eyy, (void **)&s->exy, (void **)&s->dexx,
                      (void **)&s->deyy, (void **)&s->dexy, (void **)&s->wxy, (void **)&s->gamma_max };
    for (size_t k = 0; k < sizeof soil / sizeof soil[0]; k++)
        if (ptr == soil[k]) return s->par.soil;
    return 1;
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

struct sim_field *sim_find_field(struct sim *s, const char *name, struct sim_field *f)
{
    int nf = field_table(s, f);
    for (int k = 0; k < nf; k++)
        if (f[k].name && strcmp(f[k].name, name) == 0) return &f[k];
    return NULL;
}

void sim_free_storage(struct sim *s)
{
    struct sim_field f[FIELD_MAX];
    int nf = field_table(s, f);
    for (int k = 0; k < nf; k++) free(*f[k].ptr);
    free(s->probe_xy);
    free(s->probe_acc);
    free(s->gauge_xyy);
    free(s->ghost_src);
    free(s->ghost_flip);
    neighbour_cells_free(&s->grid);
    free(s->pd);
    free(s->pdx);
    free(s->pdy);
    free(s->pdsel);
    free(s->spd);
    free(s->spx);
    free(s->spy);
    free(s->spsel);
}
