/*
 * h5_file.c -- HDF5 helpers shared by the output modules (h5_file.h): whole files written
 * under a temporary name, flushed to disk and renamed into place, so that no kill leaves a
 * half-written file at a final name; string, number and copied attributes.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "file_create.h"
#include "h5_file.h"

hid_t h5_file_begin(const char *path, char *tmp, size_t tmp_cap)
{
    if ((size_t)snprintf(tmp, tmp_cap, "%s.tmp", path) >= tmp_cap) {
        errno = ENAMETOOLONG;
        return -1;
    }
    if (file_unlink_stale(tmp)) return -1;
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V18);
    errno = 0;
    hid_t f = H5Fcreate(tmp, H5F_ACC_EXCL, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (f < 0 && !errno) errno = EIO;
    return f;
}

int h5_file_commit(hid_t file, const char *tmp, const char *path)
{
    errno = 0;
    int bad = H5Fclose(file) < 0;
    if (bad && !errno) errno = EIO;
    if (!bad) bad = file_sync(tmp) || rename(tmp, path);
    if (bad) {
        int e = errno;
        remove(tmp);
        errno = e;
        return -1;
    }
    return 0;
}

void h5_file_abandon(hid_t file, const char *tmp)
{
    int e = errno;
    if (file >= 0) H5Fclose(file);
    remove(tmp);
    errno = e;
}

int h5_str_attr(hid_t loc, const char *name, const char *value)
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

int h5_num_attr(hid_t loc, const char *name, hid_t type, const void *v, hsize_t n)
{
    hid_t sp = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL);
    hid_t a = H5Acreate2(loc, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
    herr_t st = a < 0 ? -1 : H5Awrite(a, type, v);
    if (a >= 0) H5Aclose(a);
    H5Sclose(sp);
    return st < 0 ? -1 : 0;
}

/* One attribute of src (H5Aiterate2 callback) recreated on the object in *data. */
static herr_t copy_attr(hid_t src, const char *name, const H5A_info_t *info, void *data)
{
    (void)info;
    hid_t dst = *(hid_t *)data;
    hid_t a = H5Aopen(src, name, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Aget_type(a), sp = H5Aget_space(a);
    hssize_t n = H5Sget_simple_extent_npoints(sp);
    size_t size = H5Tget_size(t);
    void *buf = n > 0 && size > 0 ? malloc((size_t)n * size) : NULL;
    herr_t st = -1;
    if (buf && H5Aread(a, t, buf) >= 0) {
        hid_t b = H5Acreate2(dst, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
        st = b < 0 ? -1 : H5Awrite(b, t, buf);
        if (b >= 0) H5Aclose(b);
    }
    free(buf);
    H5Sclose(sp);
    H5Tclose(t);
    H5Aclose(a);
    return st < 0 ? -1 : 0;
}

int h5_copy_attrs(hid_t src, hid_t dst)
{
    hsize_t idx = 0;
    return H5Aiterate2(src, H5_INDEX_NAME, H5_ITER_INC, &idx, copy_attr, &dst) < 0 ? -1 : 0;
}
