/*
 * eos_tait.c -- public wrappers of the Tait equation of state (formula in eos_tait.h).
 */
#include "eos_tait.h"

double sph_eos_tait_pressure(double rho, double rho0, double c0, double gamma)
{
    return eos_tait_pressure(rho, rho0, rho0 * c0 * c0 / gamma, gamma, 0.0);
}

double sph_eos_tait_density(double p, double rho0, double c0, double gamma)
{
    return eos_tait_density(p, rho0, rho0 * c0 * c0 / gamma, gamma, 0.0);
}
