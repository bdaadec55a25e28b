/*
 * eos_tait.h -- Tait equation of state for weakly compressible water
 * (Monaghan 1994, J. Comput. Phys. 110:399, Eq. 3.3; Batchelor 1967):
 *
 *   p = B [ (rho / rho0)^gamma - 1 ] + p_b,     B = rho0 c0^2 / gamma
 *
 * Parameters: rho0 [kg m-3], c0 [m s-1] numerical sound speed (>= 10 x max flow speed keeps
 * density variations near 1 %), gamma [1] = 7 for water, p_b [Pa] background pressure.
 */
#ifndef SCOURSPH_EOS_TAIT_H
#define SCOURSPH_EOS_TAIT_H

#include <math.h>

static inline double eos_tait_pressure(double rho, double rho0, double b, double gamma, double p_b)
{
    double r = rho / rho0;
    double rg;
    if (gamma == 7.0) { double r2 = r * r, r4 = r2 * r2; rg = r4 * r2 * r; }
    else rg = pow(r, gamma);
    return b * (rg - 1.0) + p_b;
}

/* Inverse: the density at which the pressure is p. */
static inline double eos_tait_density(double p, double rho0, double b, double gamma, double p_b)
{
    return rho0 * pow(1.0 + (p - p_b) / b, 1.0 / gamma);
}

/* Public wrappers (used by the Python unit tests). */
double sph_eos_tait_pressure(double rho, double rho0, double c0, double gamma);
double sph_eos_tait_density(double p, double rho0, double c0, double gamma);

#endif
