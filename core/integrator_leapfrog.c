/*
 * integrator_leapfrog.c -- kick-drift-kick leapfrog (velocity Verlet form): density and
 * velocity at half steps, positions at full steps, one rate evaluation per step.
 *
 *   v^{n+1/2}   = v^n + dt/2 a^n,          rho^{n+1/2} = rho^n + dt/2 (d rho/dt)^n
 *   x^{n+1}     = x^n + dt (v^{n+1/2} + dv_XSPH^n)
 *   a^{n+1}, (d rho/dt)^{n+1} evaluated at x^{n+1} with the predicted v, rho of step n+1
 *   v^{n+1}     = v^{n+1/2} + dt/2 a^{n+1}, and the same for rho.
 *
 * Time step (Monaghan 1992; Morris et al. 1997 Eq. 15), cfl a multiplier:
 *   dt = cfl min(0.25 h / c0, 0.25 sqrt(h / max|a|), 0.125 h^2 / nu, 0.25 h / c_p)
 * (the sound and viscous limits only with fluid; the elastic-wave limit only with soil,
 * c_p = sqrt((K + 4G/3) / rho_s), Bui et al. 2008).
 *
 * Soil particles (soil_sph.c) are kicked like the fluid, stress and density included
 * (stress corrected by the Drucker-Prager return after each kick), without XSPH.  With the
 * kinematic driver (params.soil_drive) their velocity is set to (shear_rate y, 0) at every
 * kick instead, so they move in simple shear and only their stress evolves.  Rigid bodies
 * (rigid_body.c) drift with their prescribed velocity after the soil, x^{n+1} = x^n + dt v_b.
 * Emitters and outflows (emitter.c) insert and remove water particles after the drift, and so
 * do the open boundaries' buffer bands (open_boundary.c), whose particles keep the band's state.
 *
 * Water-soil coupling (coupling_seepage.c, scenes with par.seepage): the seepage drag is not in
 * a; each kick adds the velocity change of its backward-Euler pair solve (v + tau a in, the
 * drag's dv out), so the step is not limited by the permeability.  The first kick also gives the
 * drag-corrected predicted velocity v^n + dt a^n + dv(dt) for the rate evaluation.
 *
 * Multi-rate stepping (params.soil_substeps = k > 1, coupled scenes; integrator_substeps.c): the
 * water and the coupling step at the water's limits, the soil's own forces and stress at k
 * substeps inside each step, so the soil's elastic-wave limit binds dt / k only.  One step is one
 * path (one_step) in either mode; integrator_substeps.c enters it with the outer half kick of the
 * soil (kick_drift), the substeps after the drift, af in the rate evaluation and the end of the
 * last substep before the second kick.
 *
 * After each second kick the state checks of step_checks.c (non-finite state, density error,
 * signal speed, energy gain) may stop the run.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sim.h"
#include "probes.h"
#include "boundary_ghosts.h"
#include "fluid_wcsph.h"
#include "soil_sph.h"
#include "emitter.h"
#include "open_boundary.h"
#include "rigid_body.h"
#include "coupling_seepage.h"
#include "pair_views.h"
#include "integrator_substeps.h"
#include "step_checks.h"
#include "integrator_leapfrog.h"

/* Evaluate rates at the current (predicted) state: ghosts, cells, density, pressure, forces. */
static int evaluate_rates(struct sim *s)
{
    int rc = boundary_ghosts_build(s);
    if (rc) return rc;
    long bad = -1;
    rc = neighbour_cells_build(&s->grid, s->x, s->y, s->n + s->n_ghost, &bad);
    if (rc == -2) return sim_error(s, SPH_ENOMEM, "evaluate_rates: out of memory for the cell list");
    if (rc) {
        long b = bad < s->n ? bad : s->ghost_src[bad - s->n];
        return sim_error(s, SPH_EUNSTABLE,
                         "evaluate_rates: particle id %d (type %d) at (%g, %g) is outside the search grid "
                         "at t = %g s, step %ld", s->id[b], s->type[b], s->x[b], s->y[b], s->t, s->step);
    }
    if ((rc = fluid_wcsph_pack(s))) return rc;
    if (s->par.density_mode == SPH_DENSITY_SUMMATION) {
        fluid_wcsph_density_summation(s);
        boundary_ghosts_sync(s);
        if ((rc = fluid_wcsph_pack(s))) return rc;
    }
    /* ghosts carry their source's density, so their pressure matches; wall images have their
     * own (mirrored) neighbourhood, so every wall record gets its pressure directly */
    /* coupling: porosity and pair lists, then the water's share of its internal force to the
     * skeleton, which sees the walls with its own mass (coupling_seepage.c) */
    const int coupled = s->par.seepage;
    if (coupled && (rc = coupling_seepage_pairs(s))) return rc;
    if (s->n_fluid > 0) { /* a dry soil scene runs no fluid loop */
        if (s->has_walls) fluid_wcsph_wall_pressure(s);
        fluid_wcsph_rates(s);
    }
    if (coupled) coupling_seepage_water(s);
    if (coupled) pair_views_walls_for_soil(s);
    if (s->par.soil && (rc = soil_sph_rates(s))) return rc;
    if (sim_multirate(s)) integrator_substeps_own_forces(s);
    if (coupled) coupling_seepage_soil(s);
    if (s->par.n_open_boundaries > 0) open_boundary_after_rates(s); /* the bands keep their own state */
    return 0;
}

