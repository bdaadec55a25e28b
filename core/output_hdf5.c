/*
 * output_hdf5.c -- one HDF5 file per run, written as PATH.part and renamed to PATH on close.
 *
 * Layout:
 *   /                      attributes: source, config (resolved YAML), every sph_params member
 *                          under its own name (write_params)
 *   /frames/000000 ...     one group per output frame, attributes time [s] and step;
 *                          datasets x y vx vy rho p type id over the real particles, and in
 *                          soil scenes sxx syy szz sxy [Pa] and gamma_max [1], in seepage
 *                          scenes porosity [1]
 *   /diagnostics/<name>    one extendible 1-D dataset per diagnostic, a row per frame
 *   /bodies/<body>/<name>  with rigid bodies: contact force fx fy [N m-1], mean pressure [Pa]
 *                          and displacement ux uy [m], a row per frame (rigid_body.c);
 *                          attributes number (1..), width [m] and velocity [m s-1]
 *   /probes/x, y, <q>      with probes (sph_set_probes): positions, and per quantity (p, sxx,
 *                          syy, sxy, porosity) an extendible frame x probe dataset (probes.c)
 *   /gauges/x, y_lo, y_hi, level  with gauges (sph_set_gauges): their lines, and the water
 *                          level [m] as an extendible frame x gauge dataset (gauges.c)
 * Each dataset carries `units` (UDUNITS) and `long_name`.  After every frame the file is
 * flushed and the XDMF sidecar (PATH with .xdmf) is rewritten atomically, so a run that is
 * killed keeps every finished frame readable.  A resumed run (checkpoint.c) reopens the
 * PATH.part it left, drops the frames written after its checkpoint and appends.
 */
#include <hdf5.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sim.h"
#include "file_create.h"
#include "output_hdf5.h"
#include "rigid_body.h"
#include "probes.h"
#include "gauges.h"

/* Every output field, declared once. */
struct out_field { const char *name; const char *units; const char *long_name; int is_int; int soil; };
static const struct out_field frame_fields[] = {
    { "x", "m", "x position", 0, 0 },
    { "y", "m", "y position", 0, 0 },
    { "vx", "m s-1", "x velocity", 0, 0 },
    { "vy", "m s-1", "y velocity", 0, 0 },
    { "rho", "kg m-3", "density", 0, 0 },
    { "p", "Pa", "pressure (soil: mean stress -I1/3)", 0, 0 },
    { "type", "1", "particle kind (0 fluid, 1 no-slip wall, 2 repulsive wall, 3 soil, 4 screen)", 1, 0 },
    { "id", "1", "particle id", 1, 0 },
    /* soil scenes only (soil = 1) */
    { "sxx", "Pa", "soil stress xx (tension positive)", 0, 1 },
    { "syy", "Pa", "soil stress yy (tension positive)", 0, 1 },
    { "szz", "Pa", "soil stress zz (tension positive)", 0, 1 },
    { "sxy", "Pa", "soil shear stress xy", 0, 1 },
    { "gamma_max", "1", "soil maximum shear strain", 0, 1 },
    /* seepage scenes only (soil = 2 here) */
    { "porosity", "1", "porosity (water: n seen by the particle; soil: 1 - rho/rho_grain; walls: 0)", 0, 2 },
};
#define N_FRAME_FIELDS (sizeof frame_fields / sizeof frame_fields[0])

static const struct out_field diag_fields[] = {
    { "time", "s", "simulated time", 0, 0 },
    { "step", "1", "time step count", 1, 0 },
    { "dt", "s", "time step", 0, 0 },
    { "ekin", "J m-1", "kinetic energy of water and soil per unit depth", 0, 0 },
    { "max_rho_err", "1", "maximum relative density deviation", 0, 0 },
    { "max_speed", "m s-1", "maximum speed of water and soil particles", 0, 0 },
    { "n_particles", "1", "number of particles", 1, 0 },
};
#define N_DIAG (sizeof diag_fields / sizeof diag_fields[0])

/* Time series of each rigid body (sph_body_state), a row per frame. */
static const struct out_field body_fields[] = {
    { "fx", "N m-1", "x contact force of the soil on the body per unit depth", 0, 0 },
    { "fy", "N m-1", "y contact force of the soil on the body per unit depth", 0, 0 },
    { "pressure", "Pa", "mean contact pressure fy / width (compression positive)", 0, 0 },
    { "ux", "m", "x displacement of the body", 0, 0 },
    { "uy", "m", "y displacement of the body", 0, 0 },
};
#define N_BODY_FIELDS (sizeof body_fields / sizeof body_fields[0])

