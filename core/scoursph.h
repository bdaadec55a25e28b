/*
 * scoursph.h -- the public C API of the scoursph SPH engine.
 *
 * This header is also the cffi `cdef` of the Python binding: python/scoursph/_build.py runs
 * it through the C preprocessor (which expands struct sph_params from params_table.h), so
 * what the preprocessor leaves must be plain C declarations (no inline code).  `struct sim`
 * is opaque.
 *
 * Conventions: SI units throughout; every function that can fail returns 0 or a negative
 * SPH_E* code and leaves a message naming the function and the offending value in
 * sph_errmsg(sim).  Nothing here calls exit() or abort().
 */
#ifndef SCOURSPH_H
#define SCOURSPH_H

/* status codes */
enum sph_status {
    SPH_OK = 0,
    SPH_EINVAL = -1,     /* invalid parameter or particle data */
    SPH_ENOMEM = -2,     /* allocation failed */
    SPH_EIO = -3,        /* HDF5 / file error */
    SPH_EUNSTABLE = -4,  /* the run went unstable (NaN, density runaway, particle left domain) */
    SPH_ESTATE = -5      /* call out of order (e.g. step before prepare) */
};

/* particle kinds (field `type`) */
enum sph_kind {
    SPH_FLUID = 0,           /* weakly compressible water */
    SPH_WALL = 1,            /* no-slip dummy wall particle (Morris 1997; Bui et al. 2008) */
    SPH_WALL_REPULSIVE = 2,  /* Monaghan (1994) repulsive boundary particle */
    SPH_SOIL = 3,            /* elastic-plastic Drucker-Prager soil (soil_sph.c); needs params.soil */
    SPH_SCREEN = 4           /* permeable screen (wire mesh): a no-slip dummy wall for soil that water
                              * does not see; needs params.seepage (coupling_seepage.c) */
};

/* what a domain side does (ghost-particle boundaries; particle walls are built by the caller) */
enum sph_side {
    SPH_SIDE_OPEN = 0,       /* nothing: particles beyond the side leave the domain (an error) */
    SPH_SIDE_FREE_SLIP = 1,  /* symmetric mirror ghosts, rebuilt every step */
    SPH_SIDE_PERIODIC = 2    /* periodic images; both sides of the axis must say periodic */
};

enum sph_density_mode {
    SPH_DENSITY_CONTINUITY = 0,  /* d rho/dt = sum m_j v_ij . grad W_ij */
    SPH_DENSITY_SUMMATION = 1    /* rho_i = sum_j m_j W_ij (confined flows) */
};

/* Run parameters.  Fill with sph_params_default() and change what the scene needs.  The
 * members, their defaults, units and meaning are the rows of params_table.h; every member is
 * recorded as a root attribute of the HDF5 output. */
#define SPH_PARAM_DIM_1
#define SPH_PARAM_DIM_3 [3]
#define SPH_PARAM(type, name, n, def, unit, doc) type name SPH_PARAM_DIM_##n;
struct sph_params {
#include "params_table.h"
};
#undef SPH_PARAM

/* Diagnostics of the current state. */
struct sph_diag {
    double time;          /* [s] */
    long step;            /* steps taken */
    double dt;            /* last time step [s] */
    double ekin;          /* kinetic energy of water and soil [J m-1 in 2D] */
    double max_rho_err;   /* max |rho/rho0 - 1| over fluid [1] */
    double max_speed;     /* max |v| over water and soil particles [m s-1] */
    long n_particles;     /* real particles (fluid + walls) */
    long n_fluid;         /* fluid particles */
};

void sph_params_default(struct sph_params *p);

struct sim *sph_create(void);
void sph_destroy(struct sim *s);
const char *sph_errmsg(const struct sim *s);

/* Check and store parameters (derives Tait B, kernel constants). */
int sph_configure(struct sim *s, const struct sph_params *p);

/* Allocate n particles; their fields are then filled through sph_field_f64/i32.
 * with_wall_normals != 0 allocates wall_nx, wall_ny, wall_d (needed by SPH_WALL); the soil
 * arrays (stress, strain, gamma_max) are allocated when params.soil was set in sph_configure. */
int sph_alloc_particles(struct sim *s, long n, int with_wall_normals);

