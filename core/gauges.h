/*
 * gauges.h -- water-level gauges: the free-surface elevation of the water on a vertical line,
 * recorded by the output every frame (output_hdf5.c, /gauges/level), so a run records the
 * levels of its reservoirs and the head difference between them.
 */
#ifndef SCOURSPH_GAUGES_H
#define SCOURSPH_GAUGES_H

struct sim;

/* Level [m] of gauge k now (gauges.c). */
double gauges_level(const struct sim *s, int k);

#endif