int sim_restore_coupling(struct sim *s)
{
    if (!s->par.seepage) return 0;
    /* the evaluation saw these positions in this order (a reorder precedes it) and the
     * densities rho_rates; pressure and density of the step's end are put back after */
    const long n = s->n;
    double *keep = malloc(2 * (size_t)n * sizeof *keep);
    if (!keep) return sim_error(s, SPH_ENOMEM, "sim_restore_coupling: out of memory");
    memcpy(keep, s->rho, (size_t)n * sizeof *keep);
    memcpy(keep + n, s->p, (size_t)n * sizeof *keep);
    memcpy(s->rho, s->rho_rates, (size_t)n * sizeof *keep);
    int rc = boundary_ghosts_build(s);
    long bad = -1;
    if (!rc && neighbour_cells_build(&s->grid, s->x, s->y, s->n + s->n_ghost, &bad))
        rc = sim_error(s, SPH_EINVAL, "sim_restore_coupling: the checkpoint's particles do not fit the search grid");
    if (!rc) rc = fluid_wcsph_pack(s);
    if (!rc) rc = coupling_seepage_pairs(s);
    if (!rc) coupling_seepage_coefficients(s);
    memcpy(s->rho, keep, (size_t)n * sizeof *keep);
    memcpy(s->p, keep + n, (size_t)n * sizeof *keep);
    free(keep);
    return rc;
}

static double stability_limit(const struct sim *s, double amax, double *lim)
{
    const struct sph_params *p = &s->par;
    const int water = s->n_fluid > 0 || p->n_emitters > 0; /* emitters bring water later */
    lim[0] = water ? 0.25 * p->h / p->c0 : INFINITY;
    lim[1] = amax > 0.0 ? 0.25 * sqrt(p->h / amax) : INFINITY;
    lim[2] = p->nu > 0.0 && water ? 0.125 * p->h * p->h / p->nu : INFINITY;
    lim[3] = s->n_soil > 0 ? 0.25 * p->h / s->soil_cp : INFINITY; /* elastic waves, c_p */
    /* a fixed AV length: its viscosity nu = alpha c_p l / 8 (2D), limit 0.125 h^2 / nu */
    if (s->n_soil > 0 && p->soil_av_alpha > 0.0 && p->soil_av_length > 0.0)
        lim[3] = fmin(lim[3], p->h * p->h / (p->soil_av_alpha * s->soil_cp * p->soil_av_length));
    if (sim_multirate(s)) lim[3] *= p->soil_substeps; /* multi-rate: the soil's limit binds the substep */
    return p->cfl * fmin(fmin(lim[0], lim[3]), fmin(lim[1], lim[2]));
}

double sph_dt_limit(struct sim *s)
{
    double lim[4];
    return stability_limit(s, s->max_accel, lim);
}

int sph_dt_limits(struct sim *s, double *out4)
{
    if (!out4) return sim_error(s, SPH_EINVAL, "sph_dt_limits: out4 is NULL");
    if (!s->prepared) return sim_error(s, SPH_ESTATE, "sph_dt_limits: call sph_prepare first");
    double lim[4];
    stability_limit(s, s->max_accel, lim);
    /* cfl x each: a positive factor keeps the order, so the minimum is stability_limit's bitwise */
    for (int k = 0; k < 4; k++) out4[k] = s->par.cfl * lim[k];
    return 0;
}

