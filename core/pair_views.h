/*
 * pair_views.h -- views of the pair records (s->pd, fluid_wcsph_pack) by particle kind, for
 * coupled water-soil scenes (params.seepage): the records of one kind in record order, so that
 * a loop over the records of a neighbour row visits only the kinds it interacts with.  Built
 * after each pack (coupling_seepage_pairs calls pair_views_build); read by the water loops
 * (fluid_wcsph.c), the soil loop (soil_sph.c) and the coupling's pair search
 * (coupling_seepage.c).  Nothing here is allocated unless params.seepage.  Details in
 * pair_views.c.
 */
#ifndef SCOURSPH_PAIR_VIEWS_H
#define SCOURSPH_PAIR_VIEWS_H

struct sim;

/* The views: the records of one kind in record order; the ones of a row of records [r0, re)
 * are rec[pre[r0] .. pre[re]). */
enum {
    PAIR_VIEW_WATER,        /* SPH_FLUID (fluid_wcsph_wall_pressure) */
    PAIR_VIEW_SOIL,         /* SPH_SOIL (the coupling's pair search from water; v, nf, sf) */
    PAIR_VIEW_WALL,         /* SPH_WALL (the wall coverage B_a of the water; v) */
    PAIR_VIEW_FLUID_LOOP,   /* SPH_FLUID, SPH_WALL, SPH_WALL_REPULSIVE (fluid_wcsph_rates) */
    PAIR_VIEW_SOIL_LOOP,    /* SPH_SOIL, SPH_WALL, SPH_SCREEN (soil_sph_rates: screens are walls) */
    PAIR_NVIEW
};
struct pair_vrec { double x, y; int k, type; }; /* position and record number */
struct pair_view {
    long *pre;              /* nall + 1: records of the view before record k */
    struct pair_vrec *rec;
    double *v;              /* PAIR_VIEW_SOIL: V = m / rho; PAIR_VIEW_WALL: m / rho0 */
    double *nf;             /* PAIR_VIEW_SOIL: 1 - vs_frac rho (the soil's porosity) */
    int *sf;                /* PAIR_VIEW_SOIL: the record's slot as a source code (below) */
};

/* Source code of slot j: src << 3 | ghost << 2 | flip, with src the real slot behind it, ghost 1
 * for a ghost slot (mirror or periodic image) and flip its velocity flips (bit 0: vx negated,
 * bit 1: vy negated; 0 for a real slot).  n real slots; ghost_src, ghost_flip of struct sim. */
static inline int pair_views_source_code(long n, const long *ghost_src, const int *ghost_flip, long j)
{
    if (j < n) return (int)(j << 3);
    return (int)(ghost_src[j - n] << 3) | 4 | ghost_flip[j - n];
}
#define PAIR_SRC(sf) ((long)((sf) >> 3))
#define PAIR_FLIP(sf) ((sf) & 3)
#define PAIR_GHOST(sf) ((sf) & 4)

/* Allocate the views' state (sph_prepare, scenes with params.seepage). */
int pair_views_init(struct sim *s);
void pair_views_free(struct sim *s);

/* After fluid_wcsph_pack: the views of the records, vs_frac the solid volume per soil mass
 * (1 - n) / rho_s0 of the soil view's porosity nf. */
int pair_views_build(struct sim *s, double vs_frac);

/* A view of the last pair_views_build, NULL before the first one and without coupling. */
const struct pair_view *pair_views_get(const struct sim *s, int which);

/* Before soil_sph_rates: wall records get the soil's mass, screens turn into walls (the
 * coupling turns them back after the soil rates, coupling_seepage_soil). */
void pair_views_walls_for_soil(struct sim *s);

/* The soil loop's view takes the current positions of its records (pd), after a soil substep
 * moved them (soil_sph_substep_rates). */
void pair_views_moved(struct sim *s);

#endif