/* Pointer to a per-particle field of the first n real particles (NULL if absent).
 * Valid until the next call that steps or reallocates.  Names: x y vx vy rho p mass
 * ax ay drho wall_nx wall_ny wall_d (f64); type id (i32); with params.soil also the stress
 * sxx syy szz sxy [Pa] (tension positive), accumulated strain exx eyy exy [1] and gamma_max [1];
 * with params.n_bodies > 0 also body (i32, see sph_body_set), and
 * with params.seepage (after sph_prepare) porosity [1]: n seen by each water particle,
 * 1 - rho/rho_grain at soil particles. */
double *sph_field_f64(struct sim *s, const char *name);
int *sph_field_i32(struct sim *s, const char *name);
long sph_count(const struct sim *s);

/* Validate particle data, build neighbours, evaluate the initial rates and check a fixed
 * dt against the stability limits.  Must precede stepping and output. */
int sph_prepare(struct sim *s);

/* Stability limit of the time step at the current state [s]. */
double sph_dt_limit(struct sim *s);
/* The four conditions behind sph_dt_limit, each the step it alone would allow (cfl included)
 * [s]: out4 = {sound cfl 0.25 h/c0, force cfl 0.25 sqrt(h/|a|max), viscous cfl 0.125 h^2/nu,
 * elastic cfl 0.25 h/c_p (or the soil AV viscous limit; x soil_substeps in multi-rate
 * stepping)}, INFINITY where a condition does not apply; sph_dt_limit is their minimum, bit for
 * bit.  After sph_prepare (SPH_ESTATE before it). */
int sph_dt_limits(struct sim *s, double *out4);

int sph_step(struct sim *s, long nsteps);
/* Step until time reaches t_target (the last step is shortened to land on it) or
 * max_steps were taken (max_steps <= 0: no limit). */
int sph_advance_to(struct sim *s, double t_target, long max_steps);

double sph_time(const struct sim *s);
long sph_step_count(const struct sim *s);
int sph_diagnostics(struct sim *s, struct sph_diag *out);

/* OpenMP threads used by the engine (<= 0 leaves the default). Returns the count in use. */
int sph_set_threads(int n);

/* HDF5 output into the file `path`, written on close.  While the run goes on, its header and
 * each frame are files of their own in the frames folder (path without its extension, with
 * .frames; created anew: a symbolic link at that name is removed, never followed), each written
 * whole and renamed into place, so a kill at any point keeps every finished frame readable
 * there; close combines them into `path` and removes the folder.  An XDMF sidecar (path with
 * .xdmf) lists the frames for ParaView.  config_yaml is stored
 * verbatim as the root attribute `config`; fields is a space-separated subset of
 * "vx vy rho p" and, in soil scenes, "sxx syy szz sxy gamma_max" and, in seepage scenes,
 * "porosity" (x y type id are always written), NULL or "" for all (the soil fields only in soil
 * scenes, porosity only in seepage scenes).  close stores
 * `status` ("completed", or the reason the run stopped) as a root attribute.  With rigid bodies
 * each frame also appends the contact force, mean pressure and displacement of every body to
 * the time series /bodies/<name>/{fx, fy, pressure, ux, uy}. */
int sph_output_open(struct sim *s, const char *path, const char *config_yaml, const char *fields);
/* Probes: n points xy = {x0, y0, x1, y1, ...} [m] (copied; set before sph_output_open).  Every
 * output frame appends one row per quantity to /probes/<q> (frame x probe): the water pressure p
 * [Pa], the soil stress sxx syy sxy [Pa] and the porosity seen by the water [1], each a
 * Shepard-normalised kernel interpolation over that phase's particles (NaN where none is within
 * 2h; probes.c).  sph_probe_values gives the five values of probe k now. */
int sph_set_probes(struct sim *s, int n, const double *xy);
int sph_probe_values(struct sim *s, int k, double *out5);
/* Probe time averaging (after sph_set_probes, before sph_output_open; on = 0 turns it off):
 * every step adds its values weighted by dt, and each frame then records the time mean over
 * the steps since the previous frame instead of the values at the frame time (the first frame,
 * with no step before it: the values then).  sph_probe_values still gives the values now. */
int sph_set_probe_average(struct sim *s, int on);
/* Water-level gauges: n vertical lines xyy = {x0, ylo0, yhi0, x1, ...} [m] (copied; set after
 * sph_configure, before sph_output_open).  Every output frame appends a row to /gauges/level
 * (frame x gauge): the free-surface elevation on the line from the water's colour function,
 * y_lo + integral of sum_a V_a W over [y_lo, y_hi] (gauges.c), so two gauges record the head
 * difference between a reservoir and an outflow basin.  sph_gauge_level gives gauge k now. */
