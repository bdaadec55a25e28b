/*
 * boundary_ghosts.c -- mirror (free-slip) and periodic ghost particles.
 *
 * Symmetric wall at x = x_w (Libersky et al. 1993; the "symmetric boundary" of Bui et al.
 * 2008): a particle within 2h of the wall gets a ghost at 2 x_w - x with the normal velocity
 * reversed and the tangential velocity, density and pressure copied (normal stresses copied,
 * shear negated, for materials that carry stress).  Periodic axis of length L: particles
 * within 2h of one side get an image shifted by +-L.
 *
 * Axes are processed in turn and the second axis also images the ghosts of the first, so
 * corners are covered.  Ghost k (slot n + k) remembers its real source and which velocity
 * components are negated.
 */
#include <stdlib.h>
#include "sim.h"
#include "boundary_ghosts.h"

static int grow_ghost_index(struct sim *s, long need)
{
    static const long extra = 64;
    long have = s->cap - s->n;
    if (need <= have && s->ghost_src) return 0;
    if (sim_reserve(s, s->n + need + extra)) return SPH_ENOMEM;
    have = s->cap - s->n;
    long *gs = realloc(s->ghost_src, (size_t)have * sizeof *gs);
    if (!gs) return sim_error(s, SPH_ENOMEM, "boundary_ghosts_build: out of memory");
    s->ghost_src = gs;
    int *gf = realloc(s->ghost_flip, (size_t)have * sizeof *gf);
    if (!gf) return sim_error(s, SPH_ENOMEM, "boundary_ghosts_build: out of memory");
    s->ghost_flip = gf;
    return 0;
}

/* Append a ghost of particle k (real or ghost) with coordinate `pos` on axis a. */
static int add_ghost(struct sim *s, long k, int a, double pos, int mirror)
{
    long g = s->n_ghost;
    if (grow_ghost_index(s, g + 1)) return SPH_ENOMEM;
    long slot = s->n + g;
    long src = k < s->n ? k : s->ghost_src[k - s->n];
    int flip = k < s->n ? 0 : s->ghost_flip[k - s->n];
    if (mirror) flip ^= 1 << a;
    s->ghost_src[g] = src;
    s->ghost_flip[g] = flip;
    s->x[slot] = a == 0 ? pos : s->x[k];
    s->y[slot] = a == 1 ? pos : s->y[k];
    s->mass[slot] = s->mass[src];
    s->type[slot] = s->type[src];
    s->id[slot] = s->id[src];
    if (s->with_wall_normals) {
        s->wall_nx[slot] = s->wall_nx[k];
        s->wall_ny[slot] = s->wall_ny[k];
        s->wall_d[slot] = s->wall_d[k];
        if (mirror && a == 0) s->wall_nx[slot] = -s->wall_nx[slot];
        if (mirror && a == 1) s->wall_ny[slot] = -s->wall_ny[slot];
    }
    s->n_ghost = g + 1;
    return 0;
}

static int ghosts_for_axis(struct sim *s, int a)
{
    const double lo = s->par.domain_lo[a], hi = s->par.domain_hi[a], L = hi - lo;
    const double band = s->support;
    const int kl = s->par.side_lo[a], kh = s->par.side_hi[a];
    if (kl == SPH_SIDE_OPEN && kh == SPH_SIDE_OPEN) return 0;
    long count = s->n + s->n_ghost;
    for (long k = 0; k < count; k++) {
        double c = a == 0 ? s->x[k] : s->y[k];
        int rc = 0;
        if (kl == SPH_SIDE_PERIODIC) {
            if (c < lo + band) rc = add_ghost(s, k, a, c + L, 0);
            if (!rc && c >= hi - band) rc = add_ghost(s, k, a, c - L, 0);
        } else {
            if (kl == SPH_SIDE_FREE_SLIP && c >= lo && c < lo + band) rc = add_ghost(s, k, a, 2 * lo - c, 1);
            if (!rc && kh == SPH_SIDE_FREE_SLIP && c <= hi && c > hi - band)
                rc = add_ghost(s, k, a, 2 * hi - c, 1);
        }
        if (rc) return rc;
    }
    return 0;
}

int boundary_ghosts_build(struct sim *s)
{
    s->n_ghost = 0;
    for (int a = 0; a < s->par.dim; a++) {
        int rc = ghosts_for_axis(s, a);
        if (rc) return rc;
    }
    boundary_ghosts_sync(s);
    return 0;
}

void boundary_ghosts_sync(struct sim *s)
{
    const long n = s->n;
    const int soil = s->par.soil;
#pragma omp parallel for schedule(static)
    for (long g = 0; g < s->n_ghost; g++) {
        long src = s->ghost_src[g], slot = n + g;
        int f = s->ghost_flip[g];
        s->vx[slot] = (f & 1) ? -s->vx[src] : s->vx[src];
        s->vy[slot] = (f & 2) ? -s->vy[src] : s->vy[src];
        s->rho[slot] = s->rho[src];
        s->p[slot] = s->p[src];
        s->pr2[slot] = s->pr2[src];
        if (soil) { /* a mirror copies the normal stresses and negates the shear; periodic copies */
            s->sxx[slot] = s->sxx[src];
            s->syy[slot] = s->syy[src];
            s->szz[slot] = s->szz[src];
            s->sxy[slot] = ((f & 1) ^ (f >> 1)) ? -s->sxy[src] : s->sxy[src];
        }
    }
}
