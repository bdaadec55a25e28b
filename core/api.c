/*
 * api.c -- the life cycle of a simulation behind the public API (scoursph.h): create,
 * configure, allocate, prepare, destroy; fields by name; probes, gauges and threads; the
 * refresh of derived fields before an output frame.  It sits above every module it calls: the
 * storage (sim.c), the parameter checks (params.c), the physics, the integrator and the output.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "sim.h"
#include "params.h"
#include "output_hdf5.h"
#include "rigid_body.h"
#include "emitter.h"
#include "open_boundary.h"
#include "coupling_seepage.h"
#include "fluid_wcsph.h"
#include "soil_sph.h"
#include "pair_views.h"
#include "probes.h"
#include "gauges.h"
#include "integrator_leapfrog.h"

const char *sph_errmsg(const struct sim *s) { return s ? s->errmsg : "no simulation"; }

struct sim *sph_create(void)
{
    struct sim *s = calloc(1, sizeof *s);
    if (s) sph_params_default(&s->par);
    return s;
}

void sph_destroy(struct sim *s)
{
    if (!s) return;
    if (s->out) output_hdf5_abort(s);
    coupling_seepage_free(s);
    pair_views_free(s);
    rigid_body_free(s);
    emitter_free(s);
    open_boundary_free(s);
    sim_free_storage(s);
    free(s);
}

int sph_configure(struct sim *s, const struct sph_params *p)
{
    if (s->n > 0) return sim_error(s, SPH_ESTATE, "sph_configure: call before sph_alloc_particles");
    int rc = params_check(s, p);
    if (rc) return rc;
    s->par = *p;
    s->tait_b = p->rho0 * p->c0 * p->c0 / p->gamma; /* B = rho0 c0^2 / gamma */
    s->support = 2.0 * p->h;
    if (s->par.repulsive_r0 <= 0) s->par.repulsive_r0 = p->dx;
    if (s->par.repulsive_d <= 0) s->par.repulsive_d = 0.025 * p->c0 * p->c0; /* ~5 g H for c0 = 10 sqrt(2 g H) */
    if (p->soil) { /* angles: degrees at the API, radians in soil_dp */
        soil_dp_init(&s->soil_m, p->soil_E, p->soil_nu, p->soil_phi * SIM_DEG, p->soil_c,
                     p->soil_psi * SIM_DEG);
        s->soil_cp = sqrt((s->soil_m.K + 4.0 * s->soil_m.G / 3.0) / p->soil_rho);
    }
    rigid_body_free(s);
    emitter_free(s);
    open_boundary_free(s);
    if (p->n_bodies > 0 && !(s->bodies = calloc((size_t)p->n_bodies, sizeof *s->bodies)))
        return sim_error(s, SPH_ENOMEM, "sph_configure: out of memory for %d bodies", p->n_bodies);
    if ((rc = emitter_configure(s))) return rc;
    if ((rc = open_boundary_configure(s))) return rc;
    s->configured = 1;
    return 0;
}

int sph_alloc_particles(struct sim *s, long n, int with_wall_normals)
{
    if (!s->configured) return sim_error(s, SPH_ESTATE, "sph_alloc_particles: call sph_configure first");
    if (s->n > 0) return sim_error(s, SPH_ESTATE, "sph_alloc_particles: particles already allocated");
    if (n <= 0 || n > 1000000000L) return sim_error(s, SPH_EINVAL, "sph_alloc_particles: n = %ld must be > 0", n);
    s->with_wall_normals = with_wall_normals != 0;
    int rc = sim_reserve(s, n);
    if (rc) return rc;
    s->n = n;
    for (long i = 0; i < n; i++) s->id[i] = (int)i;
    return 0;
}

long sph_count(const struct sim *s) { return s->n; }
double sph_time(const struct sim *s) { return s->t; }
long sph_step_count(const struct sim *s) { return s->step; }

double *sph_field_f64(struct sim *s, const char *name)
{
    struct sim_field f[SIM_FIELD_MAX];
    struct sim_field *r = sim_find_field(s, name, f);
    if (!r) return coupling_seepage_field(s, name);
    return !r->is_int ? (double *)*r->ptr : NULL;
}

int *sph_field_i32(struct sim *s, const char *name)
{
    struct sim_field f[SIM_FIELD_MAX];
    struct sim_field *r = sim_find_field(s, name, f);
    return (r && r->is_int) ? (int *)*r->ptr : NULL;
}

/* A copy of n points of `width` coordinates each in place of *dst (probes, gauges). */
static int replace_points(struct sim *s, const char *fn, int n, int width, const double *src, double **dst,
                          int *count)
{
    double *p = n ? malloc((size_t)n * (size_t)width * sizeof *p) : NULL;
    if (n && !p) return sim_error(s, SPH_ENOMEM, "%s: out of memory", fn);
    if (n) memcpy(p, src, (size_t)n * (size_t)width * sizeof *p);
    free(*dst);
    *dst = p;
    *count = n;
    return 0;
}