int sph_set_gauges(struct sim *s, int n, const double *xyy);
int sph_gauge_level(struct sim *s, int k, double *level);
int sph_output_frame(struct sim *s);
int sph_output_close(struct sim *s, const char *status);
/* Continue the output of a run that stopped (after sph_checkpoint_read): keep the frame files
 * of its frames folder up to the current step, remove the later ones and any temporary file,
 * and append from there. */
int sph_output_resume(struct sim *s, const char *path, const char *fields);
/* Close the output as it is, keeping its frames folder (not combined, no status): a run that
 * is interrupted and will be resumed from its checkpoint. */
int sph_output_detach(struct sim *s);

/* Restart checkpoints (checkpoint.c): the full state (every allocated per-particle array,
 * step, time, dt and the other integrator state) written atomically (path + ".tmp", created
 * anew without following a symbolic link, then renamed), with a caller string meta (e.g. the config hash).  Read into a prepared
 * simulation of the same scene; meta receives the stored string (meta_cap bytes).  After a
 * successful read, stepping continues bitwise as the run that wrote the file would have. */
int sph_checkpoint_write(struct sim *s, const char *path, const char *meta);
int sph_checkpoint_read(struct sim *s, const char *path, char *meta, long meta_cap);
/* Only the meta string of a checkpoint file (0; SPH_EIO unreadable; SPH_EINVAL not a checkpoint). */
int sph_checkpoint_meta(const char *path, char *meta, long meta_cap);
/* Write keeps the checkpoint it replaces as path + ".prev".  Verify reads a checkpoint file
 * through, its structure and checksum, without a simulation: 0 sound; SPH_EIO unreadable,
 * SPH_EINVAL truncated or corrupt; `why` (why_cap bytes) receives what is wrong, e.g. "is
 * truncated (it ends inside its data)". */
int sph_checkpoint_verify(const char *path, char *why, long why_cap);

/* Rigid bodies moved at a prescribed velocity (a footing; rigid_body.c).  A body is made of
 * SPH_WALL particles whose i32 field `body` holds its number k = 1..params.n_bodies (0: not a
 * body particle); they are no-slip dummy particles for the soil and move rigidly with the
 * body's velocity.  Define every body with sph_body_set after sph_configure and before
 * sph_prepare.  Bodies act on soil only (a scene with water and a body is refused). */
struct sph_body_state {
    double fx, fy;        /* contact force of the soil on the body [N m-1 in 2D] */
    double pressure;      /* mean contact pressure fy / width [Pa], compression positive */
    double ux, uy;        /* displacement since the start [m] */
};
/* name (1..63 characters), velocity (vx, vy) [m s-1], contact width [m] > 0 */
int sph_body_set(struct sim *s, int k, const char *name, double vx, double vy, double width);
/* Contact force at the last rate evaluation (the current state), displacement; after sph_prepare. */
int sph_body_state(struct sim *s, int k, struct sph_body_state *out);
/* Name of body k, NULL when there is none. */
const char *sph_body_name(const struct sim *s, int k);

/* Water inflow and outflow (emitter.c).  Emitter k (1..params.n_emitters) inserts a layer of
 * fluid particles on the segment (x0, y0)-(x1, y1) (a whole number n of spacings dx long, sites
 * at its n cell centres) each time its water has travelled dx at the velocity (vx, vy), which
 * must cross the segment; new particles get density rho [kg m-3] and mass [kg m-1 in 2D]; it
 * starts at time t_start [s] (0: at once).
 * Volume flux per unit depth q = n dx |v| [m2 s-1].  Outflow k (1..params.n_outflows) removes
 * fluid particles inside the box (xlo, ylo)-(xhi, yhi) from time t_start [s] on (0: at once).
 * Set every one after sph_configure and before sph_prepare. */
struct sph_flow_state {
    long count;           /* particles inserted (emitter) or removed (outflow) so far */
    double flux;          /* emitter: volume flux q = n dx |v| [m2 s-1]; outflow: 0 */
};
int sph_emitter_set(struct sim *s, int k, const char *name, double x0, double y0, double x1, double y1,
                    double vx, double vy, double rho, double mass, double t_start);
int sph_outflow_set(struct sim *s, int k, const char *name, double xlo, double ylo, double xhi, double yhi,
                    double t_start);
int sph_emitter_state(const struct sim *s, int k, struct sph_flow_state *out);
int sph_outflow_state(const struct sim *s, int k, struct sph_flow_state *out);

