/*
 * step_checks.h -- the state checks after each second kick (the blow-up detector): the maxima of
 * the step (density error, speed, acceleration), the stop criteria and the energy bookkeeping of
 * closed scenes.  The integrator measures the particles in its kick loop (struct step_measure)
 * and hands the sums here; criteria and sources in step_checks.c.
 */
#ifndef SCOURSPH_STEP_CHECKS_H
#define SCOURSPH_STEP_CHECKS_H

struct sim;

/* What the second kick measured over the real water and soil particles (integrator_leapfrog.c,
 * kick_and_check): the finite maxima, the count of particles with a non-finite state and, with
 * params.max_energy_gain > 0, the mechanical energy. */
struct step_measure {
    double rho_err;          /* max |rho / rho0 - 1| of the water [1] */
    double v2max, a2max;     /* max |v|^2 [m2 s-2], max |a|^2 [m2 s-4] (driven soil: a not counted) */
    long nonfinite;          /* particles with NaN / Inf density, stress, v or a */
    double ek;               /* E_k = sum m v^2 / 2 [J m-1] */
    double ep, ep_lo;        /* E_p = -sum m g.r, and the same with r from domain_lo [J m-1] */
};

/* Record the step's maxima in s (max_rho_err, max_speed, max_accel), then apply the stop
 * criteria in turn: a non-finite state, the density error, the signal speed, the energy gain
 * (closed scenes with params.max_energy_gain > 0).  reference: the state of sph_prepare, whose
 * energy becomes the reference of the gain instead.  0, or SPH_EUNSTABLE with a message. */
int step_checks_after_kick(struct sim *s, const struct step_measure *m, int reference);

#endif
