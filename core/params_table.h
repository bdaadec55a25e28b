/*
 * params_table.h -- every engine parameter, declared once.
 *
 * One row per member of struct sph_params (scoursph.h):
 *     SPH_PARAM(type, name, n, default, unit, description)
 * type is int or double, n is 1 (a scalar) or 3 (one value per axis), default the value
 * sph_params_default gives it (every element of an array), unit its SI unit (UDUNITS; "1"
 * dimensionless, "-" a switch, count or enum).  From these rows come the struct's members
 * (scoursph.h), the defaults and the finiteness check (params.c) and the HDF5 root attributes
 * of the output (output_hdf5.c), so a new parameter is one row here plus its use.
 *
 * No include guard: each user defines SPH_PARAM, includes this file and undefines it.
 */

/* Water, kernel and stepping. */
SPH_PARAM(int, dim, 1, 2, "-", "spatial dimension; only 2 is implemented")
SPH_PARAM(double, dx, 1, 0.01, "m", "initial particle spacing")
SPH_PARAM(double, h, 1, 0.012, "m", "smoothing length; the kernel support is 2h")
SPH_PARAM(double, rho0, 1, 1000.0, "kg m-3", "reference density of the water")
SPH_PARAM(double, c0, 1, 20.0, "m s-1", "numerical sound speed")
SPH_PARAM(double, gamma, 1, 7.0, "1", "Tait exponent, 7 for water")
SPH_PARAM(double, p_background, 1, 0.0, "Pa", "background pressure added to Tait's")
SPH_PARAM(double, nu, 1, 0.0, "m2 s-1", "laminar kinematic viscosity; 0 disables the term")
SPH_PARAM(double, av_alpha, 1, 0.1, "1", "Monaghan artificial viscosity alpha; alpha = beta = 0 disables it")
SPH_PARAM(double, av_beta, 1, 0.0, "1", "Monaghan artificial viscosity beta")
SPH_PARAM(double, xsph_eps, 1, 0.0, "1", "XSPH epsilon; 0 disables the XSPH loop")
SPH_PARAM(double, gravity, 3, 0.0, "m s-2", "body acceleration")
SPH_PARAM(int, density_mode, 1, SPH_DENSITY_CONTINUITY, "-", "enum sph_density_mode")
SPH_PARAM(double, cfl, 1, 1.0, "1", "multiplier on the CFL coefficients 0.25, 0.25, 0.125")
SPH_PARAM(double, dt_fixed, 1, 0.0, "s", "fixed time step; 0 selects the adaptive CFL step")
SPH_PARAM(double, domain_lo, 3, 0.0, "m", "low corner of the domain box: fluid outside it has left the domain")
SPH_PARAM(double, domain_hi, 3, 1.0, "m", "high corner of the domain box")
SPH_PARAM(int, side_lo, 3, SPH_SIDE_OPEN, "-", "enum sph_side of the low side of each axis")
SPH_PARAM(int, side_hi, 3, SPH_SIDE_OPEN, "-", "enum sph_side of the high side of each axis")
SPH_PARAM(double, wall_beta_max, 1, 1.5, "1", "cap of beta = 1 + d_B/d_A of no-slip dummy walls, 1.5 in Morris et al. 1997")
SPH_PARAM(double, repulsive_d, 1, 0.0, "m2 s-2", "Monaghan (1994) repulsive strength D; 0: 0.025 c0^2")
SPH_PARAM(double, repulsive_r0, 1, 0.0, "m", "cut-off distance r0 of the repulsive force; 0: dx")
SPH_PARAM(int, repulsive_n1, 1, 12, "-", "first exponent of the repulsive force, (12, 6) or (4, 2)")
SPH_PARAM(int, repulsive_n2, 1, 6, "-", "second exponent of the repulsive force")
SPH_PARAM(double, max_density_error, 1, 0.1, "1", "stop when max |rho/rho0 - 1| exceeds this")
SPH_PARAM(double, max_energy_gain, 1, 0.0, "1",
          "stop when E_k + E_p exceeds its start by this fraction of the start's E_k + E_p above "
          "domain_lo; 0: off.  Only for closed scenes (no emitters, outflows, bodies, moving walls, "
          "body force, driven soil): their mechanical energy can only fall")
SPH_PARAM(int, reorder_every, 1, 10, "-", "physically reorder particles by cell every N steps")

/* Soil (SPH_SOIL particles, soil_sph.c).  soil = 0: none of the soil arrays is allocated and no
 * soil loop runs.  A scene with both soil and water needs seepage = 1 (below). */
