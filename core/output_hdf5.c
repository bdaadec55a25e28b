/*
 * output_hdf5.c -- the HDF5 output of a run: PATH (one file), with an XDMF sidecar (PATH with
 * .xdmf) listing the frames for ParaView.
 *
 * Layout of PATH:
 *   /                      attributes: source, config (resolved YAML), status, every sph_params
 *                          member under its own name (write_params)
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
 * Each dataset carries `units` (UDUNITS) and `long_name`.
 *
 * While the run goes on, nothing is written to PATH: the header (root attributes, probes,
 * gauges, bodies without their series) and each frame (its group and its row of every series)
 * go to files of their own in the frames folder (PATH without its extension, with .frames;
 * output_folder.c), each written whole and renamed into place, never changed after; the XDMF
 * sidecar, rewritten atomically after every frame, points into them.  A run killed at any
 * point keeps every finished frame readable there.  Closing combines the folder into PATH and
 * removes it.  A resumed run (checkpoint.c) drops the frame files after its checkpoint and
 * writes on.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <hdf5.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sim.h"
#include "file_create.h"
#include "h5_file.h"
#include "output_folder.h"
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
    char path[1024];                 /* the output file, written on close */
    char dir[1040], dirname[1040];   /* the frames folder, and its name (for the XDMF) */
    char xdmf[1040], h5name[1024];   /* the XDMF sidecar, the output file's name */
    long nframes, cap;
    double *times;                   /* time and particle count of each frame (for the XDMF) */
    long *counts;
    int wanted[N_FRAME_FIELDS];
};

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

static int label(hid_t ds, const struct out_field *f)
{
    return h5_str_attr(ds, "units", f->units) | h5_str_attr(ds, "long_name", f->long_name);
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
        rc = h5_num_attr(file, a->name, a->is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE, v, a->n);
    }
    return rc;
}

