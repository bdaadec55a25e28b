/*
 * output_folder.c -- the frames folder of a running output (output_hdf5.c writes into it):
 *
 *   <name>.frames/header.h5    the run's root attributes and its fixed data (probe, gauge and
 *                              body positions), written once
 *   <name>.frames/000007.h5    frame 7: its /frames/000007 group and its row of every series
 *
 * Each file is written whole under a temporary name and renamed (h5_file.c), and none is
 * changed after that, so a run killed at any point leaves every finished frame readable.  On
 * close the folder is combined into the single output file (the layout in output_hdf5.c) and
 * removed; a kill while combining leaves the folder as it was.
 */
#define _POSIX_C_SOURCE 200809L /* opendir, readdir */
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "h5_file.h"
#include "output_folder.h"

#define HEADER_NAME "header.h5"
#define SERIES_NAME 320

int output_folder_file(char *buf, size_t cap, const char *dir, long k)
{
    int n = k < 0 ? snprintf(buf, cap, "%s/" HEADER_NAME, dir) : snprintf(buf, cap, "%s/%06ld.h5", dir, k);
    return n < 0 || (size_t)n >= cap ? -1 : 0;
}

/* Whether `name` is a frame file's (digits, then .h5), its number into *k. */
static int frame_number(const char *name, long *k)
{
    size_t d = 0;
    while (isdigit((unsigned char)name[d])) d++;
    if (d == 0 || d > 12 || strcmp(name + d, ".h5")) return 0;
    *k = strtol(name, NULL, 10);
    return 1;
}

static int is_temporary(const char *name)
{
    size_t n = strlen(name);
    return n > 4 && !strcmp(name + n - 4, ".tmp");
}

int output_folder_prune(const char *dir, long keep)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int rc = 0;
    char path[1400];
    for (struct dirent *e; (e = readdir(d));) {
        long k = -1;
        if (!is_temporary(e->d_name) && !(frame_number(e->d_name, &k) && k >= keep)) continue;
        if (snprintf(path, sizeof path, "%s/%s", dir, e->d_name) >= (int)sizeof path) { rc = -1; continue; }
        if (unlink(path) && errno != ENOENT) rc = -1;
    }
    int e = errno;
    closedir(d);
    errno = e;
    return rc;
}

void output_folder_remove(const char *dir)
{
    char header[1400];
    if (output_folder_file(header, sizeof header, dir, -1)) return;
    if (unlink(header) && errno != ENOENT) return;
    if (!output_folder_prune(dir, 0)) rmdir(dir);
}

/* ------------------------------------------------------------------ combining */

/* One series of the combined file: a dataset of the frame files outside /frames. */
struct series {
    char name[SERIES_NAME]; /* its path in every file, e.g. diagnostics/time, bodies/footing/fx */
    int rank;               /* 1, or 2 for a frame x item series */
    hsize_t width;          /* values per row: 1, or the items */
    hid_t mtype;            /* the memory type of its values */
    hid_t ds;               /* the combined dataset */
};

struct series_list { struct series *s; int n, cap; };

static int add_series(struct series_list *l, const char *name)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 32;
        struct series *s = realloc(l->s, (size_t)cap * sizeof *s);
        if (!s) return -1;
        l->s = s;
        l->cap = cap;
    }
    struct series *se = &l->s[l->n++];
    memset(se, 0, sizeof *se);
    snprintf(se->name, sizeof se->name, "%s", name);
    se->mtype = se->ds = -1;
    return 0;
}

static void free_series(struct series_list *l)
{
    for (int k = 0; k < l->n; k++) {
        if (l->s[k].ds >= 0) H5Dclose(l->s[k].ds);
        if (l->s[k].mtype >= 0) H5Tclose(l->s[k].mtype);
    }
    free(l->s);
}

/* Every dataset under group g (at path `prefix`, "" for the root) into l, except the root's
 * /frames. */
static int find_series(hid_t g, const char *prefix, struct series_list *l)
{
    H5G_info_t info;
    if (H5Gget_info(g, &info) < 0) return -1;
    for (hsize_t k = 0; k < info.nlinks; k++) {
        char name[SERIES_NAME], path[SERIES_NAME];
        ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
        if (len < 0 || (size_t)len >= sizeof name) return -1;
        if (!*prefix && !strcmp(name, "frames")) continue;
        if (snprintf(path, sizeof path, "%s%s%s", prefix, *prefix ? "/" : "", name) >= (int)sizeof path) return -1;
        hid_t obj = H5Oopen(g, name, H5P_DEFAULT);
        if (obj < 0) return -1;
        H5I_type_t t = H5Iget_type(obj);
        int rc = t == H5I_GROUP ? find_series(obj, path, l) : t == H5I_DATASET ? add_series(l, path) : 0;
        H5Oclose(obj);
        if (rc) return -1;
    }
    return 0;
}

/* The combined dataset of series se, nframes rows, shaped and labelled after its row in the
 * frame file fr; chunked and extendible as a series written row by row. */
