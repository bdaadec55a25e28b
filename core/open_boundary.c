/*
 * open_boundary.c -- open boundaries that hold a water level: hydrostatic buffer bands
 * (the buffer-layer open boundaries of Vacondio et al. 2012, J. Hydraul. Eng. 138(6):530;
 * DualSPHysics' inlet/outlet zones with density "hydrostatic" and a fixed free surface).
 *
 * Boundary k is a band of `columns` lattice columns (thickness L = columns dx, at least one
 * kernel support 2h) behind the vertical interface x = position, the domain on the side of the
 * normal n = (nx, 0); d = (position - x) nx is the depth of a point behind the interface.  The
 * band's particles are ordinary water (SPH_FLUID, flagged by the field open_boundary = k) that
 * the water sees as neighbours; their state is the band's, not their own:
 *   density   rho = rho0 (1 + rho0 g (z_s - y) / B)^(1/gamma), the same Tait equation of state
 *             at the level z_s(t) (a table, linear in t, constant beyond its ends), so the water
 *             at the interface feels the hydrostatic pressure of that level;
 *   velocity  zero; or (extrapolated) the mean normal velocity u_n of the water within one
 *             smoothing length h in front of the interface (its first layer), per row of
 *             height dx, along n; or (outflow) the first layer's u_n averaged over the band's
 *             whole depth where it points out of the domain, zero where it points in; the
 *             vertical velocity is zero.  Zero makes the band a pressure boundary that holds a
 *             level no water passes; extrapolated lets water through both ways at the speed it
 *             has there (a reservoir: inflow when the domain is below z_s, outflow above);
 *             outflow lets it out only, at the mean speed it arrives with (a tail-water outlet:
 *             a wave receding from it draws no water back in, and a row whose first particle
 *             turns for a moment does not stall).  The first layer is the water the band must
 *             keep pace with: a mean over a whole kernel support lets the band's front run
 *             ahead of it in outflow, and the pressure deficit of the gap draws the water on, a
 *             through-flow that grows between two bands at one level;
 *   rates     none (ax = ay = drho = XSPH = 0 after every evaluation), so the kicks keep that
 *             state and the drift moves buffer particles at the band's velocity only.
 * After each drift (open_boundary_step; one serial pass in storage order, so the result does
 * not depend on the number of threads):
 *   fluid whose position lies in the band (0 < d <= L) becomes buffer, and buffer that left
 *   the band into the domain (d <= 0) becomes fluid with its velocity;
 *   particles beyond the outer edge (d > L) and buffer above the level (y > z_s + dx/2) are
 *   removed (mass out);
 *   each row of height dx whose centre lies below z_s gets new particles dx behind its deepest
 *   one while they stay dx/2 inside the outer edge, unless it moves out (inflow: the band
 *   refills behind the water it passes on), and dx in front of its shallowest while they stay
 *   dx/2 behind the interface, unless it moves in (a rising level, or water that left faster
 *   than it came); an empty row gets one particle per column, so the band fills at sph_prepare;
 *   new particles have the band's density and mass rho dx^2 / S (mass in), the next free ids.
 * Mass in and out is counted per boundary (sph_open_boundary_state).  Scenes without open
 * boundaries (params.n_open_boundaries = 0) allocate nothing and run nothing here.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "sim.h"
#include "eos_tait.h"
#include "open_boundary.h"

/* Per-step work of one boundary (not state: rebuilt every step, so not checkpointed). */
struct open_boundary_work {
    int rows;             /* rows of height dx from the floor to above the highest level */
    double *un_sum;       /* per row: sum of the normal velocity of the water in front */
    long *un_cnt;         /* per row: its particles */
    double *dmin, *dmax;  /* per row: depth of its shallowest and deepest buffer particle */
    double u_n;           /* the first layer's normal velocity averaged over all rows (outflow) */
};

int open_boundary_configure(struct sim *s)
{
    const int nb = s->par.n_open_boundaries;
    if (nb <= 0) return 0;
    s->open = calloc((size_t)nb, sizeof *s->open);
    s->open_work = calloc((size_t)nb, sizeof *s->open_work);
    if (!s->open || !s->open_work)
        return sim_error(s, SPH_ENOMEM, "sph_configure: out of memory for %d open boundaries", nb);
    return 0;
}

void open_boundary_free(struct sim *s)
{
    if (s->open_work)
        for (int k = 0; k < s->par.n_open_boundaries; k++) {
            free(s->open_work[k].un_sum);
            free(s->open_work[k].un_cnt);
            free(s->open_work[k].dmin);
            free(s->open_work[k].dmax);
        }
    free(s->open_work);
    free(s->open);
    s->open_work = NULL;
    s->open = NULL;
}