/* A labelled dataset of rank 1 (n values) or 2 (1 x n: one row of a frame x item series). */
static int write_dataset_rank(hid_t grp, const struct out_field *f, hid_t type, const void *data, int rank,
                              hsize_t n)
{
    hsize_t dim[2] = { rank == 2 ? 1 : n, n };
    hid_t sp = H5Screate_simple(rank, dim, NULL);
    hid_t ds = H5Dcreate2(grp, f->name, type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int rc = ds < 0 ? -1 : 0;
    if (!rc && n > 0 && H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) rc = -1;
    if (!rc) rc = label(ds, f);
    if (ds >= 0) H5Dclose(ds);
    H5Sclose(sp);
    return rc;
}

static int write_dataset(hid_t grp, const struct out_field *f, const void *data, hsize_t n)
{
    return write_dataset_rank(grp, f, f->is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE, data, 1, n);
}

/* A group at `name` (created with the groups above it), or -1. */
static hid_t make_group(hid_t loc, const char *name)
{
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t g = H5Gcreate2(loc, name, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    H5Pclose(lcpl);
    return g;
}

/* ------------------------------------------------------------------ the header file */

/* /probes/x, y [m] and how the probe series are sampled. */
static int header_probes(hid_t file, const struct sim *s)
{
    hid_t g = H5Gcreate2(file, "probes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return -1;
    hsize_t np = (hsize_t)s->n_probe;
    double *v = malloc(np * sizeof *v);
    int rc = v ? 0 : -1;
    for (int a = 0; a < 2 && !rc; a++) {
        for (hsize_t k = 0; k < np; k++) v[k] = s->probe_xy[2 * k + a];
        struct out_field f = { a ? "y" : "x", "m", a ? "probe y position" : "probe x position", 0, 0 };
        rc = write_dataset(g, &f, v, np);
    }
    free(v);
    if (!rc) rc = h5_str_attr(g, "sampling", s->probe_acc
                              ? "time mean over the steps since the previous frame (the first frame: its instant)"
                              : "instantaneous, at the frame time");
    H5Gclose(g);
    return rc;
}

/* /gauges/x, y_lo, y_hi [m]: the gauges' lines. */
static int header_gauges(hid_t file, const struct sim *s)
{
    hid_t g = H5Gcreate2(file, "gauges", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return -1;
    hsize_t ng = (hsize_t)s->n_gauge;
    double *v = malloc(ng * sizeof *v);
    static const struct out_field line[3] = {
        { "x", "m", "gauge x position", 0, 0 }, { "y_lo", "m", "gauge line bottom", 0, 0 },
        { "y_hi", "m", "gauge line top", 0, 0 } };
    int rc = v ? 0 : -1;
    for (int a = 0; a < 3 && !rc; a++) {
        for (hsize_t k = 0; k < ng; k++) v[k] = s->gauge_xyy[3 * k + a];
        rc = write_dataset(g, &line[a], v, ng);
    }
    free(v);
    H5Gclose(g);
    return rc;
}

/* /bodies/<name>: one group per rigid body with its number, width and velocity. */
static int header_bodies(hid_t file, const struct sim *s)
{
    hid_t g = H5Gcreate2(file, "bodies", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return -1;
    int rc = 0;
    for (int k = 0; k < s->par.n_bodies && !rc; k++) {
        const struct rigid_body *b = &s->bodies[k];
        hid_t bg = H5Gcreate2(g, b->name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (bg < 0) { rc = -1; break; }
        double v[2] = { b->vx, b->vy };
        int number = k + 1;
        rc |= h5_num_attr(bg, "number", H5T_NATIVE_INT, &number, 1);
        rc |= h5_num_attr(bg, "width", H5T_NATIVE_DOUBLE, &b->width, 1);
        rc |= h5_num_attr(bg, "velocity", H5T_NATIVE_DOUBLE, v, 2);
        H5Gclose(bg);
    }
    H5Gclose(g);
    return rc;
}

/* The frames folder's header: what PATH holds besides the frames and the series. */
static int write_header(const struct sim *s, const struct sph_output *o, const char *config_yaml)
{
    char path[1400], tmp[1500];
    if (output_folder_file(path, sizeof path, o->dir, -1)) return -1;
    hid_t f = h5_file_begin(path, tmp, sizeof tmp);
    if (f < 0) return -1;
    int rc = h5_str_attr(f, "source", "scoursph SPH engine");
    rc |= h5_str_attr(f, "config", config_yaml ? config_yaml : "");
    rc |= write_params(f, &s->par);
    if (!rc && s->n_probe > 0) rc = header_probes(f, s);
    if (!rc && s->n_gauge > 0) rc = header_gauges(f, s);
    if (!rc && s->par.n_bodies > 0) rc = header_bodies(f, s);
    if (rc) {
        h5_file_abandon(f, tmp);
        return -1;
    }
    return h5_file_commit(f, tmp, path);
}

/* ------------------------------------------------------------------ a frame file */

/* /frames/<k>: the particle fields of the frame. */
static int frame_group(hid_t file, struct sim *s, const struct sph_output *o)
{
    char name[64];
    snprintf(name, sizeof name, "frames/%06ld", o->nframes);
    hid_t g = make_group(file, name);
    if (g < 0) return -1;
    int rc = h5_num_attr(g, "time", H5T_NATIVE_DOUBLE, &s->t, 1);
    rc |= h5_num_attr(g, "step", H5T_NATIVE_LONG, &s->step, 1);
    const void *data[N_FRAME_FIELDS] = { s->x, s->y, s->vx, s->vy, s->rho, s->p, s->type, s->id,
                                         s->sxx, s->syy, s->szz, s->sxy, s->gamma_max, s->porosity };
    for (size_t q = 0; q < N_FRAME_FIELDS && !rc; q++)
        if (o->wanted[q]) rc = write_dataset(g, &frame_fields[q], data[q], (hsize_t)s->n);
    H5Gclose(g);
    return rc;
}

/* One value (a 1-D row) of a series in group g of the frame file. */
static int series_value(hid_t g, const struct out_field *f, double v)
{
    long lv = (long)v;
    return f->is_int ? write_dataset_rank(g, f, H5T_NATIVE_LONG, &lv, 1, 1)
                     : write_dataset_rank(g, f, H5T_NATIVE_DOUBLE, &v, 1, 1);
}

/* The frame's row of the diagnostics. */
static int frame_diagnostics(hid_t file, struct sim *s)
{
    struct sph_diag d;
    sph_diagnostics(s, &d);
    double row[N_DIAG] = { d.time, (double)d.step, d.dt, d.ekin, d.max_rho_err, d.max_speed, (double)d.n_particles };
    hid_t g = H5Gcreate2(file, "diagnostics", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int rc = g < 0 ? -1 : 0;
    for (size_t k = 0; k < N_DIAG && !rc; k++) rc = series_value(g, &diag_fields[k], row[k]);
    if (g >= 0) H5Gclose(g);
    return rc;
}

/* The frame's row of every rigid body's series (sph_body_state). */
static int frame_bodies(hid_t file, struct sim *s)
{
    hid_t g = H5Gcreate2(file, "bodies", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int rc = g < 0 ? -1 : 0;
    for (int k = 0; k < s->par.n_bodies && !rc; k++) {
        struct sph_body_state b;
        hid_t bg = sph_body_state(s, k + 1, &b) ? -1 : H5Gcreate2(g, s->bodies[k].name, H5P_DEFAULT, H5P_DEFAULT,
                                                                   H5P_DEFAULT);
        if (bg < 0) { rc = -1; break; }
        double v[N_BODY_FIELDS] = { b.fx, b.fy, b.pressure, b.ux, b.uy };
        for (size_t q = 0; q < N_BODY_FIELDS && !rc; q++) rc = series_value(bg, &body_fields[q], v[q]);
        H5Gclose(bg);
    }
    if (g >= 0) H5Gclose(g);
    return rc;
}

/* The frame's row (1 x probe) of every probe quantity: the values now, or with time averaging
 * their time means since the last frame (probes_record). */
static int frame_probes(hid_t file, const struct sim *s)
{
    hsize_t np = (hsize_t)s->n_probe;
    double *v = malloc(np * PROBE_NQ * sizeof *v), *row = malloc(np * sizeof *row);
    hid_t g = v && row ? H5Gcreate2(file, "probes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT) : -1;
    int rc = g < 0 ? -1 : 0;
    for (hsize_t k = 0; k < np && !rc; k++) probes_record(s, (int)k, v + k * PROBE_NQ);
    for (int q = 0; q < PROBE_NQ && !rc; q++) {
        for (hsize_t k = 0; k < np; k++) row[k] = v[k * PROBE_NQ + q];
        struct out_field f = { probe_names[q], probe_units[q], probe_long_names[q], 0, 0 };
        rc = write_dataset_rank(g, &f, H5T_NATIVE_DOUBLE, row, 2, np);
    }
    if (g >= 0) H5Gclose(g);
    free(v);
    free(row);
    return rc;
}

/* The frame's row (1 x gauge) of the water levels. */
static int frame_gauges(hid_t file, const struct sim *s)
{
    hsize_t ng = (hsize_t)s->n_gauge;
    double *v = malloc(ng * sizeof *v);
    hid_t g = v ? H5Gcreate2(file, "gauges", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT) : -1;
    int rc = g < 0 ? -1 : 0;
    for (hsize_t k = 0; k < ng && !rc; k++) v[k] = gauges_level(s, (int)k);
    static const struct out_field f = { "level", "m", "water level", 0, 0 };
    if (!rc) rc = write_dataset_rank(g, &f, H5T_NATIVE_DOUBLE, v, 2, ng);
    if (g >= 0) H5Gclose(g);
    free(v);
    return rc;
}

/* Frame o->nframes as its own file in the frames folder. */
static int write_frame_file(struct sim *s, const struct sph_output *o)
{
    char path[1400], tmp[1500];
    if (output_folder_file(path, sizeof path, o->dir, o->nframes)) return -1;
    hid_t f = h5_file_begin(path, tmp, sizeof tmp);
    if (f < 0) return -1;
    int rc = frame_group(f, s, o);
    if (!rc) rc = frame_diagnostics(f, s);
    if (!rc && s->par.n_bodies > 0) rc = frame_bodies(f, s);
    if (!rc && s->n_probe > 0) rc = frame_probes(f, s);
    if (!rc && s->n_gauge > 0) rc = frame_gauges(f, s);
    if (rc) {
        h5_file_abandon(f, tmp);
        return -1;
    }
    return h5_file_commit(f, tmp, path);
}

/* ------------------------------------------------------------------ the XDMF sidecar */

/* Where frame k's dataset `field` lies, as the XDMF names it (relative to the sidecar): in its
 * frame file while the run goes on, in PATH once closed. */
static void xdmf_ref(char *buf, size_t cap, const struct sph_output *o, int closed, long k, const char *field)
{
    if (closed) snprintf(buf, cap, "%s:/frames/%06ld/%s", o->h5name, k, field);
    else snprintf(buf, cap, "%s/%06ld.h5:/frames/%06ld/%s", o->dirname, k, k, field);
}

/* Rewrite the XDMF sidecar listing every frame written so far (temporary file created anew,
 * never through a symbolic link (file_create.c), then renamed over the sidecar). */
static int write_xdmf(const struct sph_output *o, int closed)
{
    char tmp[1100], ref[2200];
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
        for (int c = 0; c < 2; c++) {
            xdmf_ref(ref, sizeof ref, o, closed, k, c ? "y" : "x");
            fprintf(f, "     <DataItem Dimensions=\"%ld\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                       "%s</DataItem>\n", n, ref);
        }
        fprintf(f, "    </Geometry>\n");
        for (size_t q = 2; q < N_FRAME_FIELDS; q++) {
            const struct out_field *fd = &frame_fields[q];
            if (!o->wanted[q]) continue;
            xdmf_ref(ref, sizeof ref, o, closed, k, fd->name);
            fprintf(f, "    <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n"
                       "     <DataItem Dimensions=\"%ld\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">"
                       "%s</DataItem>\n    </Attribute>\n",
                    fd->name, n, fd->is_int ? "Int" : "Float", fd->is_int ? 4 : 8, ref);
        }
        fprintf(f, "   </Grid>\n");
    }
    fprintf(f, "  </Grid>\n </Domain>\n</Xdmf>\n");
    int bad = ferror(f);
    bad |= fclose(f);
    if (bad) { remove(tmp); return -1; }
    return rename(tmp, o->xdmf) ? -1 : 0;
}

/* ------------------------------------------------------------------ the output's life cycle */

static void free_output(struct sph_output *o)
{
    if (!o) return;
    free(o->times);
    free(o->counts);
    free(o);
}

/* Set the paths of an output at `path`: PATH without its extension gives the sidecar
 * (.xdmf) and the frames folder (.frames). */
static void set_paths(struct sph_output *o, const char *path)
{
    char base[1024];
    snprintf(o->path, sizeof o->path, "%s", path);
    snprintf(base, sizeof base, "%s", path);
    char *dot = strrchr(base, '.'), *slash = strrchr(base, '/');
    if (dot && (!slash || dot > slash)) *dot = '\0';
    snprintf(o->xdmf, sizeof o->xdmf, "%s.xdmf", base);
    snprintf(o->dir, sizeof o->dir, "%s.frames", base);
    const char *bs = strrchr(base, '/');
    snprintf(o->dirname, sizeof o->dirname, "%s.frames", bs ? bs + 1 : base);
    snprintf(o->h5name, sizeof o->h5name, "%s", slash ? strrchr(path, '/') + 1 : path);
}

/* Remove the temporary file a combine killed midway left (PATH.tmp). */
static int remove_stale_combine(const struct sph_output *o)
{
    char tmp[1100];
    snprintf(tmp, sizeof tmp, "%s.tmp", o->path);
    return file_unlink_stale(tmp);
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

/* The checks and set-up shared by sph_output_open and sph_output_resume: a prepared scene, no
 * output open, a usable path, known fields; *out is the new output with its paths set. */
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
    set_paths(o, path);
    *out = o;
    return 0;
}

int sph_output_open(struct sim *s, const char *path, const char *config_yaml, const char *fields)
{
    const char *fn = "sph_output_open";
    struct sph_output *o = NULL;
    int rc = output_new(s, fn, path, fields, &o);
    if (rc) return rc;
    /* a folder of its own (a link planted at its name is removed, never followed), emptied of
     * the frames a killed run left, and no half-combined file of one */
    errno = 0;
    if (file_real_dir(o->dir) || output_folder_prune(o->dir, 0) || remove_stale_combine(o)) {
        rc = sim_error(s, SPH_EIO, "%s: cannot create the frames folder '%s'", fn, o->dir);
    } else if (write_header(s, o, config_yaml)) {
        rc = sim_error(s, SPH_EIO, "%s: cannot write the header of '%s'", fn, o->dir);
    }
    if (rc) {
        free_output(o);
        return rc;
    }
    s->out = o;
    return 0;
}

int output_hdf5_write_frame(struct sim *s)
{
    struct sph_output *o = s->out;
    if (!o) return sim_error(s, SPH_ESTATE, "sph_output_frame: no output is open");
    errno = 0;
    int rc = write_frame_file(s, o);
    if (!rc) probes_reset_mean(s);
    if (!rc) rc = remember_frame(o, s->t, s->n);
    if (!rc) rc = write_xdmf(o, 0);
    if (rc) return sim_error(s, SPH_EIO, "sph_output_frame: writing frame %ld into '%s' failed", o->nframes, o->dir);
    return 0;
}

int sph_output_close(struct sim *s, const char *status)
{
    struct sph_output *o = s->out;
    if (!o) return sim_error(s, SPH_ESTATE, "sph_output_close: no output is open");
    s->out = NULL;
    int rc = 0;
    errno = 0;
    if (output_folder_combine(o->dir, o->nframes, o->path, status ? status : "completed"))
        rc = sim_error(s, SPH_EIO, "sph_output_close: combining the frames of '%s' into '%s' failed (they stay "
                       "there)", o->dir, o->path);
    else if (write_xdmf(o, 1))
        rc = sim_error(s, SPH_EIO, "sph_output_close: cannot rewrite the XDMF sidecar '%s'", o->xdmf);
    else
        output_folder_remove(o->dir);
    free_output(o);
    return rc;
}

/* Frame k of the folder if it is a finished frame file of a step <= step: its time and
 * particle count, 1; else 0. */
static int kept_frame(const struct sph_output *o, long k, long step, double *t, long *n)
{
    char path[1400], name[32];
    if (output_folder_file(path, sizeof path, o->dir, k) || !file_is_regular(path)) return 0;
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return 0;
    snprintf(name, sizeof name, "frames/%06ld", k);
    hid_t g = H5Gopen2(f, name, H5P_DEFAULT);
    hid_t a1 = g >= 0 ? H5Aopen(g, "step", H5P_DEFAULT) : -1, a2 = g >= 0 ? H5Aopen(g, "time", H5P_DEFAULT) : -1;
    hid_t ds = g >= 0 ? H5Dopen2(g, "x", H5P_DEFAULT) : -1;
    long fstep = -1;
    int ok = a1 >= 0 && a2 >= 0 && ds >= 0 && H5Aread(a1, H5T_NATIVE_LONG, &fstep) >= 0 &&
             H5Aread(a2, H5T_NATIVE_DOUBLE, t) >= 0;
    if (ok) {
        hid_t sp = H5Dget_space(ds);
        hssize_t np = H5Sget_simple_extent_npoints(sp);
        H5Sclose(sp);
        *n = (long)np;
        ok = np >= 0 && fstep <= step;
    }
    if (ds >= 0) H5Dclose(ds);
    if (a1 >= 0) H5Aclose(a1);
    if (a2 >= 0) H5Aclose(a2);
    if (g >= 0) H5Gclose(g);
    H5Fclose(f);
    return ok;
}

int sph_output_resume(struct sim *s, const char *path, const char *fields)
{
    const char *fn = "sph_output_resume";
    if (!s->prepared) return sim_error(s, SPH_ESTATE, "%s: call sph_prepare (and sph_checkpoint_read) first", fn);
    struct sph_output *o = NULL;
    int rc = output_new(s, fn, path, fields, &o);
    if (rc) return rc;
    char header[1400];
    /* only the folder and files a run left, not the targets of links planted at their names */
    int ok = file_is_dir(o->dir) && !output_folder_file(header, sizeof header, o->dir, -1) &&
             file_is_regular(header);
    double t;
    long n;
    while (ok && kept_frame(o, o->nframes, s->step, &t, &n))
        if (remember_frame(o, t, n)) ok = 0;
    errno = 0;
    if (ok && (output_folder_prune(o->dir, o->nframes) || remove_stale_combine(o))) ok = 0;
    if (ok && write_xdmf(o, 0)) ok = 0;
    if (!ok) {
        free_output(o);
        return sim_error(s, SPH_EIO, "%s: '%s' is not the frames folder of an scoursph output that can be continued",
                         fn, o->dir);
    }
    s->out = o;
    return 0;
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