/* Physically sort the real particles by cell, for cache locality. */
static int reorder(struct sim *s)
{
    long bad = -1;
    int rc = neighbour_cells_build(&s->grid, s->x, s->y, s->n, &bad);
    if (rc == -1)
        return sim_error(s, SPH_EUNSTABLE, "reorder: particle id %d at (%g, %g) is outside the search grid",
                         s->id[bad], s->x[bad], s->y[bad]);
    if (rc) return sim_error(s, SPH_ENOMEM, "reorder: out of memory");
    return sim_permute(s, s->grid.list);
}

/* Second kick (with the drag; stress kick of the soil; driven soil), and the measures of the
 * state that step_checks.c checks: density error, speed, acceleration, non-finite state, energy.
 * half = 0 (sph_prepare): the checks of the initial state only. */
static int kick_and_check(struct sim *s, double half)
{
    const long n = s->n;
    const int cont = s->par.density_mode == SPH_DENSITY_CONTINUITY;
    /* multi-rate: the outer kick with kax; the soil's own forces, density and stress were
     * kicked in the substeps, and its vxh holds its velocity after them */
    const int mr = sim_multirate(s);
    const double *kx = mr ? s->kax : s->ax, *ky = mr ? s->kay : s->ay;
    const double inv_rho0 = 1.0 / s->par.rho0;
    const int drive = s->par.soil && s->par.soil_drive;
    double rho_err = 0.0, v2max = 0.0, a2max = 0.0, ek = 0.0, ep = 0.0, ep_lo = 0.0;
    long nonfinite = 0;
    const int energy = s->par.max_energy_gain > 0.0;
    const double *g = s->par.gravity, *lo = s->par.domain_lo;
    const double *dvx = coupling_seepage_dv(s, 0), *dvy = coupling_seepage_dv(s, 1);
    const int drag = s->par.seepage && half > 0.0, stress = half > 0.0 && s->n_soil > 0 && !mr;
#pragma omp parallel
    {
        /* the drag's dv (complete after its loops), the stress kick (the checks read it: a barrier) */
        if (drag) coupling_seepage_kick_loops(s, s->vxh, s->vyh, kx, ky, half, 0.0);
        if (stress) {
            soil_sph_kick_stress_loop(s, half, 0);
#pragma omp barrier
        }
#pragma omp for schedule(static, 64) reduction(max : rho_err, v2max, a2max) \
        reduction(+ : nonfinite, ek, ep, ep_lo)
        for (long i = 0; i < n; i++) {
            const int t = s->type[i];
            if (t != SPH_FLUID && t != SPH_SOIL) continue;
            if (half > 0.0) {
                s->vx[i] = s->vxh[i] + half * kx[i] + (dvx ? dvx[i] : 0.0);
                s->vy[i] = s->vyh[i] + half * ky[i] + (dvy ? dvy[i] : 0.0);
                if (cont && !(mr && t == SPH_SOIL)) s->rho[i] = s->rhoh[i] + half * s->drho[i];
            }
            if (t == SPH_SOIL && drive) soil_sph_drive(s, i);
            /* soil: finite state only (its density is not checked against rho0; driven
             * particles' accelerations move nothing and do not limit the step) */
            double e = t == SPH_FLUID ? fabs(s->rho[i] * inv_rho0 - 1.0) : 0.0;
            if (t == SPH_SOIL && !isfinite(s->rho[i] + s->sxx[i] + s->syy[i] + s->szz[i] + s->sxy[i])) e = NAN;
            double v2 = s->vx[i] * s->vx[i] + s->vy[i] * s->vy[i];
            double a2 = (t == SPH_SOIL && drive) ? 0.0 : s->ax[i] * s->ax[i] + s->ay[i] * s->ay[i];
            if (energy) { /* mechanical energy; E_p = -m g.r, and the same above domain_lo */
                const double m = s->mass[i];
                ek += 0.5 * m * v2;
                ep -= m * (g[0] * s->x[i] + g[1] * s->y[i]);
                ep_lo -= m * (g[0] * (s->x[i] - lo[0]) + g[1] * (s->y[i] - lo[1]));
            }
            if (!isfinite(e) || !isfinite(v2) || !isfinite(a2)) nonfinite++;
            else {
                if (e > rho_err) rho_err = e;
                if (v2 > v2max) v2max = v2;
                if (a2 > a2max) a2max = a2;
            }
        }
    }
    const struct step_measure m = { rho_err, v2max, a2max, nonfinite, ek, ep, ep_lo };
    return step_checks_after_kick(s, &m, half == 0.0 && s->step == 0);
}