struct sph_output {
    hid_t file;
    char path[1024], part[1040], xdmf[1040], h5name[1024];
    long nframes, cap;
    double *times;
    long *counts;
    hid_t diag[N_DIAG];
    hid_t *body_ds;          /* n_bodies x N_BODY_FIELDS datasets (NULL without bodies) */
    int n_bodies;
    hid_t probe[PROBE_NQ];   /* /probes/<q>, frames x probes (0 without probes) */
    hid_t gauge;             /* /gauges/level, frames x gauges (0 without gauges) */
    int wanted[N_FRAME_FIELDS];
};

static void set_paths(struct sph_output *o, const char *path);

/* Mark the requested fields; x, y, type, id are always written. Returns the unknown one. */
static const char *select_fields(struct sph_output *o, const char *fields, int soil, int seep)
{
    static char bad[64];
    for (size_t q = 0; q < N_FRAME_FIELDS; q++) {
        const char *nm = frame_fields[q].name;
        o->wanted[q] = !fields || !*fields || !strcmp(nm, "x") || !strcmp(nm, "y") || !strcmp(nm, "type") ||
                       !strcmp(nm, "id");
        if ((frame_fields[q].soil == 1 && !soil) || (frame_fields[q].soil == 2 && !seep)) o->wanted[q] = 0;
    }
    if (!fields) return NULL;
    const char *c = fields;
    while (*c) {
        while (*c == ' ' || *c == ',') c++;
        size_t len = strcspn(c, " ,");
        if (!len) break;
        size_t q = 0;
        for (; q < N_FRAME_FIELDS; q++)
            if (strlen(frame_fields[q].name) == len && !strncmp(frame_fields[q].name, c, len)) break;
        if (q == N_FRAME_FIELDS || (frame_fields[q].soil == 1 && !soil) || (frame_fields[q].soil == 2 && !seep)) {
            snprintf(bad, sizeof bad, "%.*s", (int)(len < 60 ? len : 60), c);
            return bad;
        }
        o->wanted[q] = 1;
        c += len;
    }
    return NULL;
}

static int write_str_attr(hid_t loc, const char *name, const char *value)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, strlen(value) + 1);
    H5Tset_cset(t, H5T_CSET_UTF8);
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(loc, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
    herr_t st = a < 0 ? -1 : H5Awrite(a, t, value);
    if (a >= 0) H5Aclose(a);
    H5Sclose(sp);
    H5Tclose(t);
    return st < 0 ? -1 : 0;
}

static int write_num_attr(hid_t loc, const char *name, hid_t type, const void *v, hsize_t n)
{
    hid_t sp = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL);
    hid_t a = H5Acreate2(loc, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
    herr_t st = a < 0 ? -1 : H5Awrite(a, type, v);
    if (a >= 0) H5Aclose(a);
    H5Sclose(sp);
    return st < 0 ? -1 : 0;
}

static int label(hid_t ds, const struct out_field *f)
{
    return write_str_attr(ds, "units", f->units) | write_str_attr(ds, "long_name", f->long_name);
}

/* Every member of struct sph_params (one row each in params_table.h), in declaration order, as a
 * root attribute of the same name: a scalar, or a 1-D array of n values for an array member.
 * All are written whatever the scene, so a file records every parameter its result depends on
 * (tests/core/test_output_params.py). */
struct param_attr { const char *name; size_t off; int is_int; hsize_t n; };
#define IS_INT_int 1
#define IS_INT_double 0
#define SPH_PARAM(type, name, n, def, unit, doc) { #name, offsetof(struct sph_params, name), IS_INT_##type, n },
static const struct param_attr param_attrs[] = {
#include "params_table.h"
};
#undef SPH_PARAM
#undef IS_INT_int
#undef IS_INT_double
#define N_PARAM_ATTRS (sizeof param_attrs / sizeof param_attrs[0])

static int write_params(hid_t file, const struct sph_params *p)
{
    int rc = 0;
    for (size_t k = 0; k < N_PARAM_ATTRS && !rc; k++) {
        const struct param_attr *a = &param_attrs[k];
        const char *v = (const char *)p + a->off;
        rc = write_num_attr(file, a->name, a->is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE, v, a->n);
    }
    return rc;
}

static hid_t make_diag(hid_t grp, const struct out_field *f)
{
    hsize_t dim = 0, maxdim = H5S_UNLIMITED, chunk = 256;
    hid_t sp = H5Screate_simple(1, &dim, &maxdim);
    hid_t pl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(pl, 1, &chunk);
    hid_t ds = H5Dcreate2(grp, f->name, f->is_int ? H5T_NATIVE_LONG : H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, pl,
                          H5P_DEFAULT);
    H5Pclose(pl);
    H5Sclose(sp);
    if (ds >= 0) label(ds, f);
    return ds;
}

