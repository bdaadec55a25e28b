/*
 * integrator_substeps.h -- multi-rate stepping (params.soil_substeps = k > 1, coupled scenes;
 * the mode: sim_multirate): the soil's own forces and stress at k substeps inside each step of
 * the leapfrog (integrator_leapfrog.c), so the soil's elastic-wave limit binds dt / k only.  The
 * scheme (r-RESPA, impulse form) and its reference force fbar in integrator_substeps.c.
 */
#ifndef SCOURSPH_INTEGRATOR_SUBSTEPS_H
#define SCOURSPH_INTEGRATOR_SUBSTEPS_H

#include "sim.h"

/* Weight of the newest af in the soil's reference force fbar (an exponential mean over
 * ~1 / SUBSTEP_FILTER steps, integrator_substeps.c). */
#define SUBSTEP_FILTER 0.1

/* sph_prepare, after the first rate evaluation: fbar = af at the start (kax, kay = ax, ay). */
void integrator_substeps_start(struct sim *s);

/* After soil_sph_rates, before the coupling adds to them: af = the soil's own acceleration. */
void integrator_substeps_own_forces(struct sim *s);

/* The outer half kick of soil particle i at the step's start (kick_drift, for every real soil
 * particle; the soil moves in the substeps): with the coupling share a - af and the reference
 * force fbar, which takes the last step's (kax - the coupling share) filtered towards af; the
 * drag's velocity change (cx, cy) added.  kax, kay keep fbar, which the substeps apply as
 * af - fbar. */
static inline void integrator_substeps_outer_kick(struct sim *s, long i, double half, double cx, double cy)
{
    const double bx = s->kax[i] - (s->ax[i] - s->afx[i]), by = s->kay[i] - (s->ay[i] - s->afy[i]);
    const double fx = bx + SUBSTEP_FILTER * (s->afx[i] - bx), fy = by + SUBSTEP_FILTER * (s->afy[i] - by);
    s->vx[i] += half * (s->ax[i] - s->afx[i] + fx) + cx;
    s->vy[i] += half * (s->ay[i] - s->afy[i] + fy) + cy;
    s->kax[i] = fx;
    s->kay[i] = fy;
}

/* After the outer half kick and the water's drift of a step dt: the k soil substeps d = dt / k,
 * each a kick-drift-kick with af - fbar and the soil's stress and density, the soil rates
 * re-evaluated between them (soil_sph_substep_rates); the last substep ends with its drift (its
 * rates are the full evaluation at the step's end).  0 or SPH_EUNSTABLE (a soil particle left the
 * domain) or the error of the rates. */
int integrator_substeps_soil(struct sim *s, double dt);

/* After the full rate evaluation at the end of a step dt: the last substep's second half kick,
 * the acceleration of the second outer kick (kax, kay: water a; soil a - af + fbar), and the
 * soil's vxh, vyh = its velocity after the substeps, from which the outer kick starts. */
void integrator_substeps_finish(struct sim *s, double dt);

#endif
