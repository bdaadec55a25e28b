/*
 * sim.h -- the engine's internal state: one `struct sim` passed explicitly everywhere.
 *
 * Storage is structure-of-arrays.  Slots [0, n) hold real particles (fluid and walls),
 * slots [n, n + n_ghost) hold ghost particles (mirror / periodic images) rebuilt every
 * step from their source particle `ghost_src`.  Optional fields (wall normals, the
 * density-rate arrays of the continuity form, XSPH, all soil arrays unless par.soil, and
 * the body arrays unless par.n_bodies > 0) are NULL when a scene has no use for them.
 */
#ifndef SCOURSPH_SIM_H
#define SCOURSPH_SIM_H

#include <stddef.h>
#include "scoursph.h"
#include "neighbour_cells.h"
#include "soil_drucker_prager.h"

#define SPH_ERRMSG_LEN 512

struct sph_output; /* output_hdf5.c */
struct rigid_body; /* rigid_body.h */
struct coupling_seepage; /* coupling_seepage.c */
struct pair_views; /* pair_views.c */

/* What a pair interaction reads of a particle, packed in cell order (one cache line). */
struct pair_data {
    double x, y, vx, vy, rho;
    double pr2;      /* p / rho^2 [Pa m6 kg-2] */
    double m;        /* mass [kg] */
    int type;        /* enum sph_kind */
    int idx;         /* slot of the particle in the field arrays */
};

/* What the soil pair loop reads of a soil neighbour, packed in cell order (soil_sph.c). */
struct soil_pair_data {
    double sxx, syy, sxy;    /* sigma / rho^2 [Pa m6 kg-2] */
    double rxx, ryy, rxy;    /* artificial stress R [Pa m6 kg-2] */
    double vol;              /* m / rho [m2 in 2D] */
    int has_r;               /* R != 0 */
    int pad;
};

struct sim {
    struct sph_params par;
    int configured, prepared;

    /* derived constants (sph_configure) */
    double tait_b;           /* B = rho0 c0^2 / gamma [Pa] */
    double support;          /* kernel support radius 2h [m] */
    struct soil_dp soil_m;   /* Drucker-Prager constants of the soil (par.soil) */
    double soil_cp;          /* P-wave speed sqrt((K + 4G/3) / rho_s) [m s-1] */

    /* particles */
    long n;                  /* real particles */
    long n_ghost;            /* ghosts after the real ones */
    long cap;                /* allocated slots */
    long n_fluid, n_soil;
    int has_walls, has_repulsive, with_wall_normals;

    double *x, *y;           /* position [m] */
    double *vx, *vy;         /* velocity [m s-1] (full step; predicted during the rate pass) */
    double *rho;             /* density [kg m-3] */
    double *p;               /* pressure [Pa] */
    double *mass;            /* mass [kg] (per unit depth in 2D) */
    int *type;               /* enum sph_kind */
    int *id;                 /* persistent particle id */
    double *ax, *ay;         /* acceleration [m s-2] */
    double *drho;            /* density rate [kg m-3 s-1] (continuity mode) */
    double *vxh, *vyh;       /* half-step velocity (leapfrog) */
    double *rhoh;            /* half-step density (continuity mode) */
    double *xsx, *xsy;       /* XSPH velocity correction [m s-1] (xsph_eps > 0) */
    double *pr2;             /* p / rho^2, per particle, for the symmetric pressure term */
    double *wall_nx, *wall_ny; /* unit normal of the wall surface, into the fluid */
    double *wall_d;          /* distance of the wall particle behind the surface [m] */
    /* soil (allocated only with par.soil; soil_sph.c) */
    double *sxx, *syy, *szz, *sxy;      /* Cauchy stress [Pa], tension positive */
    double *sxxh, *syyh, *szzh, *sxyh;  /* half-step stress (leapfrog) */
    double *dsxx, *dsyy, *dszz, *dsxy;  /* stress rate [Pa s-1] */
    double *exx, *eyy, *exy;            /* accumulated strain [1] */
    double *dexx, *deyy, *dexy;         /* strain rate [s-1] */
    double *wxy;                        /* spin (dvx/dy - dvy/dx) / 2 of the last rates [s-1] */
    double *gamma_max;                  /* max shear strain sqrt((exx-eyy)^2 + (2 exy)^2) [1] */
    /* multi-rate stepping (allocated only with sim_multirate; integrator_substeps.c) */
    double *afx, *afy;       /* soil: acceleration of its own forces (soil_sph_rates) [m s-2] */
    double *kax, *kay;       /* water: a of the outer kicks; soil: the reference force fbar from the outer kick to
                              * the step's end, then a - af + fbar, the second outer kick's [m s-2] */
    /* rigid bodies (allocated only with par.n_bodies > 0; rigid_body.c) */
    struct rigid_body *bodies;          /* par.n_bodies bodies: velocity, width, displacement */
    int *body;                          /* per particle: body 1..n_bodies of a wall particle, 0 none */
    double *body_acc;                   /* per real particle i and body k: acceleration of soil i
                                         * from k's particles [m s-2], at 2 (n_bodies i + k - 1) */
    /* water-soil coupling (allocated only with par.seepage and both phases; coupling_seepage.c) */
    struct coupling_seepage *seep;
    struct pair_views *views; /* the pair records by kind (pair_views.c, par.seepage) */
    double *porosity;        /* porosity n per slot (water: seen by it; soil), or NULL [1] */
    double *rho_rates;       /* density the last rate evaluation saw (par.seepage; the drag pair
                              * state of the next kick is rebuilt from it after a checkpoint) */
    int has_screens;         /* SPH_SCREEN particles present */
    long *ghost_src;         /* source of each ghost (indexed from 0 for slot n) */
    int *ghost_flip;         /* bit 0: vx negated, bit 1: vy negated */

