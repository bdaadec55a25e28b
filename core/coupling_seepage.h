/*
 * coupling_seepage.h -- water-soil two-phase coupling (params.seepage): porosity seen by the
 * water, pore-pressure share of the skeleton, seepage drag integrated semi-implicitly in the
 * kicks, and the permeable screen (SPH_SCREEN).  Equations and the order of the calls in
 * coupling_seepage.c.  Nothing here is allocated or run unless sim->seep is set.
 */
#ifndef SCOURSPH_COUPLING_SEEPAGE_H
#define SCOURSPH_COUPLING_SEEPAGE_H

struct sim;

/* Allocate the coupling state (sph_prepare, scenes with params.seepage). */
int coupling_seepage_init(struct sim *s);
void coupling_seepage_free(struct sim *s);

/* After fluid_wcsph_pack: the pair views (pair_views_build), water-soil pair lists, porosity n
 * and soil coverage S of every water record. */
int coupling_seepage_pairs(struct sim *s);

/* After fluid_wcsph_rates: the water keeps n of its internal force and weight and hands the rest
 * of the internal force to the skeleton; drag rates of the water; the water-only body force. */
void coupling_seepage_water(struct sim *s);

/* After soil_sph_rates (the walls as the soil sees them, pair_views_walls_for_soil): the skeleton
 * gathers the pore-pressure share; drag rates of the soil; screens become invisible to the water
 * again. */
void coupling_seepage_soil(struct sim *s);

/* After coupling_seepage_pairs, without rates: the drag coefficients and relaxation rates that
 * coupling_seepage_water and _soil set, bitwise (a checkpoint's rebuild, sim_restore_coupling). */
void coupling_seepage_coefficients(struct sim *s);

/* Implicit drag over a kick: from slot velocities (vx, vy) + tau (ax, ay), the velocity change
 * of every real water and soil slot into dvh; with tau2 > 0 also over tau2 into dvp. */
void coupling_seepage_kick(struct sim *s, const double *vx, const double *vy, const double *ax, const double *ay,
                           double tau, double tau2);

/* coupling_seepage_kick as worksharing loops, for a caller's parallel region: called by every
 * thread of the region; dv is complete when it returns (its last loop ends in a barrier). */
void coupling_seepage_kick_loops(struct sim *s, const double *vx, const double *vy, const double *ax,
                                 const double *ay, double tau, double tau2);

/* Velocity changes of the last coupling_seepage_kick (NULL without coupling). */
const double *coupling_seepage_dv(const struct sim *s, int which);

/* Public coupling fields ("porosity"), NULL when absent. */
double *coupling_seepage_field(struct sim *s, const char *name);

#endif