static int create_series(hid_t f, hid_t fr, struct series *se, long nframes)
{
    hid_t row = H5Dopen2(fr, se->name, H5P_DEFAULT);
    if (row < 0) return -1;
    hid_t ftype = H5Dget_type(row), sp = H5Dget_space(row);
    hsize_t dim[2] = { 0, 0 };
    se->rank = H5Sget_simple_extent_dims(sp, dim, NULL);
    int rc = (se->rank == 1 || (se->rank == 2 && dim[1] > 0)) && dim[0] == 1 ? 0 : -1;
    se->width = se->rank == 2 ? dim[1] : 1;
    if (!rc) {
        se->mtype = H5Tget_native_type(ftype, H5T_DIR_DEFAULT);
        hsize_t size[2] = { (hsize_t)nframes, se->width }, maxd[2] = { H5S_UNLIMITED, se->width };
        hsize_t chunk[2] = { se->rank == 2 ? 64 : 256, se->width };
        hid_t fs = H5Screate_simple(se->rank, size, maxd);
        hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE), lcpl = H5Pcreate(H5P_LINK_CREATE);
        H5Pset_chunk(dcpl, se->rank, chunk);
        H5Pset_create_intermediate_group(lcpl, 1);
        se->ds = H5Dcreate2(f, se->name, ftype, fs, lcpl, dcpl, H5P_DEFAULT);
        H5Pclose(lcpl);
        H5Pclose(dcpl);
        H5Sclose(fs);
        rc = se->mtype < 0 || se->ds < 0 ? -1 : h5_copy_attrs(row, se->ds);
    }
    H5Sclose(sp);
    H5Tclose(ftype);
    H5Dclose(row);
    return rc;
}

/* Row k of series se, read from frame file fr. */
static int copy_row(hid_t fr, struct series *se, long k)
{
    hid_t row = H5Dopen2(fr, se->name, H5P_DEFAULT);
    if (row < 0) return -1;
    void *buf = malloc(se->width * H5Tget_size(se->mtype));
    int rc = buf && H5Dread(row, se->mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0 ? 0 : -1;
    H5Dclose(row);
    if (!rc) {
        hsize_t start[2] = { (hsize_t)k, 0 }, count[2] = { 1, se->width };
        hid_t fs = H5Dget_space(se->ds), ms = H5Screate_simple(se->rank, count, NULL);
        H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
        rc = H5Dwrite(se->ds, se->mtype, ms, fs, H5P_DEFAULT, buf) < 0 ? -1 : 0;
        H5Sclose(ms);
        H5Sclose(fs);
    }
    free(buf);
    return rc;
}

/* The header's root attributes and root objects into f. */
static int copy_header(hid_t h, hid_t f)
{
    hid_t hr = H5Gopen2(h, "/", H5P_DEFAULT), fr = H5Gopen2(f, "/", H5P_DEFAULT);
    int rc = hr < 0 || fr < 0 ? -1 : h5_copy_attrs(hr, fr);
    H5G_info_t info;
    if (!rc && H5Gget_info(hr, &info) < 0) rc = -1;
    for (hsize_t k = 0; !rc && k < info.nlinks; k++) {
        char name[SERIES_NAME];
        ssize_t len = H5Lget_name_by_idx(hr, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
        if (len < 0 || (size_t)len >= sizeof name || H5Ocopy(hr, name, fr, name, H5P_DEFAULT, H5P_DEFAULT) < 0)
            rc = -1;
    }
    if (hr >= 0) H5Gclose(hr);
    if (fr >= 0) H5Gclose(fr);
    return rc;
}

static hid_t open_frame(const char *dir, long k)
{
    char path[1400];
    return output_folder_file(path, sizeof path, dir, k) ? -1 : H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
}

/* Frame k of the folder into f: its group, and its row of every series (created from frame 0). */
static int combine_frame(const char *dir, long k, long nframes, hid_t f, struct series_list *l)
{
    hid_t fr = open_frame(dir, k);
    if (fr < 0) return -1;
    char name[32];
    snprintf(name, sizeof name, "frames/%06ld", k);
    int rc = H5Ocopy(fr, name, f, name, H5P_DEFAULT, H5P_DEFAULT) < 0 ? -1 : 0;
    if (!rc && k == 0) {
        hid_t root = H5Gopen2(fr, "/", H5P_DEFAULT);
        rc = root < 0 ? -1 : find_series(root, "", l);
        if (root >= 0) H5Gclose(root);
        for (int q = 0; q < l->n && !rc; q++) rc = create_series(f, fr, &l->s[q], nframes);
    }
    for (int q = 0; q < l->n && !rc; q++) rc = copy_row(fr, &l->s[q], k);
    H5Fclose(fr);
    return rc;
}

/* The groups every output has, also one without frames. */
static int make_groups(hid_t f)
{
    int rc = 0;
    static const char *const names[] = { "frames", "diagnostics" };
    for (int k = 0; k < 2 && !rc; k++) {
        htri_t there = H5Lexists(f, names[k], H5P_DEFAULT);
        hid_t g = there > 0 ? H5Gopen2(f, names[k], H5P_DEFAULT)
                            : there == 0 ? H5Gcreate2(f, names[k], H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT) : -1;
        if (g < 0) rc = -1;
        else H5Gclose(g);
    }
    return rc;
}

int output_folder_combine(const char *dir, long nframes, const char *path, const char *status)
{
    char header[1400], tmp[1100];
    if (output_folder_file(header, sizeof header, dir, -1)) return -1;
    hid_t h = H5Fopen(header, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (h < 0) {
        if (!errno) errno = EIO;
        return -1;
    }
    hid_t f = h5_file_begin(path, tmp, sizeof tmp);
    int rc = f < 0 ? -1 : copy_header(h, f);
    H5Fclose(h);
    if (!rc) rc = h5_str_attr(f, "status", status);
    if (!rc) rc = make_groups(f);
    struct series_list l = { NULL, 0, 0 };
    for (long k = 0; k < nframes && !rc; k++) rc = combine_frame(dir, k, nframes, f, &l);
    free_series(&l);
    if (rc) {
        if (!errno) errno = EIO;
        if (f >= 0) h5_file_abandon(f, tmp);
        return -1;
    }
    return h5_file_commit(f, tmp, path);
}
