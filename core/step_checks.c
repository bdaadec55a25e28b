/*
 * step_checks.c -- the blow-up detector: stop criteria on the state after each second kick
 * (integrator_leapfrog.c), so that a run that has gone wrong stops with SPH_EUNSTABLE and a
 * message instead of going on silently.
 *
 *   1. non-finite state: NaN / Inf in the density, stress (soil), velocity or acceleration of
 *      any water or soil particle;
 *   2. density error: max |rho_a / rho0 - 1| over the water > params.max_density_error (the
 *      weakly compressible model assumes a few per cent at most; the soil's density is not
 *      held to rho0);
 *   3. signal speed: max |v| > c_max = max(c0 of the water, c_p of the soil): a particle faster
 *      than the fastest signal speed of the scene breaks the weakly compressible and the explicit
 *      elastic model alike;
 *   4. energy gain (params.max_energy_gain > 0, closed scenes only, params.c): with the
 *      mechanical energy E = E_k + E_p = sum m v^2 / 2 - sum m g.r, the run stops when
 *      E - E_0 > max_energy_gain E_scale, E_0 the energy at sph_prepare and E_scale = E_k + E_p
 *      with r measured from domain_lo then (gravity and walls at rest can only take energy out
 *      of a closed scene).
 * The maxima of the step (max_rho_err, max_speed, max_accel) are recorded first, also when a
 * criterion stops the run; max_accel sets the force limit of the next step.
 */
#include <math.h>
#include "sim.h"
#include "step_checks.h"

/* Criteria 1-3. */
static int stop_criteria(struct sim *s, const struct step_measure *m)
{
    if (m->nonfinite)
        return sim_error(s, SPH_EUNSTABLE, "unstable: %ld fluid or soil particles have NaN/Inf state at t = %g s, step %ld",
                         m->nonfinite, s->t, s->step);
    if (m->rho_err > s->par.max_density_error)
        return sim_error(s, SPH_EUNSTABLE,
                         "unstable: max |rho/rho0 - 1| = %.4g exceeds max_density_error = %.4g at t = %g s, step %ld",
                         m->rho_err, s->par.max_density_error, s->t, s->step);
    const double c_max = fmax((s->n_fluid > 0 || s->par.n_emitters > 0) ? s->par.c0 : 0.0,
                              s->n_soil > 0 ? s->soil_cp : 0.0);
    if (c_max > 0.0 && s->max_speed > c_max)
        return sim_error(s, SPH_EUNSTABLE,
                         "unstable: max speed %.4g m/s exceeds the signal speed %.4g m/s (c0 or soil c_p) at t = %g s, "
                         "step %ld", s->max_speed, c_max, s->t, s->step);
    return 0;
}

/* Criterion 4 and its bookkeeping: the reference energies at sph_prepare, the gain after. */
static int energy_books(struct sim *s, const struct step_measure *m, int reference)
{
    const double e = m->ek + m->ep;
    if (reference) {
        s->energy0 = e;
        s->energy_scale = m->ek + m->ep_lo;
        return 0;
    }
    if (s->energy_scale > 0.0 && e - s->energy0 > s->par.max_energy_gain * s->energy_scale)
        return sim_error(s, SPH_EUNSTABLE,
                         "unstable: mechanical energy E_k + E_p grew by %.4g of its start (%.4g J/m above the "
                         "domain floor) in a closed scene, above max_energy_gain = %.4g, at t = %g s, step %ld",
                         (e - s->energy0) / s->energy_scale, s->energy_scale, s->par.max_energy_gain, s->t,
                         s->step);
    return 0;
}

int step_checks_after_kick(struct sim *s, const struct step_measure *m, int reference)
{
    s->max_rho_err = m->rho_err;
    s->max_speed = sqrt(m->v2max);
    s->max_accel = sqrt(m->a2max);
    int rc = stop_criteria(s, m);
    if (!rc && s->par.max_energy_gain > 0.0) rc = energy_books(s, m, reference);
    return rc;
}
