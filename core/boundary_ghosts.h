/*
 * boundary_ghosts.h -- ghost particles for the domain sides: symmetric (free-slip) mirrors and
 * periodic images, rebuilt from their sources every step.
 */
#ifndef SCOURSPH_BOUNDARY_GHOSTS_H
#define SCOURSPH_BOUNDARY_GHOSTS_H

struct sim;

/* Replace all ghosts by images of the particles within the kernel support of a ghost side. */
int boundary_ghosts_build(struct sim *s);

/* Copy density, pressure and velocity of each ghost from its source (with the flips). */
void boundary_ghosts_sync(struct sim *s);

#endif