int sph_set_probes(struct sim *s, int n, const double *xy)
{
    if (s->out) return sim_error(s, SPH_ESTATE, "sph_set_probes: set probes before sph_output_open");
    if (n < 0 || n > 10000 || (n > 0 && !xy))
        return sim_error(s, SPH_EINVAL, "sph_set_probes: n = %d probes (0..10000, with positions)", n);
    for (int k = 0; k < 2 * n; k++)
        if (!isfinite(xy[k])) return sim_error(s, SPH_EINVAL, "sph_set_probes: probe %d position is not finite", k / 2);
    free(s->probe_acc); /* new probes: averaging is off until sph_set_probe_average */
    s->probe_acc = NULL;
    return replace_points(s, "sph_set_probes", n, 2, xy, &s->probe_xy, &s->n_probe);
}

int sph_set_probe_average(struct sim *s, int on)
{
    const char *fn = "sph_set_probe_average";
    if (s->out) return sim_error(s, SPH_ESTATE, "%s: set it before sph_output_open", fn);
    if (on && s->n_probe <= 0) return sim_error(s, SPH_ESTATE, "%s: set the probes first (sph_set_probes)", fn);
    free(s->probe_acc);
    s->probe_acc = NULL;
    if (!on) return 0;
    s->probe_acc = calloc(2 * (size_t)s->n_probe * PROBE_NQ, sizeof *s->probe_acc);
    return s->probe_acc ? 0 : sim_error(s, SPH_ENOMEM, "%s: out of memory", fn);
}

int sph_probe_values(struct sim *s, int k, double *out5)
{
    if (k < 0 || k >= s->n_probe || !out5) return sim_error(s, SPH_EINVAL, "sph_probe_values: no probe %d", k);
    probes_eval(s, k, out5);
    return 0;
}

int sph_set_gauges(struct sim *s, int n, const double *xyy)
{
    const char *fn = "sph_set_gauges";
    if (s->out) return sim_error(s, SPH_ESTATE, "%s: set gauges before sph_output_open", fn);
    if (!s->configured) return sim_error(s, SPH_ESTATE, "%s: configure first (the gauges need dx)", fn);
    if (n < 0 || n > 1000 || (n > 0 && !xyy))
        return sim_error(s, SPH_EINVAL, "%s: n = %d gauges (0..1000, with lines)", fn, n);
    for (int k = 0; k < n; k++) {
        const double *g = xyy + 3 * k;
        if (!isfinite(g[0]) || !isfinite(g[1]) || !isfinite(g[2]) || !(g[2] > g[1]))
            return sim_error(s, SPH_EINVAL, "%s: gauge %d: x = %g, y from %g to %g (finite, y_hi > y_lo)", fn, k,
                             g[0], g[1], g[2]);
        if ((g[2] - g[1]) / s->par.dx > 1e6)
            return sim_error(s, SPH_EINVAL, "%s: gauge %d spans %g m, over 1e6 particle spacings", fn, k, g[2] - g[1]);
    }
    return replace_points(s, fn, n, 3, xyy, &s->gauge_xyy, &s->n_gauge);
}

int sph_gauge_level(struct sim *s, int k, double *level)
{
    if (k < 0 || k >= s->n_gauge || !level) return sim_error(s, SPH_EINVAL, "sph_gauge_level: no gauge %d", k);
    *level = gauges_level(s, k);
    return 0;
}

int sph_set_threads(int n)
{
#ifdef _OPENMP
    if (n > 0) omp_set_num_threads(n);
    return omp_get_max_threads();
#else
    (void)n;
    return 1;
#endif
}

int sph_output_frame(struct sim *s)
{
    if (!s->out) return sim_error(s, SPH_ESTATE, "sph_output_frame: no output is open");
    fluid_wcsph_eos(s); /* pressure of the stored (not the predicted) density */
    if (s->par.soil) soil_sph_pressure(s);
    return output_hdf5_write_frame(s);
}

/* Prepare a configured scene with its particles for stepping: the modules first (bodies,
 * emitters, open boundaries, the driven soil, the coupling and its pair views), then the integrator's start. */
int sph_prepare(struct sim *s)
{
    if (!s->configured || s->n <= 0) return sim_error(s, SPH_ESTATE, "sph_prepare: configure and allocate first");
    int rc = integrator_check_particles(s);
    if (!rc && s->par.n_bodies > 0) rc = rigid_body_prepare(s);
    if (!rc && (s->par.n_emitters > 0 || s->par.n_outflows > 0)) rc = emitter_prepare(s);
    if (!rc && s->par.n_open_boundaries > 0) rc = open_boundary_prepare(s);
    if (!rc && s->par.soil && s->par.soil_drive)
        for (long i = 0; i < s->n; i++)
            if (s->type[i] == SPH_SOIL) soil_sph_drive(s, i);
    if (!rc && s->par.seepage && !s->seep) rc = coupling_seepage_init(s);
    if (!rc && s->par.seepage && !s->views) rc = pair_views_init(s);
    if (!rc) rc = integrator_start(s);
    if (rc) return rc;
    s->prepared = 1;
    return 0;
}
