/*
 * open_boundary.h -- open boundaries that hold a water level: hydrostatic buffer bands at a
 * vertical boundary of the water (the scheme and its order of operations in open_boundary.c).
 */
#ifndef SCOURSPH_OPEN_BOUNDARY_H
#define SCOURSPH_OPEN_BOUNDARY_H

#include "sim.h"

#define OPEN_BOUNDARY_NAME_LEN 64
#define OPEN_BOUNDARY_LEVELS 256 /* points of a level table z(t) */

/* One boundary: its set-up and its counts (the whole struct is checkpointed; no pointers). */
struct open_boundary {
    char name[OPEN_BOUNDARY_NAME_LEN];
    double position;      /* x of the interface between the band and the domain [m] */
    double nx;            /* +1: the domain lies at x > position, the band below it; -1: mirrored */
    double thickness;     /* band thickness, columns x dx [m] */
    double bottom;        /* y of the floor under the band [m]: its lowest row sits at bottom + dx/2 */
    double mass_per_rho;  /* mass of a new particle per unit of its density, dx^2 / S [m2] */
    int columns;          /* lattice columns across the band */
    int velocity;         /* enum sph_open_velocity */
    int n_level;          /* points of the level table */
    double level_t[OPEN_BOUNDARY_LEVELS], level_z[OPEN_BOUNDARY_LEVELS]; /* z_s(t) [s], [m] */
    long inserted, removed;   /* particles the band made and took (state) */
    double mass_in, mass_out; /* their mass [kg m-1] (state) */
    int set;
};

/* Allocate the boundaries of par (sph_configure). */
int open_boundary_configure(struct sim *s);
void open_boundary_free(struct sim *s);
/* Check every boundary was set, flag the particles in the bands and fill them to their level
 * (sph_prepare, before the first rate evaluation). */
int open_boundary_prepare(struct sim *s);
/* After the drift of a step dt: fluid that entered a band becomes buffer, buffer that left it
 * into the domain becomes fluid (the band refills behind it), the band refills below its level
 * and empties above it and beyond its outer edge; then every buffer particle takes the band's
 * state (hydrostatic density at the level of t + dt, the band's velocity). */
int open_boundary_step(struct sim *s, double dt);
/* After a rate evaluation: no rate of a buffer particle (its state is the band's). */
void open_boundary_after_rates(struct sim *s);

#endif
