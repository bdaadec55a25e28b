/*
 * boundary_ghosts.h -- ghost particles for the domain sides: symmetric (free-slip) mirrors and
 * periodic images, rebuilt from their sources every step.
 */
#ifndef SCOURSPH_BOUNDARY_GHOSTS_H
#define SCOURSPH_BOUNDARY_GHOSTS_H

#include "sim.h"

/* Replace all ghosts by images of the particles within the kernel support of a ghost side. */
int boundary_ghosts_build(struct sim *s);

/* Copy density, pressure and velocity of each ghost from its source (with the flips). */
void boundary_ghosts_sync(struct sim *s);

/* A free-slip side is a symmetry plane, so a particle that has crossed one by more than tol
 * (dx/2: no ghost holds it back there) is the mirror image of one coming in: it is reflected,
 * position (x, y) and velocity (vx, vy).  Only past tol: a particle within tol of the side is
 * held back by the ghosts and left as it is.  Open sides stop the run instead (the drifts of
 * integrator_leapfrog.c and integrator_substeps.c). */
static inline void boundary_reflect_at_mirror_sides(const struct sph_params *p, double *x, double *y, double *vx,
                                                    double *vy, double tol)
{
    const double *lo = p->domain_lo, *hi = p->domain_hi;
    double *c[2] = {x, y}, *v[2] = {vx, vy};
    for (int a = 0; a < 2; a++) {
        if (p->side_lo[a] == SPH_SIDE_FREE_SLIP && *c[a] < lo[a] - tol) { *c[a] = 2.0 * lo[a] - *c[a]; *v[a] = -*v[a]; }
        if (p->side_hi[a] == SPH_SIDE_FREE_SLIP && *c[a] > hi[a] + tol) { *c[a] = 2.0 * hi[a] - *c[a]; *v[a] = -*v[a]; }
    }
}

/* The end of a drift of particle i to (x, y) with half-step velocity (vhx, vhy): reflected at
 * the free-slip sides, then stored.  1 when it lies more than tol outside the domain box (the
 * caller stops the run). */
static inline int boundary_store_drift(struct sim *s, long i, double x, double y, double vhx, double vhy,
                                       double tol)
{
    const double *lo = s->par.domain_lo, *hi = s->par.domain_hi;
    boundary_reflect_at_mirror_sides(&s->par, &x, &y, &vhx, &vhy, tol);
    s->vxh[i] = vhx;
    s->vyh[i] = vhy;
    s->x[i] = x;
    s->y[i] = y;
    return !(x >= lo[0] - tol && x <= hi[0] + tol && y >= lo[1] - tol && y <= hi[1] + tol);
}

#endif
