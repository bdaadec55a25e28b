/*
 * scoursph.h -- the public C API of the scoursph SPH engine.
 *
 * This header is also the cffi `cdef` of the Python binding: python/scoursph/_build.py
 * reads it and drops the preprocessor lines, so keep everything between the include
 * guards plain C declarations (no macros, no inline code).  `struct sim` is opaque.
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

/* Run parameters.  Fill with sph_params_default() and change what the scene needs.  Every
 * member is recorded as a root attribute of the HDF5 output: a new one needs its row in
 * param_attrs (output_hdf5.c), which tests/core/test_output_params.py checks. */
struct sph_params {
    int dim;                  /* spatial dimension; only 2 is implemented */
    double dx;                /* initial particle spacing [m] */
    double h;                 /* smoothing length [m]; kernel support is 2h */
    double rho0;              /* reference density [kg m-3] */
    double c0;                /* numerical sound speed [m s-1] */
    double gamma;             /* Tait exponent [1], 7 for water */
    double p_background;      /* background pressure added to Tait [Pa] */
    double nu;                /* laminar kinematic viscosity [m2 s-1]; 0 disables the term */
    double av_alpha;          /* Monaghan artificial viscosity alpha [1]; 0 and beta 0 disable */
    double av_beta;           /* Monaghan artificial viscosity beta [1] */
    double xsph_eps;          /* XSPH epsilon [1]; 0 disables the XSPH loop */
    double gravity[3];        /* body acceleration [m s-2] */
    int density_mode;         /* enum sph_density_mode */
    double cfl;               /* multiplier on the CFL coefficients 0.25, 0.25, 0.125 [1] */
    double dt_fixed;          /* fixed time step [s]; 0 selects the adaptive CFL step */
    double domain_lo[3];      /* domain box [m]: fluid outside it has left the domain */
    double domain_hi[3];
    int side_lo[3];           /* enum sph_side for the low side of each axis */
    int side_hi[3];
    double wall_beta_max;     /* cap of beta = 1 + d_B/d_A of no-slip dummy walls [1], 1.5 in Morris 1997 */
    double repulsive_d;       /* Monaghan (1994) strength D [m2 s-2] */
    double repulsive_r0;      /* its cut-off distance r0 [m] */
    int repulsive_n1;         /* exponents (12, 6) or (4, 2) */
    int repulsive_n2;
    double max_density_error; /* stop when max |rho/rho0 - 1| exceeds this [1] */
    double max_energy_gain;   /* stop when E_k + E_p exceeds its start by this fraction of the
                               * start's E_k + E_p above domain_lo [1]; 0: off.  Only for closed
                               * scenes (no emitters, outflows, bodies, moving walls, body force,
                               * driven soil): their mechanical energy can only fall */
    int reorder_every;        /* physically reorder particles by cell every N steps */
    /* Soil (SPH_SOIL particles, soil_sph.c).  soil = 0: none of the soil arrays is allocated and
     * no soil loop runs.  A scene with both soil and water needs seepage = 1 (below). */
    int soil;                 /* 1: the scene has soil particles (allocates the stress arrays) */
    double soil_E;            /* Young's modulus [Pa] > 0 */
    double soil_nu;           /* Poisson's ratio [1] in (0, 0.5) */
    double soil_phi;          /* friction angle [deg] in [0, 90) */
    double soil_c;            /* cohesion [Pa] >= 0 */
    double soil_psi;          /* dilatancy angle [deg] in [0, phi] */
    double soil_rho;          /* reference soil density [kg m-3] > 0 */
    double soil_av_alpha;     /* Monaghan artificial viscosity of the soil, alpha [1] */
    double soil_av_beta;      /* and beta [1]; sound speed: the P-wave speed c_p */
    double soil_av_length;    /* its length scale [m]: 0 = the smoothing length h (Monaghan's form);
                               * > 0 a fixed length, a viscosity alpha c_p l that does not shrink with h */
    double soil_as_eps;       /* artificial stress epsilon [1] (Gray et al. 2001); 0 disables it */
    double soil_as_n;         /* its exponent n [1], 2.55 in Gray et al. 2001 */
    int soil_drive;           /* kinematic driver: 1 sets every soil velocity to (shear_rate y, 0) */
    double soil_shear_rate;   /* shear rate gamma_dot of the driver [s-1] */
    /* Rigid bodies (rigid_body.c): n_bodies = 0 allocates no body array and runs no body loop. */
    int n_bodies;             /* rigid bodies moved at a prescribed velocity, 0..64; need soil */
    /* Water inflow and outflow (emitter.c): 0 allocates nothing and runs no loop. */
    int n_emitters;           /* particle emitters, 0..16 (water scenes) */
    int n_outflows;           /* outflow boxes removing fluid particles, 0..16 */
    /* Water-soil coupling (coupling_seepage.c): seepage drag and pore-water pressure between
     * overlapping water and soil particles.  seepage = 0: no coupling array, no coupling loop.
     * With seepage, soil particles carry the solid's partial (dry) density rho_sat - n rho_w
     * (soil_rho) and water particles the pore water; see coupling_seepage.c. */
    int seepage;              /* 1: the scene has water and soil that interact (needs soil = 1) */
    double seepage_porosity;  /* porosity n of the soil [1] in (0, 1) */
    double seepage_k;         /* hydraulic conductivity (permeability) k [m s-1] > 0 */
    /* A faster seepage start-up: k x seepage_k_startup_factor while t < seepage_k_startup_end.
     * The steady head field of a uniform k does not depend on k; the pore pressure's diffusion
     * time goes as 1/k.  Factor 0 or 1, or end 0: k throughout. */
    double seepage_k_startup_factor; /* >= 1, or 0 [1] */
    double seepage_k_startup_end;    /* [s] >= 0 */
    double water_body_force[3]; /* extra acceleration of the water only [m s-2] (seepage drive) */
    /* Multi-rate stepping of coupled scenes (integrator_substeps.c): 0 or 1 steps everything at
     * one step; k > 1 steps the water and the coupling at the outer step dt and the soil's own
     * forces and stress at k substeps dt / k inside it (r-RESPA), so the soil's P-wave limit
     * binds the substep only.  Needs seepage = 1. */
    int soil_substeps;        /* substeps k of the soil per step, 0..16 */
};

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