/* First kick, drift (with XSPH), periodic wrap, reflection at free-slip sides, domain check,
 * prediction of v and rho. */
static int kick_drift(struct sim *s, double dt)
{
    const long n = s->n;
    const double half = 0.5 * dt;
    const int cont = s->par.density_mode == SPH_DENSITY_CONTINUITY, xsph = s->par.xsph_eps > 0.0;
    const double *lo = s->par.domain_lo, *hi = s->par.domain_hi;
    const int per_x = s->par.side_lo[0] == SPH_SIDE_PERIODIC, per_y = s->par.side_lo[1] == SPH_SIDE_PERIODIC;
    const double tol = 0.5 * s->par.dx; /* the first wall layer sits dx/2 beyond the domain */
    const int drive = s->par.soil && s->par.soil_drive;
    long first_out = -1;
    const int mr = sim_multirate(s);
    /* drag over dt/2 and dt; multi-rate too with the whole a, so that the relative velocity it
     * predicts includes the soil's own forces of the substeps (the steady state is Darcy's) */
    const double *dhx = coupling_seepage_dv(s, 0), *dhy = coupling_seepage_dv(s, 1);
    const double *dpx = coupling_seepage_dv(s, 2), *dpy = coupling_seepage_dv(s, 3);
    const int drag = s->par.seepage, stress = s->n_soil > 0 && !mr;
#pragma omp parallel
    {
        if (drag) coupling_seepage_kick_loops(s, s->vx, s->vy, s->ax, s->ay, half, dt); /* dv complete after it */
#pragma omp for schedule(static, 64) reduction(max : first_out) nowait
        for (long i = 0; i < n; i++) {
            const int t = s->type[i];
            if (t != SPH_FLUID && t != SPH_SOIL) continue;
            const int driven = t == SPH_SOIL && drive, xs = xsph && t == SPH_FLUID; /* no XSPH for soil */
            const double cx = dhx ? dhx[i] : 0.0, cy = dhy ? dhy[i] : 0.0;
            if (mr && t == SPH_SOIL) { /* multi-rate: the outer half kick; the soil moves in the substeps */
                integrator_substeps_outer_kick(s, i, half, cx, cy);
                continue;
            }
            double vhx = driven ? s->par.soil_shear_rate * s->y[i] : s->vx[i] + half * s->ax[i] + cx;
            double vhy = driven ? 0.0 : s->vy[i] + half * s->ay[i] + cy;
            double x = s->x[i] + dt * (vhx + (xs ? s->xsx[i] : 0.0));
            double y = s->y[i] + dt * (vhy + (xs ? s->xsy[i] : 0.0));
            if (per_x) { if (x >= hi[0]) x -= hi[0] - lo[0]; else if (x < lo[0]) x += hi[0] - lo[0]; }
            if (per_y) { if (y >= hi[1]) y -= hi[1] - lo[1]; else if (y < lo[1]) y += hi[1] - lo[1]; }
            if (boundary_store_drift(s, i, x, y, vhx, vhy, tol) && i > first_out) first_out = i;
            /* predicted full-step values for the rate evaluation (coupling: v + dt a + dv(dt)), from
             * the stored half-step velocity (reflected at a free-slip side) */
            s->vx[i] = s->vxh[i] + half * s->ax[i] + (dpx ? dpx[i] - cx : 0.0);
            s->vy[i] = s->vyh[i] + half * s->ay[i] + (dpy ? dpy[i] - cy : 0.0);
            if (cont) {
                s->rhoh[i] = s->rho[i] + half * s->drho[i];
                s->rho[i] = s->rhoh[i] + half * s->drho[i];
            }
            if (driven) soil_sph_drive(s, i);
        }
        if (stress) soil_sph_kick_stress_loop(s, half, 1); /* the stress only: no wait for the drift */
    }
    if (first_out >= 0) {
        long i = first_out;
        return sim_error(s, SPH_EUNSTABLE,
                         "unstable: particle id %d left the domain at (%g, %g), v = (%g, %g) at t = %g s, step %ld",
                         s->id[i], s->x[i], s->y[i], s->vx[i], s->vy[i], s->t + dt, s->step + 1);
    }
    return 0;
}

