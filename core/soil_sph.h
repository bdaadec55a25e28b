/*
 * soil_sph.h -- SPH rates of elastic-plastic soil particles (SPH_SOIL): velocity gradient,
 * Drucker-Prager stress rate, continuity density, momentum with artificial viscosity and
 * artificial stress, and the leapfrog updates of the stress.  Equations in soil_sph.c.
 */
#ifndef SCOURSPH_SOIL_SPH_H
#define SCOURSPH_SOIL_SPH_H

struct sim;

/* Acceleration, density rate, strain rate and stress rate of every real soil particle
 * (needs the pair records of fluid_wcsph_pack and synced ghosts). */
int soil_sph_rates(struct sim *s);

/* The soil rates of a substep d of multi-rate stepping: the records of the last rate
 * evaluation (fluid_wcsph_pack, coupled scenes only) take the soil's moved state first. */
int soil_sph_substep_rates(struct sim *s, double d);

/* Stress half step of every soil particle: to = from + half dsigma/dt, then the D-P return
 * corrections (tension cracking, scaling back); with to_half first sigma^{n+1/2} from sigma^n.
 * Also the mean pressure, the accumulated strain and gamma_max.  One vectorised pass. */
void soil_sph_kick_stress(struct sim *s, double half, int to_half);
/* soil_sph_kick_stress as a worksharing loop without a closing barrier, for a caller's parallel
 * region (every thread calls it); it writes only the stress, half-step stress, strain, gamma_max
 * and p arrays and reads no velocity or position. */
void soil_sph_kick_stress_loop(struct sim *s, double half, int to_half);

/* Pressure field of the soil particles for output: p = -I1/3 [Pa] (compression positive). */
void soil_sph_pressure(struct sim *s);

/* Kinematic driver (params.soil_drive): v = (shear_rate y, 0) for soil particle i. */
void soil_sph_drive(struct sim *s, long i);

#endif
