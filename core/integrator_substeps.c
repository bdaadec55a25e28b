/*
 * integrator_substeps.c -- multi-rate stepping (params.soil_substeps = k > 1, coupled scenes):
 * the impulse form of r-RESPA (Tuckerman, Berne & Martyna 1992, J. Chem. Phys. 97:1990) inside
 * the leapfrog step of integrator_leapfrog.c (one_step), with the soil's force split as
 *   a = [a - af + fbar] + [af - fbar],
 * af its own forces (stress, artificial viscosity and stress, walls, gravity; soil_sph_rates) and
 * fbar a reference of them, constant over the step:
 *   outer half kick dt/2 with the first part (water: all its forces; soil: its coupling share
 *   + fbar), the drag solved implicitly over it; the water drifts dt (kick_drift with
 *   integrator_substeps_outer_kick);
 *   k soil substeps d = dt / k: kick-drift-kick with af - fbar and the soil's stress and density,
 *   the rates re-evaluated on the records of the last full evaluation (soil_sph_substep_rates);
 *   the last substep's rates are the full evaluation at the step's end (integrator_substeps_soil,
 *   integrator_substeps_finish);
 *   outer half kick dt/2 with the new coupling share + fbar, and the drag (kick_and_check).
 * Whatever fbar, the soil gets dt/2 (a_0 + a_1) of its coupling share and the substeps' integral
 * of af.  fbar sets what the impulses carry: with fbar = 0 (the plain impulse split) the substeps
 * swing a soil at rest under balanced forces by dt/2 |af| every step, and the D-P return turns
 * the swing into creep (a column under upward seepage settles); with fbar = af at the step's
 * start the impulses carry af's grid-scale elastic ringing, sampled at dt, which resonates once
 * dt nears half its period (the effective stress of a column at rest oscillates).  So fbar is af
 * averaged over the last ~1 / SUBSTEP_FILTER steps:
 *   fbar^{n} = b + SUBSTEP_FILTER (af^n - b),  b = fbar^{n-1} (kax - the coupling share),
 * the balance of a soil at rest, without its fast part.  The water's and the coupling's forces are
 * evaluated once per step, at the water's limits; the stability limit of the soil binds d
 * (stability_limit, integrator_leapfrog.c).  Rigid bodies are refused with substeps (params.c):
 * the substeps do not move a body's wall records.
 */
#include <string.h>
#include "sim.h"
#include "boundary_ghosts.h"
#include "soil_sph.h"
#include "integrator_substeps.h"

void integrator_substeps_start(struct sim *s)
{
    memcpy(s->kax, s->ax, (size_t)s->n * sizeof(double));
    memcpy(s->kay, s->ay, (size_t)s->n * sizeof(double));
}

void integrator_substeps_own_forces(struct sim *s)
{
#pragma omp parallel for schedule(static)
    for (long i = 0; i < s->n; i++) {
        const int soil = s->type[i] == SPH_SOIL;
        s->afx[i] = soil ? s->ax[i] : 0.0;
        s->afy[i] = soil ? s->ay[i] : 0.0;
    }
}

/* At the step's end: the second outer kick's acceleration, the water's a and the soil's
 * a - af + fbar (its coupling share and the step's reference force, kax until now); the outer
 * kick starts from the soil's velocity after the substeps.  A worksharing loop with the
 * schedule of soil_substep_kick_loops, so each i is read there and written here by the same
 * thread, in that order. */
static void split_kick_acceleration(struct sim *s)
{
#pragma omp for schedule(static, 64) nowait
    for (long i = 0; i < s->n; i++) {
        const int soil = s->type[i] == SPH_SOIL;
        s->kax[i] = soil ? s->ax[i] - s->afx[i] + s->kax[i] : s->ax[i];
        s->kay[i] = soil ? s->ay[i] - s->afy[i] + s->kay[i] : s->ay[i];
        if (soil) {
            s->vxh[i] = s->vx[i];
            s->vyh[i] = s->vy[i];
        }
    }
}

/* One soil substep of length d: half kick with af - fbar (fbar in kax), drift, prediction of v,
 * rho and stress for the rate evaluation (as kick_drift does for one step). */
static int soil_substep_drift(struct sim *s, double d)
{
    const long n = s->n;
    const double half = 0.5 * d, tol = 0.5 * s->par.dx;
    long first_out = -1;
#pragma omp parallel
    {
        /* the stress kick reads no velocity or position: no wait for the drift */
#pragma omp for schedule(static, 64) reduction(max : first_out) nowait
        for (long i = 0; i < n; i++) {
            if (s->type[i] != SPH_SOIL) continue;
            const double fx = s->afx[i] - s->kax[i], fy = s->afy[i] - s->kay[i];
            double vhx = s->vx[i] + half * fx, vhy = s->vy[i] + half * fy;
            double x = s->x[i] + d * vhx, y = s->y[i] + d * vhy;
            if (boundary_store_drift(s, i, x, y, vhx, vhy, tol) && i > first_out) first_out = i;
            s->vx[i] = s->vxh[i] + half * fx; /* the stored (reflected) half-step velocity */
            s->vy[i] = s->vyh[i] + half * fy;
            s->rhoh[i] = s->rho[i] + half * s->drho[i];
            s->rho[i] = s->rhoh[i] + half * s->drho[i];
        }
        soil_sph_kick_stress_loop(s, half, 1);
    }
    if (first_out >= 0) {
        long i = first_out;
        return sim_error(s, SPH_EUNSTABLE,
                         "unstable: soil particle id %d left the domain at (%g, %g), v = (%g, %g) at t = %g s, step %ld",
                         s->id[i], s->x[i], s->y[i], s->vx[i], s->vy[i], s->t, s->step + 1);
    }
    return 0;
}

/* The second half kick of a soil substep with the new af - fbar: velocity and density, and the
 * stress (which reads neither), as worksharing loops of the caller's region without a closing
 * barrier; its particle loop is schedule(static, 64) over [0, n), which a later loop of the
 * region with the same schedule may rely on. */
static void soil_substep_kick_loops(struct sim *s, double half)
{
#pragma omp for schedule(static, 64) nowait
    for (long i = 0; i < s->n; i++) {
        if (s->type[i] != SPH_SOIL) continue;
        s->vx[i] = s->vxh[i] + half * (s->afx[i] - s->kax[i]);
        s->vy[i] = s->vyh[i] + half * (s->afy[i] - s->kay[i]);
        s->rho[i] = s->rhoh[i] + half * s->drho[i];
    }
    soil_sph_kick_stress_loop(s, half, 0);
}

static void soil_substep_kick(struct sim *s, double half)
{
#pragma omp parallel
    soil_substep_kick_loops(s, half);
}

int integrator_substeps_soil(struct sim *s, double dt)
{
    const int k = s->par.soil_substeps;
    const double d = dt / k;
    int rc = 0;
    for (int j = 1; j <= k && !rc; j++) {
        rc = soil_substep_drift(s, d);
        if (!rc && j < k) {
            rc = soil_sph_substep_rates(s, d);
            if (!rc) integrator_substeps_own_forces(s);
            if (!rc) soil_substep_kick(s, 0.5 * d);
        }
    }
    return rc;
}

void integrator_substeps_finish(struct sim *s, double dt)
{
    const double d = dt / s->par.soil_substeps;
#pragma omp parallel
    {
        soil_substep_kick_loops(s, 0.5 * d);
        split_kick_acceleration(s);
    }
}
