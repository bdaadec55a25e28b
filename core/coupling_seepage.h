/*
 * coupling_seepage.h -- water-soil two-phase coupling (params.seepage): porosity seen by the
 * water, pore-pressure share of the skeleton, seepage drag integrated semi-implicitly in the
 * kicks, and the permeable screen (SPH_SCREEN).  Equations and the order of the calls in
 * coupling_seepage.c.  Nothing here is allocated or run unless sim->seep is set.
 */
#ifndef SCOURSPH_COUPLING_SEEPAGE_H
#define SCOURSPH_COUPLING_SEEPAGE_H

struct sim;

/* Views of the pair records (rebuilt by coupling_seepage_pairs): the records of one kind in
 * record order; the ones of a row of records [r0, re) are rec[pre[r0] .. pre[re]). */
enum {
    SEEP_VIEW_WATER,        /* SPH_FLUID (fluid_wcsph_wall_pressure) */
    SEEP_VIEW_SOIL,         /* SPH_SOIL (the coupling's pair search from water; v, nf, sf) */
    SEEP_VIEW_WALL,         /* SPH_WALL (the wall coverage B_a of the water; v) */
    SEEP_VIEW_FLUID_LOOP,   /* SPH_FLUID, SPH_WALL, SPH_WALL_REPULSIVE (fluid_wcsph_rates) */
    SEEP_VIEW_SOIL_LOOP,    /* SPH_SOIL, SPH_WALL, SPH_SCREEN (soil_sph_rates: screens are walls) */
    SEEP_NVIEW
};
struct seep_vrec { double x, y; int k, type; }; /* position and record number */
struct seep_view {
    long *pre;              /* nall + 1: records of the view before record k */
    struct seep_vrec *rec;
    double *v;              /* SEEP_VIEW_SOIL: V = m / rho; SEEP_VIEW_WALL: m / rho0 */
    double *nf;             /* SEEP_VIEW_SOIL: 1 - vs_frac rho */
    int *sf;                /* SEEP_VIEW_SOIL: the record's slot as src << 3 | ghost << 2 | flip, with
                             * src the real slot behind it, ghost 1 for a ghost slot (mirror or
                             * periodic image) and flip its velocity flips (bit 0: vx negated,
                             * bit 1: vy negated; 0 for a real slot) */
};

/* A view of the last coupling_seepage_pairs, NULL without coupling. */
const struct seep_view *coupling_seepage_view(const struct sim *s, int which);

/* Allocate the coupling state (sph_prepare, scenes with params.seepage). */
int coupling_seepage_init(struct sim *s);
void coupling_seepage_free(struct sim *s);

/* After fluid_wcsph_pack: water-soil pair lists, porosity n and soil coverage S of every water
 * record. */
int coupling_seepage_pairs(struct sim *s);

/* After fluid_wcsph_rates: the water keeps n of its internal force and weight and hands the rest
 * of the internal force to the skeleton; drag rates of the water; the water-only body force. */
void coupling_seepage_water(struct sim *s);

/* Before soil_sph_rates: wall records get the soil's mass, screens turn into walls. */
void coupling_seepage_walls_for_soil(struct sim *s);

/* After soil_sph_rates: the skeleton gathers the pore-pressure share; drag rates of the soil. */
void coupling_seepage_soil(struct sim *s);

/* After coupling_seepage_pairs, without rates: the drag coefficients and relaxation rates that
 * coupling_seepage_water and _soil set, bitwise (a checkpoint's rebuild, sim_restore_coupling). */
void coupling_seepage_coefficients(struct sim *s);

/* Implicit drag over a kick: from slot velocities (vx, vy) + tau (ax, ay), the velocity change
 * of every real water and soil slot into dvh; with tau2 > 0 also over tau2 into dvp. */
void coupling_seepage_kick(struct sim *s, const double *vx, const double *vy, const double *ax, const double *ay,
                           double tau, double tau2);

/* The soil loop's view takes the current positions of its records (pd), after a soil substep
 * moved them (soil_sph_substep_rates). */
void coupling_seepage_view_moved(struct sim *s);

/* Velocity changes of the last coupling_seepage_kick (NULL without coupling). */
const double *coupling_seepage_dv(const struct sim *s, int which);

/* Public coupling fields ("porosity"), NULL when absent. */
double *coupling_seepage_field(struct sim *s, const char *name);

#endif
