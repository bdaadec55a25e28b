/*
 * integrator_leapfrog.h -- the start of the time stepping (sph_prepare, api.c, calls these);
 * the stepping itself is the public sph_step / sph_advance_to (scoursph.h).
 */
#ifndef SCOURSPH_INTEGRATOR_LEAPFROG_H
#define SCOURSPH_INTEGRATOR_LEAPFROG_H

#include "sim.h"

/* 0 when every particle's data are valid for stepping (kinds, masses, densities, positions in
 * the domain), else SPH_EINVAL naming the first bad particle. */
int integrator_check_particles(struct sim *s);

/* After the modules are prepared: the search grid, the first reorder and rate evaluation, the
 * initial kick checks and the first time step (refusing a dt_fixed above the stability limit). */
int integrator_start(struct sim *s);

#endif