static int check_particles(struct sim *s)
{
    const char *fn = "sph_prepare";
    s->n_fluid = s->n_soil = 0;
    s->has_walls = s->has_repulsive = s->has_screens = 0;
    for (long i = 0; i < s->n; i++) {
        int t = s->type[i];
        if (t != SPH_FLUID && t != SPH_WALL && t != SPH_WALL_REPULSIVE && t != SPH_SOIL && t != SPH_SCREEN)
            return sim_error(s, SPH_EINVAL, "%s: particle %ld has unknown type %d", fn, i, t);
        if (t == SPH_SOIL && !s->par.soil)
            return sim_error(s, SPH_EINVAL, "%s: particle %ld is soil but params.soil = 0 (no stress arrays)",
                             fn, i);
        if (!(s->mass[i] > 0) || !(s->rho[i] > 0) || !isfinite(s->x[i]) || !isfinite(s->y[i]))
            return sim_error(s, SPH_EINVAL, "%s: particle %ld has mass %g, rho %g at (%g, %g)", fn, i,
                             s->mass[i], s->rho[i], s->x[i], s->y[i]);
        if (t == SPH_SOIL) s->n_soil++;
        if (t == SPH_FLUID || t == SPH_SOIL) {
            s->n_fluid += t == SPH_FLUID;
            for (int a = 0; a < 2; a++) {
                double c = a ? s->y[i] : s->x[i];
                if (c < s->par.domain_lo[a] || c > s->par.domain_hi[a])
                    return sim_error(s, SPH_EINVAL, "%s: %s particle %ld at (%g, %g) is outside the domain",
                                     fn, t == SPH_SOIL ? "soil" : "fluid", i, s->x[i], s->y[i]);
            }
        }
        if (t == SPH_WALL || t == SPH_SCREEN) s->has_walls = 1;
        if (t == SPH_SCREEN) s->has_screens = 1;
        if (t == SPH_WALL_REPULSIVE) s->has_repulsive = 1;
    }
    /* soil and water interact only through the coupling (params.seepage) */
    int both = s->n_soil > 0 && s->n_fluid > 0;
    if (both && !s->par.seepage)
        return sim_error(s, SPH_EINVAL, "%s: the scene has both soil (%ld) and water (%ld) particles but "
                         "params.seepage = 0 (set seepage, seepage_porosity, seepage_k)", fn, s->n_soil, s->n_fluid);
    if (s->par.seepage && !both)
        return sim_error(s, SPH_EINVAL, "%s: params.seepage = 1 needs both soil (%ld) and water (%ld) particles",
                         fn, s->n_soil, s->n_fluid);
    if (s->has_screens && !s->par.seepage)
        return sim_error(s, SPH_EINVAL, "%s: screen particles need params.seepage (water and soil)", fn);
    if (s->n_soil > 0 && s->has_repulsive)
        return sim_error(s, SPH_EINVAL, "%s: soil with repulsive wall particles is not implemented", fn);
    if (s->has_walls && !s->with_wall_normals)
        return sim_error(s, SPH_EINVAL, "%s: dummy wall particles need wall normals (allocate with them)", fn);
    return 0;
}

/* Search grid: the domain and every particle, padded by two kernel supports for ghosts. */
static int init_grid(struct sim *s)
{
    double lo[2] = { s->par.domain_lo[0], s->par.domain_lo[1] };
    double hi[2] = { s->par.domain_hi[0], s->par.domain_hi[1] };
    for (long i = 0; i < s->n; i++) {
        lo[0] = fmin(lo[0], s->x[i]); hi[0] = fmax(hi[0], s->x[i]);
        lo[1] = fmin(lo[1], s->y[i]); hi[1] = fmax(hi[1], s->y[i]);
    }
    double pad = 2.0 * s->support;
    for (int a = 0; a < 2; a++) { lo[a] -= pad; hi[a] += pad; }
    if (neighbour_cells_init(&s->grid, lo, hi, s->support))
        return sim_error(s, SPH_ENOMEM, "sph_prepare: out of memory for the search grid");
    return 0;
}

