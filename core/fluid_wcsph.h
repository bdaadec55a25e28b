/*
 * fluid_wcsph.h -- rates of weakly compressible water: density, momentum, XSPH.
 */
#ifndef SCOURSPH_FLUID_WCSPH_H
#define SCOURSPH_FLUID_WCSPH_H

struct sim;

/* Pressure and p/rho^2 from the Tait equation for every fluid particle and ghost. */
void fluid_wcsph_eos(struct sim *s);

/* Pack the pair records of all particles in cell order, with the fluid's Tait pressure. */
int fluid_wcsph_pack(struct sim *s);

/* Pressure and density of the real no-slip wall particles from the surrounding fluid. */
void fluid_wcsph_wall_pressure(struct sim *s);

/* Summation density for the real fluid particles (needs the pair records; repack after). */
void fluid_wcsph_density_summation(struct sim *s);

/* Acceleration, density rate (continuity mode) and XSPH correction of the real fluid. */
void fluid_wcsph_rates(struct sim *s);

#endif
