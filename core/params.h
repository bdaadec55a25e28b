#ifndef SCOURSPH_PARAMS_H
#define SCOURSPH_PARAMS_H
/* params.c: checks of the engine parameters (their defaults: sph_params_default, scoursph.h). */
#include "sim.h"

/* 0 when every parameter of p is valid for a scene, else SPH_EINVAL with a message in
 * s->errmsg naming the parameter and its value (soil, seepage and substep parameters are
 * checked only where the scene has them). */
int params_check(struct sim *s, const struct sph_params *p);

/* degrees to radians: the API takes friction and dilatancy angles in degrees [rad deg-1] */
#define SIM_DEG (3.14159265358979323846 / 180.0)

#endif