    /* emitters and outflows (allocated only with par.n_emitters / n_outflows > 0; emitter.c) */
    struct emitter *emitters;
    struct outflow *outflows;
    int next_id;             /* id of the next particle an emitter or open boundary inserts */
    /* open boundaries (allocated only with par.n_open_boundaries > 0; open_boundary.c) */
    struct open_boundary *open;
    struct open_boundary_work *open_work;
    int *open_flag;          /* per particle: k of the open boundary whose buffer it is, 0 none */

    struct cell_grid grid;
    struct pair_data *pd;    /* pair records in cell order (fluid_wcsph_pack) */
    double *pdx, *pdy;       /* their positions, same order (the water loop's search) */
    int *pdsel;              /* 1: a record water interacts with (fluid or wall), at the pack */
    long pd_cap;
    struct soil_pair_data *spd; /* soil records in the same order (par.soil only) */
    double *spx, *spy;          /* positions of all records, same order (the soil loop's search) */
    int *spsel;                 /* 1: a soil or wall record, which soil particles interact with */
    long spd_cap;

    /* time */
    double t, dt, dt_prev;
    long step;
    double max_rho_err, max_speed, max_accel;
    double energy0, energy_scale; /* E_k + E_p at sph_prepare, and E_k + E_p above domain_lo then */

    int n_probe;             /* probes (sph_set_probes), recorded by the output */
    double *probe_xy;        /* their positions x0 y0 x1 y1 ... [m] */
    double *probe_acc;       /* sph_set_probe_average on: per probe and quantity the sum of q dt over
                              * the steps since the last frame, then the sum of dt (2 n_probe PROBE_NQ) */
    int n_gauge;             /* water-level gauges (sph_set_gauges), recorded by the output */
    double *gauge_xyy;       /* their lines x0 ylo0 yhi0 x1 ... [m] */

    struct sph_output *out;
    char errmsg[SPH_ERRMSG_LEN];
};

/* One per-particle array of the field table (sim.c): where its pointer lives, its element
 * size, whether reordering carries it, its public name (NULL: internal) and its key (the
 * member name, unique).  Every array is registered there once, so code that must visit all
 * of them (growing, permuting, checkpoint.c) picks up new fields without change. */
struct sim_field { void **ptr; size_t size; int carried; const char *name; int is_int; const char *key; };
#define SIM_FIELD_MAX 64

/* Entry k of the field table into *out: 1, or 0 past the end.
 * Iterate: for (int k = 0; sim_field_at(s, k, &f); k++) ... */
int sim_field_at(struct sim *s, int k, struct sim_field *out);

/* Multi-rate stepping (params.soil_substeps > 1 in a coupled scene, integrator_substeps.c): the
 * mode, from the parameters; the arrays afx, afy, kax, kay exist exactly then (sim.c). */
static inline int sim_multirate(const struct sim *s)
{
    return s->par.seepage && s->par.soil_substeps > 1;
}

/* Write a message into s->errmsg and return code. */
int sim_error(struct sim *s, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Make room for at least `need` slots (real + ghosts), keeping contents. */
int sim_reserve(struct sim *s, long need);

/* Zero every allocated field of slot i (a particle about to be inserted there). */
void sim_clear_slot(struct sim *s, long i);

/* Copy every allocated field of slot src to slot dst. */
void sim_move_slot(struct sim *s, long dst, long src);

/* Permute real particles [0, n) by `order` (new slot k holds old particle order[k]). */
int sim_permute(struct sim *s, const long *order);

/* The public field called `name` in the field table (f: scratch of SIM_FIELD_MAX entries), or
 * NULL when there is none. */
struct sim_field *sim_find_field(struct sim *s, const char *name, struct sim_field *f);

/* Free every array the storage owns: the field table's, ghosts, probe and gauge points, the
 * search grid and the pair records (the modules free their own state). */
void sim_free_storage(struct sim *s);

/* After a checkpoint read of a coupled scene: rebuild the pair lists and drag coefficients of
 * the last rate evaluation (the next kick uses them) from the state that evaluation saw
 * (integrator_leapfrog.c). */
int sim_restore_coupling(struct sim *s);

#endif