SPH_PARAM(int, soil, 1, 0, "-", "1: the scene has soil particles (allocates the stress arrays)")
SPH_PARAM(double, soil_E, 1, 0.0, "Pa", "Young's modulus, > 0")
SPH_PARAM(double, soil_nu, 1, 0.0, "1", "Poisson's ratio, in (0, 0.5)")
SPH_PARAM(double, soil_phi, 1, 0.0, "degree", "friction angle, in [0, 90)")
SPH_PARAM(double, soil_c, 1, 0.0, "Pa", "cohesion, >= 0")
SPH_PARAM(double, soil_psi, 1, 0.0, "degree", "dilatancy angle, in [0, phi]")
SPH_PARAM(double, soil_rho, 1, 0.0, "kg m-3", "reference soil density, > 0")
SPH_PARAM(double, soil_av_alpha, 1, 0.0, "1", "Monaghan artificial viscosity alpha of the soil")
SPH_PARAM(double, soil_av_beta, 1, 0.0, "1", "its beta; the sound speed is the P-wave speed c_p")
SPH_PARAM(double, soil_av_length, 1, 0.0, "m",
          "its length scale: 0 = the smoothing length h (Monaghan's form); > 0 a fixed length, a "
          "viscosity alpha c_p l that does not shrink with h")
SPH_PARAM(double, soil_as_eps, 1, 0.0, "1", "artificial stress epsilon (Gray et al. 2001); 0 disables it")
SPH_PARAM(double, soil_as_n, 1, 0.0, "1", "artificial stress exponent n, 2.55 in Gray et al. 2001")
SPH_PARAM(int, soil_drive, 1, 0, "-", "kinematic driver: 1 sets every soil velocity to (shear_rate y, 0)")
SPH_PARAM(double, soil_shear_rate, 1, 0.0, "s-1", "shear rate gamma_dot of the driver")

/* Rigid bodies (rigid_body.c): n_bodies = 0 allocates no body array and runs no body loop. */
SPH_PARAM(int, n_bodies, 1, 0, "-", "rigid bodies moved at a prescribed velocity, 0..64; need soil")

/* Water inflow and outflow (emitter.c): 0 allocates nothing and runs no loop. */
SPH_PARAM(int, n_emitters, 1, 0, "-", "particle emitters, 0..16 (water scenes)")
SPH_PARAM(int, n_outflows, 1, 0, "-", "outflow boxes removing fluid particles, 0..16")

/* Open boundaries that hold a water level (open_boundary.c): 0 allocates nothing and runs no loop. */
SPH_PARAM(int, n_open_boundaries, 1, 0, "-", "hydrostatic buffer bands holding a level, 0..2 (one per side)")

/* Water-soil coupling (coupling_seepage.c): seepage drag and pore-water pressure between
 * overlapping water and soil particles.  seepage = 0: no coupling array, no coupling loop.  With
 * seepage, soil particles carry the solid's partial (dry) density rho_sat - n rho_w (soil_rho)
 * and water particles the pore water; see coupling_seepage.c.  The start-up factor gives a faster
 * seepage start-up: k x factor while t < end.  The steady head field of a uniform k does not
 * depend on k; the pore pressure's diffusion time goes as 1/k. */
SPH_PARAM(int, seepage, 1, 0, "-", "1: the scene has water and soil that interact (needs soil = 1)")
SPH_PARAM(double, seepage_porosity, 1, 0.0, "1", "porosity n of the soil, in (0, 1)")
SPH_PARAM(double, seepage_k, 1, 0.0, "m s-1", "hydraulic conductivity (permeability) k, > 0")
SPH_PARAM(double, seepage_k_startup_factor, 1, 0.0, "1", "k x this factor during the start-up, >= 1, or 0: none")
SPH_PARAM(double, seepage_k_startup_end, 1, 0.0, "s", "end of the start-up, >= 0; 0: none")
SPH_PARAM(double, water_body_force, 3, 0.0, "m s-2", "extra acceleration of the water only (seepage drive)")

/* Multi-rate stepping of coupled scenes (integrator_substeps.c): 0 or 1 steps everything at one
 * step; k > 1 steps the water and the coupling at the outer step dt and the soil's own forces and
 * stress at k substeps dt / k inside it (r-RESPA), so the soil's P-wave limit binds the substep
 * only.  Needs seepage = 1. */
SPH_PARAM(int, soil_substeps, 1, 0, "-", "substeps k of the soil per step, 0..16")