static int get_boundary(struct sim *s, const char *fn, int k, struct open_boundary **ob)
{
    if (!s || !s->configured) return s ? sim_error(s, SPH_ESTATE, "%s: configure first", fn) : SPH_EINVAL;
    if (s->prepared) return sim_error(s, SPH_ESTATE, "%s: set open boundaries before sph_prepare", fn);
    if (k < 1 || k > s->par.n_open_boundaries)
        return sim_error(s, SPH_EINVAL, "%s: open boundary %d is not in 1..n_open_boundaries = %d", fn, k,
                         s->par.n_open_boundaries);
    *ob = &s->open[k - 1];
    return 0;
}

int sph_open_boundary_set(struct sim *s, int k, const char *name, double position, double normal_x,
                          double thickness, double bottom, int velocity, double mass_per_rho)
{
    const char *fn = "sph_open_boundary_set";
    struct open_boundary *ob;
    int rc = get_boundary(s, fn, k, &ob);
    if (rc) return rc;
    size_t len = name ? strlen(name) : 0;
    if (len < 1 || len >= OPEN_BOUNDARY_NAME_LEN)
        return sim_error(s, SPH_EINVAL, "%s: open boundary %d needs a name of 1..%d characters", fn, k,
                         OPEN_BOUNDARY_NAME_LEN - 1);
    memcpy(ob->name, name, len + 1);
    const double dx = s->par.dx;
    const long cols = lround(thickness / dx);
    if (normal_x != 1.0 && normal_x != -1.0)
        return sim_error(s, SPH_EINVAL, "%s: open boundary %s: normal_x = %g must be 1 or -1", fn, ob->name, normal_x);
    if (!isfinite(position) || !isfinite(bottom))
        return sim_error(s, SPH_EINVAL, "%s: open boundary %s: position %g and bottom %g must be finite", fn,
                         ob->name, position, bottom);
    if (!(thickness >= s->support * (1.0 - 1e-9)) || fabs(cols * dx - thickness) > 1e-6 * dx || cols > 1000)
        return sim_error(s, SPH_EINVAL, "%s: open boundary %s: thickness %g m must be a whole number of spacings "
                         "dx = %g m and at least one kernel support 2h = %g m", fn, ob->name, thickness, dx,
                         s->support);
    if (velocity != SPH_OPEN_ZERO && velocity != SPH_OPEN_EXTRAPOLATED && velocity != SPH_OPEN_OUTFLOW)
        return sim_error(s, SPH_EINVAL, "%s: open boundary %s: velocity mode %d is not zero (0), extrapolated (1) "
                         "or outflow (2)", fn, ob->name, velocity);
    if (!(mass_per_rho > 0.0) || !isfinite(mass_per_rho))
        return sim_error(s, SPH_EINVAL, "%s: open boundary %s: mass_per_rho %g must be > 0", fn, ob->name,
                         mass_per_rho);
    const double outer = position - normal_x * thickness;
    if (fmin(outer, position) < s->par.domain_lo[0] - 1e-9 * dx || fmax(outer, position) > s->par.domain_hi[0] + 1e-9 * dx
        || bottom < s->par.domain_lo[1] - 1e-9 * dx || bottom >= s->par.domain_hi[1])
        return sim_error(s, SPH_EINVAL, "%s: open boundary %s: the band x in [%g, %g] m above y = %g m leaves the "
                         "domain", fn, ob->name, fmin(outer, position), fmax(outer, position), bottom);
    ob->position = position;
    ob->nx = normal_x;
    ob->thickness = thickness;
    ob->columns = (int)cols;
    ob->bottom = bottom;
    ob->velocity = velocity;
    ob->mass_per_rho = mass_per_rho;
    ob->inserted = ob->removed = 0;
    ob->mass_in = ob->mass_out = 0.0;
    ob->set = 1;
    return SPH_OK;
}