static void close_body_series(struct sph_output *o)
{
    for (long k = 0; k < (long)o->n_bodies * (long)N_BODY_FIELDS; k++)
        if (o->body_ds[k] > 0) H5Dclose(o->body_ds[k]);
    free(o->body_ds);
    o->body_ds = NULL;
    o->n_bodies = 0;
}

static int write_dataset(hid_t grp, const struct out_field *f, const void *data, hsize_t n);

/* /probes: positions x, y [m] and one extendible (frame x probe) dataset per quantity. */
static int make_probes(hid_t file, const struct sim *s, hid_t *ds)
{
    hid_t g = H5Gcreate2(file, "probes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return -1;
    int rc = 0;
    hsize_t np = (hsize_t)s->n_probe;
    double *xy[2] = { malloc(np * sizeof(double)), malloc(np * sizeof(double)) };
    for (int a = 0; a < 2 && xy[0] && xy[1]; a++) {
        for (hsize_t k = 0; k < np; k++) xy[a][k] = s->probe_xy[2 * k + a];
        struct out_field f = { a ? "y" : "x", "m", a ? "probe y position" : "probe x position", 0, 0 };
        rc |= write_dataset(g, &f, xy[a], np);
    }
    if (!xy[0] || !xy[1]) rc = -1;
    free(xy[0]);
    free(xy[1]);
    hsize_t dim[2] = { 0, np }, maxdim[2] = { H5S_UNLIMITED, np }, chunk[2] = { 64, np };
    for (int q = 0; q < PROBE_NQ && !rc; q++) {
        hid_t sp = H5Screate_simple(2, dim, maxdim), pl = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_chunk(pl, 2, chunk);
        ds[q] = H5Dcreate2(g, probe_names[q], H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, pl, H5P_DEFAULT);
        H5Pclose(pl);
        H5Sclose(sp);
        struct out_field f = { probe_names[q], probe_units[q], probe_long_names[q], 0, 0 };
        rc |= ds[q] < 0 ? -1 : label(ds[q], &f);
    }
    if (!rc) rc = write_str_attr(g, "sampling", s->probe_acc
                                 ? "time mean over the steps since the previous frame (the first frame: its instant)"
                                 : "instantaneous, at the frame time");
    H5Gclose(g);
    return rc;
}

/* Row `row` of every probe dataset: the probes' values now, or with time averaging on their
 * time means since the last frame (probes_record). */
static int append_probes(const struct sim *s, struct sph_output *o, long row)
{
    hsize_t np = (hsize_t)s->n_probe, size[2] = { (hsize_t)row + 1, np }, start[2] = { (hsize_t)row, 0 };
    hsize_t count[2] = { 1, np };
    double *v = malloc(np * PROBE_NQ * sizeof *v), *row_q = malloc(np * sizeof *row_q);
    int rc = v && row_q ? 0 : -1;
    for (hsize_t k = 0; k < np && !rc; k++) probes_record(s, (int)k, v + k * PROBE_NQ);
    for (int q = 0; q < PROBE_NQ && !rc; q++) {
        for (hsize_t k = 0; k < np; k++) row_q[k] = v[k * PROBE_NQ + q];
        if (H5Dset_extent(o->probe[q], size) < 0) { rc = -1; break; }
        hid_t fs = H5Dget_space(o->probe[q]), ms = H5Screate_simple(2, count, NULL);
        H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
        if (H5Dwrite(o->probe[q], H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, row_q) < 0) rc = -1;
        H5Sclose(ms);
        H5Sclose(fs);
    }
    free(v);
    free(row_q);
    return rc;
}

/* /gauges: lines x, y_lo, y_hi [m] and the extendible (frame x gauge) level [m]. */
static int make_gauges(hid_t file, const struct sim *s, hid_t *ds)
{
    hid_t g = H5Gcreate2(file, "gauges", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return -1;
    int rc = 0;
    hsize_t ng = (hsize_t)s->n_gauge;
    double *v = malloc(ng * sizeof *v);
    static const struct out_field line[3] = {
        { "x", "m", "gauge x position", 0, 0 }, { "y_lo", "m", "gauge line bottom", 0, 0 },
        { "y_hi", "m", "gauge line top", 0, 0 } };
    for (int a = 0; a < 3 && v; a++) {
        for (hsize_t k = 0; k < ng; k++) v[k] = s->gauge_xyy[3 * k + a];
        rc |= write_dataset(g, &line[a], v, ng);
    }
    if (!v) rc = -1;
    free(v);
    hsize_t dim[2] = { 0, ng }, maxdim[2] = { H5S_UNLIMITED, ng }, chunk[2] = { 64, ng };
    if (!rc) {
        hid_t sp = H5Screate_simple(2, dim, maxdim), pl = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_chunk(pl, 2, chunk);
        *ds = H5Dcreate2(g, "level", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, pl, H5P_DEFAULT);
        H5Pclose(pl);
        H5Sclose(sp);
        struct out_field f = { "level", "m", "water level", 0, 0 };
        rc = *ds < 0 ? -1 : label(*ds, &f);
    }
    H5Gclose(g);
    return rc;
}

/* Row `row` of /gauges/level: the gauges' levels now. */
static int append_gauges(const struct sim *s, struct sph_output *o, long row)
{
    hsize_t ng = (hsize_t)s->n_gauge, size[2] = { (hsize_t)row + 1, ng }, start[2] = { (hsize_t)row, 0 };
    hsize_t count[2] = { 1, ng };
    double *v = malloc(ng * sizeof *v);
    if (!v) return -1;
    for (hsize_t k = 0; k < ng; k++) v[k] = gauges_level(s, (int)k);
    int rc = H5Dset_extent(o->gauge, size) < 0 ? -1 : 0;
    if (!rc) {
        hid_t fs = H5Dget_space(o->gauge), ms = H5Screate_simple(2, count, NULL);
        H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
        if (H5Dwrite(o->gauge, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, v) < 0) rc = -1;
        H5Sclose(ms);
        H5Sclose(fs);
    }
    free(v);
    return rc;
}

static void free_output(struct sph_output *o)
{
    if (!o) return;
    close_body_series(o);
    for (size_t k = 0; k < N_DIAG; k++)
        if (o->diag[k] > 0) H5Dclose(o->diag[k]);
    for (int q = 0; q < PROBE_NQ; q++)
        if (o->probe[q] > 0) H5Dclose(o->probe[q]);
    if (o->gauge > 0) H5Dclose(o->gauge);
    if (o->file > 0) H5Fclose(o->file);
    free(o->times);
    free(o->counts);
    free(o);
}

/* /bodies/<name>: one group per rigid body with its time series and attributes. */
static int open_body_series(struct sim *s, struct sph_output *o)
{
    const int nb = s->par.n_bodies;
    o->body_ds = calloc((size_t)nb * N_BODY_FIELDS, sizeof *o->body_ds);
    if (!o->body_ds) return -1;
    o->n_bodies = nb;
    hid_t g = H5Gcreate2(o->file, "bodies", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return -1;
    int rc = 0;
    for (int k = 0; k < nb && !rc; k++) {
        const struct rigid_body *b = &s->bodies[k];
        hid_t bg = H5Gcreate2(g, b->name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (bg < 0) { rc = -1; break; }
        double v[2] = { b->vx, b->vy };
        int number = k + 1;
        rc |= write_num_attr(bg, "number", H5T_NATIVE_INT, &number, 1);
        rc |= write_num_attr(bg, "width", H5T_NATIVE_DOUBLE, &b->width, 1);
        rc |= write_num_attr(bg, "velocity", H5T_NATIVE_DOUBLE, v, 2);
        for (size_t q = 0; q < N_BODY_FIELDS && !rc; q++) {
            hid_t ds = make_diag(bg, &body_fields[q]);
            o->body_ds[k * N_BODY_FIELDS + q] = ds;
            if (ds < 0) rc = -1;
        }
        H5Gclose(bg);
    }
    H5Gclose(g);
    return rc;
}

/* The checks and set-up shared by sph_output_open and sph_output_resume: a prepared scene, no
 * output open, a usable path, known fields; *out is the new output (its paths not set yet). */
static int output_new(struct sim *s, const char *fn, const char *path, const char *fields, struct sph_output **out)
{
    if (!s->prepared) return sim_error(s, SPH_ESTATE, "%s: call sph_prepare first", fn);
    if (s->out) return sim_error(s, SPH_ESTATE, "%s: an output is already open", fn);
    if (!path || strlen(path) == 0 || strlen(path) > 1000)
        return sim_error(s, SPH_EINVAL, "%s: output path is empty or longer than 1000 characters", fn);
    /* no HDF5 clean-up at process exit: a file whose close failed (a full disk) stays open in
     * the library, and flushing it again at exit crashes; the run has reported its error and
     * keeps what it wrote (a no-op once the library is initialised) */
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    struct sph_output *o = calloc(1, sizeof *o);
    if (!o) return sim_error(s, SPH_ENOMEM, "%s: out of memory", fn);
    const char *bad = select_fields(o, fields, s->par.soil, s->seep != NULL);
    if (bad) {
        free(o);
        return sim_error(s, SPH_EINVAL, "%s: unknown output field '%s'%s", fn, bad,
                         s->par.soil ? " (porosity exists only in seepage scenes)"
                                     : " (soil fields exist only in scenes with soil)");
    }
    *out = o;
    return 0;
}

int sph_output_open(struct sim *s, const char *path, const char *config_yaml, const char *fields)
{
    const char *fn = "sph_output_open";
    struct sph_output *o = NULL;
    int rc0 = output_new(s, fn, path, fields, &o);
    if (rc0) return rc0;
    set_paths(o, path);
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    /* v1.8 format: the newest one marks the file 'open for writing' in its superblock, and a
     * killed writer never clears the mark, so readers would refuse every finished frame */
    H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V18);
    /* a new file (O_EXCL) in place of whatever is at PATH.part: a symbolic link planted there
     * is removed, never followed, and its target is never truncated */
    o->file = file_unlink_stale(o->part) ? -1 : H5Fcreate(o->part, H5F_ACC_EXCL, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (o->file < 0) {
        free_output(o);
        return sim_error(s, SPH_EIO, "%s: cannot create '%s.part'", fn, path);
    }
    int rc = write_str_attr(o->file, "source", "scoursph SPH engine");
    rc |= write_str_attr(o->file, "config", config_yaml ? config_yaml : "");
    rc |= write_params(o->file, &s->par);
    hid_t g = H5Gcreate2(o->file, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    hid_t d = H5Gcreate2(o->file, "diagnostics", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (size_t k = 0; k < N_DIAG && d >= 0; k++) {
        o->diag[k] = make_diag(d, &diag_fields[k]);
        if (o->diag[k] < 0) rc = -1;
    }
    if (g >= 0) H5Gclose(g);
    if (d >= 0) H5Gclose(d);
    if (!rc && s->par.n_bodies > 0) rc = open_body_series(s, o);
    if (!rc && s->n_probe > 0) rc = make_probes(o->file, s, o->probe);
    if (!rc && s->n_gauge > 0) rc = make_gauges(o->file, s, &o->gauge);
    if (rc || g < 0 || d < 0) {
        remove(o->part);
        free_output(o);
        return sim_error(s, SPH_EIO, "%s: cannot write the header of '%s.part'", fn, path);
    }
    s->out = o;
    return 0;
}

/* Set the XDMF paths and the file name of an output at `path`. */
static void set_paths(struct sph_output *o, const char *path)
{
    snprintf(o->path, sizeof o->path, "%s", path);
    snprintf(o->part, sizeof o->part, "%s.part", path);
    snprintf(o->xdmf, sizeof o->xdmf, "%s", path);
    char *dot = strrchr(o->xdmf, '.'), *slash = strrchr(o->xdmf, '/');
    if (dot && (!slash || dot > slash)) *dot = '\0';
    strcat(o->xdmf, ".xdmf");
    snprintf(o->h5name, sizeof o->h5name, "%s", slash ? strrchr(path, '/') + 1 : path);
}

static int remember_frame(struct sph_output *o, double t, long n);
static int write_xdmf(const struct sph_output *o, int closed);

/* Reopen the body and probe series of an output being continued (sph_output_resume). */
static int reopen_series(struct sim *s, struct sph_output *o)
{
    char name[256];
    int rc = 0;
    if (s->par.n_bodies > 0) {
        o->body_ds = calloc((size_t)s->par.n_bodies * N_BODY_FIELDS, sizeof *o->body_ds);
        if (!o->body_ds) return -1;
        o->n_bodies = s->par.n_bodies;
        for (int k = 0; k < s->par.n_bodies && !rc; k++)
            for (size_t f = 0; f < N_BODY_FIELDS && !rc; f++) {
                snprintf(name, sizeof name, "bodies/%s/%s", s->bodies[k].name, body_fields[f].name);
                hid_t ds = H5Dopen2(o->file, name, H5P_DEFAULT);
                o->body_ds[(size_t)k * N_BODY_FIELDS + f] = ds;
                if (ds < 0) rc = -1;
            }
    }
    for (int q = 0; q < PROBE_NQ && s->n_probe > 0 && !rc; q++) {
        snprintf(name, sizeof name, "probes/%s", probe_names[q]);
        o->probe[q] = H5Dopen2(o->file, name, H5P_DEFAULT);
        if (o->probe[q] < 0) rc = -1;
    }
    if (s->n_gauge > 0 && !rc) {
        o->gauge = H5Dopen2(o->file, "gauges/level", H5P_DEFAULT);
        if (o->gauge < 0) rc = -1;
    }
    return rc;
}

/* Cut an extendible series (1-D, or 2-D frame x item) back to `rows` rows. */
static int cut_rows(hid_t ds, hsize_t rows)
{
    hid_t sp = H5Dget_space(ds);
    hsize_t dim[2] = { 0, 0 };
    int nd = H5Sget_simple_extent_dims(sp, dim, NULL);
    H5Sclose(sp);
    if (nd < 1) return -1;
    dim[0] = rows;
    return H5Dset_extent(ds, dim) < 0 ? -1 : 0;
}

/* Keep the frames of steps <= step (remembered for the XDMF), delete the later ones, cut the
 * diagnostics and the body, probe and gauge series to the same rows.  Frames are named 000000,
 * 000001, ... in order. */
static int truncate_frames(struct sph_output *o, long step)
{
    hid_t g = H5Gopen2(o->file, "frames", H5P_DEFAULT);
    if (g < 0) return -1;
    hsize_t nlinks = 0;
    H5G_info_t info;
    int rc = H5Gget_info(g, &info) < 0 ? -1 : 0;
    if (!rc) nlinks = info.nlinks;
    for (hsize_t k = 0; k < nlinks && !rc; k++) {
        char name[16];
        snprintf(name, sizeof name, "%06ld", (long)k);
        hid_t fr = H5Gopen2(g, name, H5P_DEFAULT);
        long fstep = -1;
        double t = 0.0;
        hid_t a1 = H5Aopen(fr, "step", H5P_DEFAULT), a2 = H5Aopen(fr, "time", H5P_DEFAULT);
        int ok = fr >= 0 && a1 >= 0 && a2 >= 0 && H5Aread(a1, H5T_NATIVE_LONG, &fstep) >= 0 &&
                 H5Aread(a2, H5T_NATIVE_DOUBLE, &t) >= 0;
        hid_t ds = ok ? H5Dopen2(fr, "x", H5P_DEFAULT) : -1;
        hssize_t n = ds >= 0 ? H5Sget_simple_extent_npoints(H5Dget_space(ds)) : -1;
        if (ds >= 0) H5Dclose(ds);
        if (a1 >= 0) H5Aclose(a1);
        if (a2 >= 0) H5Aclose(a2);
        if (fr >= 0) H5Gclose(fr);
        if (ok && n >= 0 && fstep <= step && (long)k == o->nframes) rc = remember_frame(o, t, (long)n);
        else if (H5Ldelete(g, name, H5P_DEFAULT) < 0) rc = -1;
    }
    H5Gclose(g);
    hsize_t rows = (hsize_t)o->nframes;
    for (size_t k = 0; k < N_DIAG && !rc; k++)
        if (H5Dset_extent(o->diag[k], &rows) < 0) rc = -1;
    for (long k = 0; k < (long)o->n_bodies * (long)N_BODY_FIELDS && !rc; k++) rc = cut_rows(o->body_ds[k], rows);
    for (int q = 0; q < PROBE_NQ && !rc; q++)
        if (o->probe[q] > 0) rc = cut_rows(o->probe[q], rows);
    if (!rc && o->gauge > 0) rc = cut_rows(o->gauge, rows);
    return rc;
}

int sph_output_resume(struct sim *s, const char *path, const char *fields)
{
    const char *fn = "sph_output_resume";
    if (!s->prepared) return sim_error(s, SPH_ESTATE, "%s: call sph_prepare (and sph_checkpoint_read) first", fn);
    struct sph_output *o = NULL;
    int rc0 = output_new(s, fn, path, fields, &o);
    if (rc0) return rc0;
    set_paths(o, path);
    /* only the regular file a run left, not the target of a link planted at its name */
    o->file = file_is_regular(o->part) ? H5Fopen(o->part, H5F_ACC_RDWR, H5P_DEFAULT) : -1;
    if (o->file < 0) {
        free_output(o);
        return sim_error(s, SPH_EIO, "%s: cannot reopen '%s' for appending", fn, o->part);
    }
    int rc = 0;
    for (size_t k = 0; k < N_DIAG && !rc; k++) {
        char name[64];
        snprintf(name, sizeof name, "diagnostics/%s", diag_fields[k].name);
        o->diag[k] = H5Dopen2(o->file, name, H5P_DEFAULT);
        if (o->diag[k] < 0) rc = -1;
    }
    if (!rc) rc = reopen_series(s, o);
    if (!rc) rc = truncate_frames(o, s->step);
    if (!rc && H5Fflush(o->file, H5F_SCOPE_GLOBAL) < 0) rc = -1;
    if (!rc) rc = write_xdmf(o, 0);
    if (rc) {
        free_output(o);
        return sim_error(s, SPH_EIO, "%s: '%s' is not an scoursph output that can be continued", fn, o->part);
    }
    s->out = o;
    return 0;
}

static int write_dataset(hid_t grp, const struct out_field *f, const void *data, hsize_t n)
{
    hid_t sp = H5Screate_simple(1, &n, NULL);
    hid_t t = f->is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
    hid_t ds = H5Dcreate2(grp, f->name, t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int rc = ds < 0 ? -1 : 0;
    if (!rc && n > 0 && H5Dwrite(ds, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) rc = -1;
    if (!rc) rc = label(ds, f);
    if (ds >= 0) H5Dclose(ds);
    H5Sclose(sp);
    return rc;
}

static int append_diag(hid_t ds, const struct out_field *f, long row, double v)
{
    hsize_t newsize = (hsize_t)row + 1, start = (hsize_t)row, one = 1;
    if (H5Dset_extent(ds, &newsize) < 0) return -1;
    hid_t fs = H5Dget_space(ds);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, NULL, &one, NULL);
    hid_t ms = H5Screate_simple(1, &one, NULL);
    herr_t st;
    if (f->is_int) { long lv = (long)v; st = H5Dwrite(ds, H5T_NATIVE_LONG, ms, fs, H5P_DEFAULT, &lv); }
    else st = H5Dwrite(ds, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, &v);
    H5Sclose(ms);
    H5Sclose(fs);
    return st < 0 ? -1 : 0;
}

/* Rewrite the XDMF sidecar listing every frame written so far (temporary file created anew,
 * never through a symbolic link (file_create.c), then renamed over the sidecar). It
 * names the .part file while the run goes on (so a killed run opens as it is) and the final
 * file once closed. */
static int write_xdmf(const struct sph_output *o, int closed)
{
    char h5ref[1040];
    snprintf(h5ref, sizeof h5ref, "%s%s", o->h5name, closed ? "" : ".part");
    char tmp[1100];
    snprintf(tmp, sizeof tmp, "%s.tmp", o->xdmf);
    FILE *f = file_create_new(tmp);
    if (!f) return -1;
    fprintf(f, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
               "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
    for (long k = 0; k < o->nframes; k++) {
        long n = o->counts[k];
        fprintf(f, "   <Grid Name=\"frame%06ld\" GridType=\"Uniform\">\n", k);
        fprintf(f, "    <Time Value=\"%.17g\"/>\n", o->times[k]);
        fprintf(f, "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%ld\"/>\n", n);
        fprintf(f, "    <Geometry GeometryType=\"X_Y\">\n");
        for (int c = 0; c < 2; c++)
            fprintf(f, "     <DataItem Dimensions=\"%ld\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                       "%s:/frames/%06ld/%s</DataItem>\n", n, h5ref, k, c ? "y" : "x");
        fprintf(f, "    </Geometry>\n");
        for (size_t q = 2; q < N_FRAME_FIELDS; q++) {
            const struct out_field *fd = &frame_fields[q];
            if (!o->wanted[q]) continue;
            fprintf(f, "    <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n"
                       "     <DataItem Dimensions=\"%ld\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">"
                       "%s:/frames/%06ld/%s</DataItem>\n    </Attribute>\n",
                    fd->name, n, fd->is_int ? "Int" : "Float", fd->is_int ? 4 : 8, h5ref, k, fd->name);
        }
        fprintf(f, "   </Grid>\n");
    }
    fprintf(f, "  </Grid>\n </Domain>\n</Xdmf>\n");
    int bad = ferror(f);
    bad |= fclose(f);
    if (bad) { remove(tmp); return -1; }
    return rename(tmp, o->xdmf) ? -1 : 0;
}

/* One row of every body's time series: the state at this frame (sph_body_state). */
static int append_body_rows(struct sim *s, struct sph_output *o)
{
    int rc = 0;
    for (int k = 0; k < o->n_bodies && !rc; k++) {
        struct sph_body_state b;
        if (sph_body_state(s, k + 1, &b)) return -1;
        double row[N_BODY_FIELDS] = { b.fx, b.fy, b.pressure, b.ux, b.uy };
        for (size_t q = 0; q < N_BODY_FIELDS && !rc; q++)
            rc = append_diag(o->body_ds[k * N_BODY_FIELDS + q], &body_fields[q], o->nframes, row[q]);
    }
    return rc;
}

static int remember_frame(struct sph_output *o, double t, long n)
{
    if (o->nframes == o->cap) {
        long cap = o->cap ? 2 * o->cap : 64;
        double *tt = realloc(o->times, (size_t)cap * sizeof *tt);
        if (!tt) return -1;
        o->times = tt;
        long *cc = realloc(o->counts, (size_t)cap * sizeof *cc);
        if (!cc) return -1;
        o->counts = cc;
        o->cap = cap;
    }
    o->times[o->nframes] = t;
    o->counts[o->nframes] = n;
    o->nframes++;
    return 0;
}

static int write_frame_group(struct sim *s, struct sph_output *o)
{
    char name[64];
    snprintf(name, sizeof name, "frames/%06ld", o->nframes);
    hid_t g = H5Gcreate2(o->file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return -1;
    int rc = write_num_attr(g, "time", H5T_NATIVE_DOUBLE, &s->t, 1);
    rc |= write_num_attr(g, "step", H5T_NATIVE_LONG, &s->step, 1);
    const void *data[N_FRAME_FIELDS] = { s->x, s->y, s->vx, s->vy, s->rho, s->p, s->type, s->id,
                                         s->sxx, s->syy, s->szz, s->sxy, s->gamma_max, s->porosity };
    for (size_t q = 0; q < N_FRAME_FIELDS && !rc; q++)
        if (o->wanted[q]) rc = write_dataset(g, &frame_fields[q], data[q], (hsize_t)s->n);
    H5Gclose(g);
    return rc;
}

int output_hdf5_write_frame(struct sim *s)
{
    struct sph_output *o = s->out;
    if (!o) return sim_error(s, SPH_ESTATE, "sph_output_frame: no output is open");
    struct sph_diag d;
    sph_diagnostics(s, &d);
    double row[N_DIAG] = { d.time, (double)d.step, d.dt, d.ekin, d.max_rho_err, d.max_speed, (double)d.n_particles };
    int rc = write_frame_group(s, o);
    for (size_t k = 0; k < N_DIAG && !rc; k++) rc = append_diag(o->diag[k], &diag_fields[k], o->nframes, row[k]);
    if (!rc) rc = append_body_rows(s, o);
    if (!rc && s->n_probe > 0) rc = append_probes(s, o, o->nframes);
    if (!rc) probes_reset_mean(s);
    if (!rc && s->n_gauge > 0) rc = append_gauges(s, o, o->nframes);
    if (!rc) rc = remember_frame(o, s->t, s->n);
    if (!rc && H5Fflush(o->file, H5F_SCOPE_GLOBAL) < 0) rc = -1;
    if (!rc) rc = write_xdmf(o, 0);
    if (rc) return sim_error(s, SPH_EIO, "sph_output_frame: writing frame %ld of '%s' failed", o->nframes, o->part);
    return 0;
}

int sph_output_close(struct sim *s, const char *status)
{
    struct sph_output *o = s->out;
    if (!o) return sim_error(s, SPH_ESTATE, "sph_output_close: no output is open");
    s->out = NULL;
    write_str_attr(o->file, "status", status ? status : "completed");
    for (size_t k = 0; k < N_DIAG; k++) { H5Dclose(o->diag[k]); o->diag[k] = 0; }
    close_body_series(o);
    for (int q = 0; q < PROBE_NQ; q++)
        if (o->probe[q] > 0) { H5Dclose(o->probe[q]); o->probe[q] = 0; }
    if (o->gauge > 0) { H5Dclose(o->gauge); o->gauge = 0; }
    herr_t st = H5Fclose(o->file);
    o->file = 0;
    int rc = 0;
    if (st < 0) rc = sim_error(s, SPH_EIO, "sph_output_close: closing '%s' failed", o->part);
    else if (rename(o->part, o->path))
        rc = sim_error(s, SPH_EIO, "sph_output_close: cannot rename '%s' to '%s'", o->part, o->path);
    else if (write_xdmf(o, 1))
        rc = sim_error(s, SPH_EIO, "sph_output_close: cannot rewrite the XDMF sidecar '%s'", o->xdmf);
    free_output(o);
    return rc;
}

int sph_output_detach(struct sim *s)
{
    if (!s->out) return sim_error(s, SPH_ESTATE, "sph_output_detach: no output is open");
    output_hdf5_abort(s);
    return 0;
}

void output_hdf5_abort(struct sim *s)
{
    free_output(s->out);
    s->out = NULL;
}