/* Open boundaries k = 1..params.n_open_boundaries (open_boundary.c): a hydrostatic buffer band of
 * `thickness` [m] (a whole number of spacings, >= 2h) behind the vertical interface x = position,
 * the domain on the side of normal (normal_x = +1 or -1, 0), above the floor y = bottom, holding
 * the level of sph_open_boundary_level (n points (t [s], z [m]), linear in t, constant beyond);
 * new particles get the mass mass_per_rho x their density.  Set each after sph_configure and
 * before sph_prepare. */
enum sph_open_velocity {
    SPH_OPEN_ZERO = 0,          /* buffer at rest: holds a level that no water passes */
    SPH_OPEN_EXTRAPOLATED = 1,  /* buffer at the normal velocity of the water in front of it */
    SPH_OPEN_OUTFLOW = 2        /* that velocity where it points out of the domain, else zero: an outlet */
};
struct sph_open_boundary_state {
    long inserted, removed;     /* particles the band made and took so far */
    double mass_in, mass_out;   /* their mass [kg m-1] */
    double level;               /* level z_s at the current time [m] */
};
int sph_open_boundary_set(struct sim *s, int k, const char *name, double position, double normal_x,
                          double thickness, double bottom, int velocity, double mass_per_rho);
int sph_open_boundary_level(struct sim *s, int k, int n, const double *t, const double *z);
int sph_open_boundary_state(const struct sim *s, int k, struct sph_open_boundary_state *out);

/* Cubic spline kernel W(r, h) [m^-dim] and dW/dr, and the Tait equation of state
 * (B = rho0 c0^2 / gamma, no background pressure) and its inverse, for unit tests. */
double sph_kernel_w(double r, double h, int dim);
double sph_kernel_dwdr(double r, double h, int dim);
double sph_eos_tait_pressure(double rho, double rho0, double c0, double gamma);
double sph_eos_tait_density(double p, double rho0, double c0, double gamma);

/* Soil: Drucker-Prager constitutive update (soil_drucker_prager.c) */
/* Plane-strain elastic-perfectly plastic D-P stress update of one material point (Bui et al.
 * 2008), for unit tests.  Every call takes the material E [Pa], nu [1], phi_deg [deg], c [Pa],
 * psi_deg [deg] (dilatancy, 0 <= psi <= phi) and checks it; stress4 = {s_xx, s_yy, s_zz, s_xy}
 * [Pa], tension positive; strain_rate3 = {e_xx, e_yy, e_xy} [s-1] (e_zz = 0); spin = w_xy =
 * (dvx/dy - dvy/dx)/2 [s-1].  The int functions return SPH_OK or SPH_EINVAL (bad material,
 * NULL array, dt < 0); the double ones NaN on bad input. */
enum sph_soil_dp_applied { SPH_SOIL_DP_CRACKED = 1, SPH_SOIL_DP_SCALED = 2 };
/* out5 = {K [Pa], G [Pa], alpha_phi [1], k_c [Pa], alpha_psi [1]} */
int sph_soil_dp_constants(double E, double nu, double phi_deg, double c, double psi_deg, double *out5);
/* f = sqrt(J2) + alpha_phi I1 - k_c [Pa] */
double sph_soil_dp_yield(double E, double nu, double phi_deg, double c, double psi_deg,
                         const double *stress4);
/* dsigma/dt [Pa s-1] into rate4, and lambda_dot [s-1] (0 when elastic; may be NULL) */
int sph_soil_dp_rate(double E, double nu, double phi_deg, double c, double psi_deg, const double *stress4,
                     const double *strain_rate3, double spin, double *rate4, double *lambda_dot);
/* one explicit step dt [s] in place, return corrections included */
int sph_soil_dp_update(double E, double nu, double phi_deg, double c, double psi_deg, double *stress4,
                       const double *strain_rate3, double spin, double dt);
/* tension cracking then scaling back, in place; applied (may be NULL) gets the mask of
 * enum sph_soil_dp_applied; the second applies tension cracking alone */
int sph_soil_dp_return(double E, double nu, double phi_deg, double c, double psi_deg, double *stress4,
                       int *applied);
int sph_soil_dp_tension_crack(double E, double nu, double phi_deg, double c, double psi_deg,
                              double *stress4, int *applied);
/* gamma_max = sqrt((e_xx - e_yy)^2 + (2 e_xy)^2) [1] of strain3 = {e_xx, e_yy, e_xy} */
double sph_soil_max_shear_strain(const double *strain3);

#endif