int sph_open_boundary_level(struct sim *s, int k, int n, const double *t, const double *z)
{
    const char *fn = "sph_open_boundary_level";
    struct open_boundary *ob;
    int rc = get_boundary(s, fn, k, &ob);
    if (rc) return rc;
    if (n < 1 || n > OPEN_BOUNDARY_LEVELS || !t || !z)
        return sim_error(s, SPH_EINVAL, "%s: open boundary %d: %d level points (1..%d)", fn, k, n, OPEN_BOUNDARY_LEVELS);
    for (int j = 0; j < n; j++) {
        if (!isfinite(t[j]) || !isfinite(z[j]) || (j > 0 && !(t[j] > t[j - 1])))
            return sim_error(s, SPH_EINVAL, "%s: open boundary %d: level point %d (t = %g s, z = %g m) must be finite "
                             "with t increasing", fn, k, j, t[j], z[j]);
        if (z[j] > s->par.domain_hi[1])
            return sim_error(s, SPH_EINVAL, "%s: open boundary %d: level %g m at t = %g s is above the domain (%g m)",
                             fn, k, z[j], t[j], s->par.domain_hi[1]);
        ob->level_t[j] = t[j];
        ob->level_z[j] = z[j];
    }
    ob->n_level = n;
    return SPH_OK;
}

/* z_s(t): linear between the table's points, constant beyond its ends. */
static double level_at(const struct open_boundary *ob, double t)
{
    const int n = ob->n_level;
    if (t <= ob->level_t[0]) return ob->level_z[0];
    for (int j = 1; j < n; j++)
        if (t <= ob->level_t[j]) {
            const double w = (t - ob->level_t[j - 1]) / (ob->level_t[j] - ob->level_t[j - 1]);
            return ob->level_z[j - 1] + w * (ob->level_z[j] - ob->level_z[j - 1]);
        }
    return ob->level_z[n - 1];
}

int sph_open_boundary_state(const struct sim *s, int k, struct sph_open_boundary_state *out)
{
    if (!s || !out || k < 1 || k > s->par.n_open_boundaries) return SPH_EINVAL;
    const struct open_boundary *ob = &s->open[k - 1];
    out->inserted = ob->inserted;
    out->removed = ob->removed;
    out->mass_in = ob->mass_in;
    out->mass_out = ob->mass_out;
    out->level = level_at(ob, s->t);
    return SPH_OK;
}

/* The band's density at height y under the level z (hydrostatic Tait, zero above the level). */
static double band_density(const struct sim *s, double y, double z)
{
    const double g = -s->par.gravity[1];
    const double p = s->par.rho0 * g * fmax(z - y, 0.0);
    return eos_tait_density(p + s->par.p_background, s->par.rho0, s->tait_b, s->par.gamma, s->par.p_background);
}

static int row_of(const struct sim *s, const struct open_boundary *ob, const struct open_boundary_work *w, double y)
{
    const double r = floor((y - ob->bottom) / s->par.dx);
    return r >= 0.0 && r < w->rows ? (int)r : -1;
}

/* The boundary whose band or outer side holds a point, with its depth d behind the interface;
 * -1 and d = 0 for a point in front of every boundary. */
static int boundary_behind(const struct sim *s, double x, double *d)
{
    for (int k = 0; k < s->par.n_open_boundaries; k++) {
        const double dk = (s->open[k].position - x) * s->open[k].nx;
        if (dk > 0.0) {
            *d = dk;
            return k;
        }
    }
    *d = 0.0;
    return -1;
}

/* Append one buffer particle of boundary k at (x, y) under the level z. */
static int insert(struct sim *s, int k, double x, double y, double z)
{
    struct open_boundary *ob = &s->open[k];
    int rc = sim_reserve(s, s->n + 1);
    if (rc) return rc;
    const long i = s->n++;
    sim_clear_slot(s, i);
    s->x[i] = x;
    s->y[i] = y;
    s->rho[i] = band_density(s, y, z);
    s->mass[i] = s->rho[i] * ob->mass_per_rho;
    s->type[i] = SPH_FLUID;
    s->id[i] = s->next_id++;
    s->open_flag[i] = k + 1;
    s->n_fluid++;
    ob->inserted++;
    ob->mass_in += s->mass[i];
    return 0;
}

/* Sizes the work arrays of every boundary for its highest level. */
static int work_init(struct sim *s)
{
    const double dx = s->par.dx;
    for (int k = 0; k < s->par.n_open_boundaries; k++) {
        const struct open_boundary *ob = &s->open[k];
        struct open_boundary_work *w = &s->open_work[k];
        double zmax = ob->level_z[0];
        for (int j = 1; j < ob->n_level; j++) zmax = fmax(zmax, ob->level_z[j]);
        w->rows = (int)ceil((fmax(zmax, ob->bottom) - ob->bottom) / dx) + 2;
        w->un_sum = calloc((size_t)w->rows, sizeof *w->un_sum);
        w->un_cnt = calloc((size_t)w->rows, sizeof *w->un_cnt);
        w->dmin = calloc((size_t)w->rows, sizeof *w->dmin);
        w->dmax = calloc((size_t)w->rows, sizeof *w->dmax);
        if (!w->un_sum || !w->un_cnt || !w->dmin || !w->dmax)
            return sim_error(s, SPH_ENOMEM, "sph_prepare: out of memory for open boundary %s", ob->name);
    }
    return 0;
}