int sph_step(struct sim *s, long nsteps);
/* Step until time reaches t_target (the last step is shortened to land on it) or
 * max_steps were taken (max_steps <= 0: no limit). */
int sph_advance_to(struct sim *s, double t_target, long max_steps);

double sph_time(const struct sim *s);
long sph_step_count(const struct sim *s);
int sph_diagnostics(struct sim *s, struct sph_diag *out);

/* OpenMP threads used by the engine (<= 0 leaves the default). Returns the count in use. */
int sph_set_threads(int n);

/* HDF5 output: the file is written as path + ".part" and renamed to path on close. An
 * XDMF sidecar (path with .xdmf) lists the frames for ParaView.  config_yaml is stored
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
/* Continue the output of a run that stopped (after sph_checkpoint_read): reopen path + ".part",
 * drop the frames of steps after the current step and append from there. */
int sph_output_resume(struct sim *s, const char *path, const char *fields);
/* Close the output as it is, keeping path + ".part" (not renamed, no status): a run that is
 * interrupted and will be resumed from its checkpoint. */
int sph_output_detach(struct sim *s);

/* Restart checkpoints (checkpoint.c): the full state (every allocated per-particle array,
 * step, time, dt and the other integrator state) written atomically (path + ".tmp", then
 * renamed), with a caller string meta (e.g. the config hash).  Read into a prepared
 * simulation of the same scene; meta receives the stored string (meta_cap bytes).  After a
 * successful read, stepping continues bitwise as the run that wrote the file would have. */
int sph_checkpoint_write(struct sim *s, const char *path, const char *meta);
int sph_checkpoint_read(struct sim *s, const char *path, char *meta, long meta_cap);
/* Only the meta string of a checkpoint file (0; SPH_EIO unreadable; SPH_EINVAL not a checkpoint). */
int sph_checkpoint_meta(const char *path, char *meta, long meta_cap);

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
