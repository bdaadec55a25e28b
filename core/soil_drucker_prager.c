/*
 * soil_drucker_prager.c -- Drucker-Prager stress update of one soil particle (equations,
 * source and units in soil_drucker_prager.h), and its public wrappers of scoursph.h, which
 * take angles in degrees.
 */
#include "soil_drucker_prager.h"

#include <stddef.h>

#include "scoursph.h"

#define SOIL_DP_PI 3.14159265358979323846

const char *soil_dp_invalid(double E, double nu, double phi, double c, double psi)
{
    if (!(E > 0.0) || !isfinite(E)) return "E must be a finite value > 0 Pa";
    if (!(nu > 0.0 && nu < 0.5)) return "nu must lie in (0, 0.5)";
    if (!(phi >= 0.0 && phi < 0.5 * SOIL_DP_PI)) return "phi must lie in [0, 90) deg";
    if (!(c >= 0.0) || !isfinite(c)) return "c must be a finite value >= 0 Pa";
    if (!(psi >= 0.0 && psi <= phi)) return "psi must lie in [0, phi]";
    return NULL;
}

/* tan(a) / sqrt(9 + 12 tan^2 a): the plane-strain D-P coefficient of angle a (BFSO 2008). */
static double soil_dp_alpha(double a)
{
    double t = tan(a);
    return t / sqrt(9.0 + 12.0 * t * t);
}

int soil_dp_init(struct soil_dp *m, double E, double nu, double phi, double c, double psi)
{
    double t;
    if (soil_dp_invalid(E, nu, phi, c, psi)) return -1;
    m->E = E;
    m->nu = nu;
    m->phi = phi;
    m->c = c;
    m->psi = psi;
    m->K = E / (3.0 * (1.0 - 2.0 * nu));
    m->G = E / (2.0 * (1.0 + nu));
    t = tan(phi);
    m->alpha_phi = soil_dp_alpha(phi);
    m->k_c = 3.0 * c / sqrt(9.0 + 12.0 * t * t);
    m->alpha_psi = soil_dp_alpha(psi);
    return 0;
}

double soil_dp_yield(const struct soil_dp *m, const double sigma[4])
{
    double s[4], i1, q;
    soil_dp_invariants(sigma, s, &i1, &q);
    return soil_dp_f(m, i1, q);
}

void soil_dp_update(const struct soil_dp *m, double sigma[4], const double strain_rate[3], double spin,
                    double dt)
{
    double rate[4];
    int k;
    soil_dp_rate(m, sigma, strain_rate, spin, rate);
    for (k = 0; k < 4; k++) sigma[k] += dt * rate[k];
    soil_dp_return(m, sigma);
}

/* ---- public wrappers (scoursph.h): angles in degrees -------------------------------- */

static int soil_dp_init_deg(struct soil_dp *m, double E, double nu, double phi_deg, double c,
                            double psi_deg)
{
    double rad = SOIL_DP_PI / 180.0;
    return soil_dp_init(m, E, nu, phi_deg * rad, c, psi_deg * rad) ? SPH_EINVAL : SPH_OK;
}

int sph_soil_dp_constants(double E, double nu, double phi_deg, double c, double psi_deg, double *out5)
{
    struct soil_dp m;
    if (!out5 || soil_dp_init_deg(&m, E, nu, phi_deg, c, psi_deg)) return SPH_EINVAL;
    out5[0] = m.K;
    out5[1] = m.G;
    out5[2] = m.alpha_phi;
    out5[3] = m.k_c;
    out5[4] = m.alpha_psi;
    return SPH_OK;
}

double sph_soil_dp_yield(double E, double nu, double phi_deg, double c, double psi_deg,
                         const double *stress4)
{
    struct soil_dp m;
    if (!stress4 || soil_dp_init_deg(&m, E, nu, phi_deg, c, psi_deg)) return NAN;
    return soil_dp_yield(&m, stress4);
}

int sph_soil_dp_rate(double E, double nu, double phi_deg, double c, double psi_deg, const double *stress4,
                     const double *strain_rate3, double spin, double *rate4, double *lambda_dot)
{
    struct soil_dp m;
    double lam;
    if (!stress4 || !strain_rate3 || !rate4) return SPH_EINVAL;
    if (soil_dp_init_deg(&m, E, nu, phi_deg, c, psi_deg)) return SPH_EINVAL;
    lam = soil_dp_rate(&m, stress4, strain_rate3, spin, rate4);
    if (lambda_dot) *lambda_dot = lam;
    return SPH_OK;
}

int sph_soil_dp_update(double E, double nu, double phi_deg, double c, double psi_deg, double *stress4,
                       const double *strain_rate3, double spin, double dt)
{
    struct soil_dp m;
    if (!stress4 || !strain_rate3 || !(dt >= 0.0) || !isfinite(dt)) return SPH_EINVAL;
    if (soil_dp_init_deg(&m, E, nu, phi_deg, c, psi_deg)) return SPH_EINVAL;
    soil_dp_update(&m, stress4, strain_rate3, spin, dt);
    return SPH_OK;
}

int sph_soil_dp_return(double E, double nu, double phi_deg, double c, double psi_deg, double *stress4,
                       int *applied)
{
    struct soil_dp m;
    int a;
    if (!stress4 || soil_dp_init_deg(&m, E, nu, phi_deg, c, psi_deg)) return SPH_EINVAL;
    a = soil_dp_return(&m, stress4);
    if (applied) *applied = a;
    return SPH_OK;
}

int sph_soil_dp_tension_crack(double E, double nu, double phi_deg, double c, double psi_deg,
                              double *stress4, int *applied)
{
    struct soil_dp m;
    int a;
    if (!stress4 || soil_dp_init_deg(&m, E, nu, phi_deg, c, psi_deg)) return SPH_EINVAL;
    a = soil_dp_tension_crack(&m, stress4);
    if (applied) *applied = a;
    return SPH_OK;
}

double sph_soil_max_shear_strain(const double *strain3)
{
    return strain3 ? soil_dp_max_shear_strain(strain3) : NAN;
}