/* The serial pass over the particles after a drift (see the file comment): flags, removals
 * (marked in `gone`), the extent of each row of each band and the water's normal velocity in
 * front of each interface. */
static void classify(struct sim *s, const double *z, char *gone, long *n_gone)
{
    const int nb = s->par.n_open_boundaries;
    const double dx = s->par.dx, reach = s->par.h; /* the first layer of water in front */
    for (int k = 0; k < nb; k++) {
        struct open_boundary_work *w = &s->open_work[k];
        memset(w->un_sum, 0, (size_t)w->rows * sizeof *w->un_sum);
        memset(w->un_cnt, 0, (size_t)w->rows * sizeof *w->un_cnt);
        for (int r = 0; r < w->rows; r++) {
            w->dmin[r] = INFINITY;
            w->dmax[r] = -INFINITY;
        }
    }
    const long n = s->n;
    long removed = 0;
    for (long i = 0; i < n; i++) {
        gone[i] = 0;
        if (s->type[i] != SPH_FLUID) continue;
        double d;
        const int k = boundary_behind(s, s->x[i], &d);
        if (k >= 0) {
            struct open_boundary *ob = &s->open[k];
            if (d > ob->thickness || s->y[i] > z[k] + 0.5 * dx) { /* beyond the outer edge, or above the level */
                gone[i] = 1;
                removed++;
                ob->removed++;
                ob->mass_out += s->mass[i];
                continue;
            }
            s->open_flag[i] = k + 1;
            struct open_boundary_work *w = &s->open_work[k];
            const int r = row_of(s, ob, w, s->y[i]);
            if (r >= 0) {
                w->dmin[r] = fmin(w->dmin[r], d);
                w->dmax[r] = fmax(w->dmax[r], d);
            }
            continue;
        }
        s->open_flag[i] = 0;
        for (int b = 0; b < nb; b++) { /* water in front of an interface: its normal velocity */
            const struct open_boundary *ob = &s->open[b];
            const double front = (s->x[i] - ob->position) * ob->nx;
            if (ob->velocity == SPH_OPEN_ZERO || front > reach) continue;
            const int r = row_of(s, ob, &s->open_work[b], s->y[i]);
            if (r < 0) continue;
            s->open_work[b].un_sum[r] += s->vxh[i] * ob->nx;
            s->open_work[b].un_cnt[r]++;
        }
    }
    *n_gone = removed;
    for (int k = 0; k < nb; k++) { /* an outlet's velocity, the same in every row */
        struct open_boundary_work *w = &s->open_work[k];
        double sum = 0.0;
        long cnt = 0;
        for (int r = 0; r < w->rows; r++) {
            sum += w->un_sum[r];
            cnt += w->un_cnt[r];
        }
        w->u_n = cnt > 0 ? sum / (double)cnt : 0.0;
    }
}

/* Drop the particles marked in gone[0, n_old) (storage order kept; inserted ones follow). */
static void compact(struct sim *s, const char *gone, long n_old)
{
    long w = 0;
    for (long i = 0; i < s->n; i++) {
        if (i < n_old && gone[i]) {
            s->n_fluid--;
            continue;
        }
        if (w != i) sim_move_slot(s, w, i);
        w++;
    }
    s->n = w;
}

/* The normal velocity u_n (along n, > 0 into the domain) of row r of band k. */
static double row_velocity(const struct open_boundary *ob, const struct open_boundary_work *w, int r)
{
    if (ob->velocity == SPH_OPEN_OUTFLOW) return fmin(w->u_n, 0.0); /* the depth mean, out only */
    if (ob->velocity == SPH_OPEN_EXTRAPOLATED && r >= 0 && w->un_cnt[r] > 0) return w->un_sum[r] / (double)w->un_cnt[r];
    return 0.0;
}

/* Rows of the band below the level: new particles dx behind the deepest one while they stay
 * half a spacing inside the outer edge (unless the row moves out), and dx in front of the
 * shallowest while they stay half a spacing behind the interface (unless it moves in); an empty
 * row gets one per column; at the row's centre. */
