/*
 * params.c -- the engine parameters (struct sph_params, scoursph.h; one row each in
 * params_table.h): their defaults and the checks sph_configure makes before it takes them,
 * each error naming the parameter and value.
 */
#include <math.h>
#include <string.h>
#include "params.h"
#include "soil_drucker_prager.h"

void sph_params_default(struct sph_params *p)
{
    memset(p, 0, sizeof *p);
#define SPH_PARAM(type, name, n, def, unit, doc) \
    for (int k = 0; k < n; k++) ((type *)&p->name)[k] = (type)(def);
#include "params_table.h"
#undef SPH_PARAM
}

/* Every double parameter finite (NaN or infinity passes no range check below). */
static int check_finite(struct sim *s, const struct sph_params *p)
{
#define IS_DOUBLE_int 0
#define IS_DOUBLE_double 1
#define SPH_PARAM(type, name, n, def, unit, doc)                                                        \
    for (int k = 0; IS_DOUBLE_##type && k < n; k++) {                                                  \
        double v = ((const double *)(const void *)&p->name)[k];                                        \
        if (!isfinite(v))                                                                              \
            return n > 1 ? sim_error(s, SPH_EINVAL, "sph_configure: %s[%d] = %g must be finite", #name, k, v) \
                         : sim_error(s, SPH_EINVAL, "sph_configure: %s = %g must be finite", #name, v);       \
    }
#include "params_table.h"
#undef SPH_PARAM
#undef IS_DOUBLE_int
#undef IS_DOUBLE_double
    return 0;
}

static int check_params(struct sim *s, const struct sph_params *p)
{
    const char *fn = "sph_configure";
    if (p->dim != 2) return sim_error(s, SPH_EINVAL, "%s: dim = %d; only 2 is implemented", fn, p->dim);
    if (!(p->dx > 0)) return sim_error(s, SPH_EINVAL, "%s: dx = %g must be > 0", fn, p->dx);
    if (!(p->h > 0)) return sim_error(s, SPH_EINVAL, "%s: h = %g must be > 0", fn, p->h);
    if (!(p->rho0 > 0)) return sim_error(s, SPH_EINVAL, "%s: rho0 = %g must be > 0", fn, p->rho0);
    if (!(p->c0 > 0)) return sim_error(s, SPH_EINVAL, "%s: c0 = %g must be > 0", fn, p->c0);
    if (!(p->gamma >= 1)) return sim_error(s, SPH_EINVAL, "%s: gamma = %g must be >= 1", fn, p->gamma);
    if (!(p->nu >= 0)) return sim_error(s, SPH_EINVAL, "%s: nu = %g must be >= 0", fn, p->nu);
    if (!(p->av_alpha >= 0 && p->av_beta >= 0))
        return sim_error(s, SPH_EINVAL, "%s: artificial viscosity alpha = %g, beta = %g must be >= 0",
                         fn, p->av_alpha, p->av_beta);
    if (!(p->xsph_eps >= 0 && p->xsph_eps <= 1))
        return sim_error(s, SPH_EINVAL, "%s: xsph_eps = %g must lie in [0, 1]", fn, p->xsph_eps);
    if (p->density_mode != SPH_DENSITY_CONTINUITY && p->density_mode != SPH_DENSITY_SUMMATION)
        return sim_error(s, SPH_EINVAL, "%s: density_mode = %d unknown", fn, p->density_mode);
    if (!(p->cfl > 0 && p->cfl <= 4))
        return sim_error(s, SPH_EINVAL, "%s: cfl = %g must lie in (0, 4]", fn, p->cfl);
    if (!(p->dt_fixed >= 0)) return sim_error(s, SPH_EINVAL, "%s: dt_fixed = %g must be >= 0", fn, p->dt_fixed);
    if (!(p->wall_beta_max >= 1))
        return sim_error(s, SPH_EINVAL, "%s: wall_beta_max = %g must be >= 1", fn, p->wall_beta_max);
    if (!(p->max_energy_gain >= 0) || !isfinite(p->max_energy_gain))
        return sim_error(s, SPH_EINVAL, "%s: max_energy_gain = %g must be finite and >= 0", fn, p->max_energy_gain);
    if (p->max_energy_gain > 0 && (p->n_emitters > 0 || p->n_outflows > 0 || p->n_bodies > 0 || p->n_open_boundaries > 0))
        return sim_error(s, SPH_EINVAL, "%s: max_energy_gain needs a closed scene (no emitters, outflows, open "
                         "boundaries or bodies)", fn);
    if (p->n_open_boundaries < 0 || p->n_open_boundaries > 2)
        return sim_error(s, SPH_EINVAL, "%s: n_open_boundaries = %d must lie in 0..2", fn, p->n_open_boundaries);
    if (!(p->max_density_error > 0))
        return sim_error(s, SPH_EINVAL, "%s: max_density_error = %g must be > 0", fn, p->max_density_error);
    if (p->n_emitters < 0 || p->n_emitters > 16 || p->n_outflows < 0 || p->n_outflows > 16)
        return sim_error(s, SPH_EINVAL, "%s: n_emitters = %d and n_outflows = %d must lie in 0..16", fn,
                         p->n_emitters, p->n_outflows);
    if (p->n_bodies < 0 || p->n_bodies > 64)
        return sim_error(s, SPH_EINVAL, "%s: n_bodies = %d must lie in 0..64", fn, p->n_bodies);
    if (p->reorder_every < 1)
        return sim_error(s, SPH_EINVAL, "%s: reorder_every = %d must be >= 1", fn, p->reorder_every);
    for (int a = 0; a < p->dim; a++) {
        if (!(p->domain_hi[a] - p->domain_lo[a] > 2 * p->h))
            return sim_error(s, SPH_EINVAL, "%s: domain axis %d [%g, %g] is empty or thinner than 2h",
                             fn, a, p->domain_lo[a], p->domain_hi[a]);
        int lo = p->side_lo[a], hi = p->side_hi[a];
        if (lo < SPH_SIDE_OPEN || lo > SPH_SIDE_PERIODIC || hi < SPH_SIDE_OPEN || hi > SPH_SIDE_PERIODIC)
            return sim_error(s, SPH_EINVAL, "%s: side kind of axis %d unknown (%d, %d)", fn, a, lo, hi);
        if ((lo == SPH_SIDE_PERIODIC) != (hi == SPH_SIDE_PERIODIC))
            return sim_error(s, SPH_EINVAL, "%s: axis %d is periodic on one side only", fn, a);
    }
    return 0;
}

/* Soil parameters (only checked when the scene has soil). */
static int check_soil_params(struct sim *s, const struct sph_params *p)
{
    const char *fn = "sph_configure";
    if (!p->soil) return 0;
    const char *bad = soil_dp_invalid(p->soil_E, p->soil_nu, p->soil_phi * SIM_DEG, p->soil_c,
                                      p->soil_psi * SIM_DEG);
    if (bad) return sim_error(s, SPH_EINVAL, "%s: soil %s", fn, bad);
    if (!(p->soil_rho > 0)) return sim_error(s, SPH_EINVAL, "%s: soil_rho = %g must be > 0", fn, p->soil_rho);
    if (!(p->soil_av_alpha >= 0 && p->soil_av_beta >= 0))
        return sim_error(s, SPH_EINVAL, "%s: soil artificial viscosity alpha = %g, beta = %g must be >= 0", fn,
                         p->soil_av_alpha, p->soil_av_beta);
    if (!(p->soil_av_length >= 0 && isfinite(p->soil_av_length)))
        return sim_error(s, SPH_EINVAL, "%s: soil_av_length = %g must be >= 0 (0: the smoothing length)", fn,
                         p->soil_av_length);
    if (!(p->soil_as_eps >= 0 && p->soil_as_eps <= 1))
        return sim_error(s, SPH_EINVAL, "%s: soil_as_eps = %g must lie in [0, 1]", fn, p->soil_as_eps);
    if (p->soil_as_eps > 0 && !(p->soil_as_n > 0))
        return sim_error(s, SPH_EINVAL, "%s: soil_as_n = %g must be > 0", fn, p->soil_as_n);
    if (!isfinite(p->soil_shear_rate))
        return sim_error(s, SPH_EINVAL, "%s: soil_shear_rate = %g must be finite", fn, p->soil_shear_rate);
    if (p->density_mode != SPH_DENSITY_CONTINUITY)
        return sim_error(s, SPH_EINVAL, "%s: soil needs density_mode continuity (got %d)", fn, p->density_mode);
    return 0;
}

/* Coupling parameters (only checked with seepage). */
static int check_seepage_params(struct sim *s, const struct sph_params *p)
{
    const char *fn = "sph_configure";
    if (!p->seepage) return 0;
    if (!p->soil) return sim_error(s, SPH_EINVAL, "%s: seepage = 1 needs soil = 1", fn);
    if (!(p->seepage_porosity > 0 && p->seepage_porosity < 1))
        return sim_error(s, SPH_EINVAL, "%s: seepage_porosity = %g must lie in (0, 1)", fn, p->seepage_porosity);
    if (!(p->seepage_k > 0 && isfinite(p->seepage_k)))
        return sim_error(s, SPH_EINVAL, "%s: seepage_k = %g m/s must be > 0", fn, p->seepage_k);
    if (!(isfinite(p->seepage_k_startup_factor) && (p->seepage_k_startup_factor == 0.0 ||
                                                    p->seepage_k_startup_factor >= 1.0)))
        return sim_error(s, SPH_EINVAL, "%s: seepage_k_startup_factor = %g must be 0 (none) or >= 1", fn,
                         p->seepage_k_startup_factor);
    if (!(isfinite(p->seepage_k_startup_end) && p->seepage_k_startup_end >= 0.0))
        return sim_error(s, SPH_EINVAL, "%s: seepage_k_startup_end = %g s must be >= 0", fn,
                         p->seepage_k_startup_end);
    for (int a = 0; a < 3; a++)
        if (!isfinite(p->water_body_force[a]))
            return sim_error(s, SPH_EINVAL, "%s: water_body_force[%d] = %g must be finite", fn, a,
                             p->water_body_force[a]);
    if (p->soil_drive) return sim_error(s, SPH_EINVAL, "%s: the kinematic soil driver is not for seepage scenes", fn);
    return 0;
}

/* Multi-rate stepping: a coupled scene's soil substeps. */
static int check_substep_params(struct sim *s, const struct sph_params *p)
{
    const char *fn = "sph_configure";
    if (p->soil_substeps < 0 || p->soil_substeps > 16)
        return sim_error(s, SPH_EINVAL, "%s: soil_substeps = %d must lie in 0..16", fn, p->soil_substeps);
    if (p->soil_substeps > 1 && p->n_bodies > 0)
        return sim_error(s, SPH_EINVAL, "%s: soil_substeps = %d with rigid bodies is not implemented (the substeps "
                         "do not move the body's wall records)", fn, p->soil_substeps);
    if (p->soil_substeps > 1 && !p->seepage)
        return sim_error(s, SPH_EINVAL, "%s: soil_substeps = %d needs a coupled water-soil scene (seepage = 1); a "
                         "scene of one phase has one time-step limit", fn, p->soil_substeps);
    return 0;
}

int params_check(struct sim *s, const struct sph_params *p)
{
    int rc = check_finite(s, p);
    if (!rc) rc = check_params(s, p);
    if (!rc) rc = check_soil_params(s, p);
    if (!rc) rc = check_seepage_params(s, p);
    if (!rc) rc = check_substep_params(s, p);
    return rc;
}