int integrator_check_particles(struct sim *s) { return check_particles(s); }

int integrator_start(struct sim *s)
{
    int rc = init_grid(s);
    if (!rc) rc = reorder(s);
    if (!rc) rc = evaluate_rates(s);
    if (!rc && sim_multirate(s)) integrator_substeps_start(s); /* fbar = af at the start */
    if (!rc) rc = kick_and_check(s, 0.0);
    if (rc) return rc;
    double lim[4];
    double dt = stability_limit(s, s->max_accel, lim);
    if (s->par.dt_fixed > 0.0 && s->par.dt_fixed > dt)
        return sim_error(s, SPH_EINVAL,
                         "sph_prepare: dt_fixed = %g s exceeds the stability limit %g s (cfl %g x min of "
                         "sound 0.25 h/c0 = %g, force 0.25 sqrt(h/|a|) = %g, viscous 0.125 h^2/nu = %g, "
                         "elastic 0.25 h/c_p (or the soil AV viscous limit) = %g)",
                         s->par.dt_fixed, dt, s->par.cfl, lim[0], lim[1], lim[2], lim[3]);
    s->dt = s->par.dt_fixed > 0.0 ? s->par.dt_fixed : dt;
    return 0;
}

/* One step dt, in either mode (multi-rate: integrator_substeps.c enters at the marked points):
 * first kick and drift; the soil substeps; prescribed rigid motion (rigid_body.c; never
 * with substeps, params.c); emitters and outflows (emitter.c); open boundaries
 * (open_boundary.c); the clock; a reorder every
 * reorder_every steps; the rates at the new state; second kick and the state checks;
 * time-averaged probes (probes.c); the next dt. */
static int one_step(struct sim *s, double dt)
{
    const int mr = sim_multirate(s);
    int rc = kick_drift(s, dt);
    if (!rc && mr) rc = integrator_substeps_soil(s, dt); /* multi-rate: the k substeps */
    if (rc) return rc;
    if (s->par.n_bodies > 0) rigid_body_move(s, dt);
    if ((s->par.n_emitters > 0 || s->par.n_outflows > 0) && (rc = emitter_step(s, dt))) return rc;
    if (s->par.n_open_boundaries > 0 && (rc = open_boundary_step(s, dt))) return rc;
    s->t += dt;
    s->step++;
    s->dt_prev = dt;
    if (s->step % s->par.reorder_every == 0 && (rc = reorder(s))) return rc;
    if ((rc = evaluate_rates(s))) return rc; /* multi-rate: af of the new state (integrator_substeps_own_forces) */
    if (mr) integrator_substeps_finish(s, dt); /* multi-rate: the last substep's kick, the outer kick's a */
    if ((rc = kick_and_check(s, 0.5 * dt))) return rc;
    if (s->probe_acc) probes_accumulate(s, dt); /* sph_set_probe_average on */
    s->dt = s->par.dt_fixed > 0.0 ? s->par.dt_fixed : sph_dt_limit(s);
    return 0;
}

int sph_step(struct sim *s, long nsteps)
{
    if (!s->prepared) return sim_error(s, SPH_ESTATE, "sph_step: call sph_prepare first");
    for (long k = 0; k < nsteps; k++) {
        int rc = one_step(s, s->dt);
        if (rc) return rc;
    }
    return 0;
}

int sph_advance_to(struct sim *s, double t_target, long max_steps)
{
    if (!s->prepared) return sim_error(s, SPH_ESTATE, "sph_advance_to: call sph_prepare first");
    long k = 0;
    while (s->t < t_target && (max_steps <= 0 || k < max_steps)) {
        double dt = s->dt;
        double left = t_target - s->t;
        if (left <= dt * (1.0 + 1e-9)) dt = left; /* land on the target time */
        else if (left < 2.0 * dt) dt = 0.5 * left; /* avoid a sliver of a last step */
        int rc = one_step(s, dt);
        if (rc) return rc;
        k++;
    }
    return 0;
}