static int refill_rows(struct sim *s, const double *z)
{
    const double dx = s->par.dx, eps = 1e-9 * dx;
    for (int k = 0; k < s->par.n_open_boundaries; k++) {
        const struct open_boundary *ob = &s->open[k];
        const struct open_boundary_work *w = &s->open_work[k];
        for (int r = 0; r < w->rows; r++) {
            const double y = ob->bottom + (r + 0.5) * dx;
            if (!(y < z[k])) break;
            double back = w->dmax[r], front = w->dmin[r];
            const double un = row_velocity(ob, w, r);
            if (!isfinite(back)) { /* empty row: the band's columns */
                back = -0.5 * dx;
                front = INFINITY;
            } else if (un < 0.0) back = INFINITY; /* outflow: the rows leave behind them, as they should */
            else if (un > 0.0) front = INFINITY;  /* inflow: the water in front takes what the rows pass on */
            for (double d = back + dx; d <= ob->thickness - 0.5 * dx + eps; d += dx) {
                int rc = insert(s, k, ob->position - ob->nx * d, y, z[k]);
                if (rc) return rc;
            }
            for (double d = front - dx; isfinite(d) && d >= 0.5 * dx - eps; d -= dx) {
                int rc = insert(s, k, ob->position - ob->nx * d, y, z[k]);
                if (rc) return rc;
            }
        }
    }
    return 0;
}

/* Every buffer particle takes its band's density and velocity. */
static void impose(struct sim *s, const double *z)
{
    const long n = s->n;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; i++) {
        const int k = s->open_flag[i] - 1;
        if (k < 0) continue;
        const struct open_boundary *ob = &s->open[k];
        const struct open_boundary_work *w = &s->open_work[k];
        const double u = row_velocity(ob, w, row_of(s, ob, w, s->y[i])) * ob->nx; /* along x */
        s->rho[i] = band_density(s, s->y[i], z[k]);
        if (s->rhoh) s->rhoh[i] = s->rho[i];
        s->vx[i] = s->vxh[i] = u;
        s->vy[i] = s->vyh[i] = 0.0;
    }
}

static int update(struct sim *s, double t)
{
    const int nb = s->par.n_open_boundaries;
    double z[16];
    for (int k = 0; k < nb; k++) z[k] = level_at(&s->open[k], t);
    const long n_old = s->n;
    char *gone = malloc((size_t)(n_old > 0 ? n_old : 1));
    if (!gone) return sim_error(s, SPH_ENOMEM, "open_boundary_step: out of memory");
    long n_gone = 0;
    classify(s, z, gone, &n_gone);
    if (n_gone > 0) compact(s, gone, n_old);
    free(gone);
    int rc = refill_rows(s, z);
    if (!rc) impose(s, z);
    return rc;
}

int open_boundary_prepare(struct sim *s)
{
    const int nb = s->par.n_open_boundaries;
    if (s->par.gravity[0] != 0.0 || !(s->par.gravity[1] < 0.0))
        return sim_error(s, SPH_EINVAL, "sph_prepare: open boundaries hold a level under gravity along -y (gravity = "
                         "(%g, %g))", s->par.gravity[0], s->par.gravity[1]);
    for (int k = 0; k < nb; k++) {
        const struct open_boundary *ob = &s->open[k];
        if (!ob->set) return sim_error(s, SPH_EINVAL, "sph_prepare: open boundary %d was never set", k + 1);
        if (ob->n_level < 1) return sim_error(s, SPH_EINVAL, "sph_prepare: open boundary %s has no level", ob->name);
        for (int b = 0; b < k; b++) { /* bands face each other across the domain, never overlap */
            const struct open_boundary *o = &s->open[b];
            if (o->nx == ob->nx || !((o->position - ob->position) * ob->nx > 0.0))
                return sim_error(s, SPH_EINVAL, "sph_prepare: open boundaries %s and %s must face each other across "
                                 "the domain (one normal +x, one -x, the domain between them)", o->name, ob->name);
        }
    }
    int max_id = s->next_id - 1;
    for (long i = 0; i < s->n; i++)
        if (s->id[i] > max_id) max_id = s->id[i];
    s->next_id = max_id + 1;
    int rc = work_init(s);
    if (!rc) rc = update(s, s->t);
    if (!rc) /* the band's fill is its start, not an inflow */
        for (int k = 0; k < nb; k++) {
            s->open[k].inserted = s->open[k].removed = 0;
            s->open[k].mass_in = s->open[k].mass_out = 0.0;
        }
    return rc;
}

int open_boundary_step(struct sim *s, double dt) { return update(s, s->t + dt); }

void open_boundary_after_rates(struct sim *s)
{
    const long n = s->n;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; i++) {
        if (!s->open_flag[i]) continue;
        s->ax[i] = s->ay[i] = 0.0;
        if (s->drho) s->drho[i] = 0.0;
        if (s->xsx) s->xsx[i] = s->xsy[i] = 0.0;
    }
}
