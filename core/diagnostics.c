/*
 * diagnostics.c -- scalar summary of the state (written every output step).
 * The kinetic energy (of every moving phase: water and soil) is summed serially in storage
 * order so it does not depend on threads.
 */
#include "sim.h"

int sph_diagnostics(struct sim *s, struct sph_diag *d)
{
    double ek = 0.0;
    for (long i = 0; i < s->n; i++)
        if (s->type[i] == SPH_FLUID || s->type[i] == SPH_SOIL) ek += 0.5 * s->mass[i] * (s->vx[i] * s->vx[i] + s->vy[i] * s->vy[i]);
    d->time = s->t;
    d->step = s->step;
    d->dt = s->dt_prev > 0 ? s->dt_prev : s->dt;
    d->ekin = ek;
    d->max_rho_err = s->max_rho_err;
    d->max_speed = s->max_speed;
    d->n_particles = s->n;
    d->n_fluid = s->n_fluid;
    return 0;
}
