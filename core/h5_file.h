/*
 * h5_file.h -- HDF5 helpers shared by the output modules: a file written whole under a
 * temporary name and then renamed into place, and string and number attributes.
 */
#ifndef SCOURSPH_H5_FILE_H
#define SCOURSPH_H5_FILE_H

#include <hdf5.h>
#include <stddef.h>

/* Create the temporary file `path`.tmp (its name into tmp, tmp_cap bytes) anew: whatever is at
 * that name (a stale temporary, a symbolic link itself) is removed first and the file is made
 * with O_EXCL (H5F_ACC_EXCL), so a link is never followed.  v1.8 format: the newest one marks a
 * file 'open for writing' in its superblock and refuses it after a writer died.  Returns the
 * file, or -1 with errno set. */
hid_t h5_file_begin(const char *path, char *tmp, size_t tmp_cap);

/* Close `file` (from h5_file_begin), flush `tmp` to disk (fsync) and rename it to `path`: a
 * reader sees either no file at `path` or the whole one.  0, or -1 with errno set and `tmp`
 * removed. */
int h5_file_commit(hid_t file, const char *tmp, const char *path);

/* Close `file` and remove `tmp` after a failed write (errno is kept). */
void h5_file_abandon(hid_t file, const char *tmp);

/* A UTF-8 string attribute; a scalar (n = 1) or 1-D (n values) number attribute. 0 or -1. */
int h5_str_attr(hid_t loc, const char *name, const char *value);
int h5_num_attr(hid_t loc, const char *name, hid_t type, const void *v, hsize_t n);

/* Copy every attribute of object `src` to object `dst` (same names, types and shapes). 0 or -1. */
int h5_copy_attrs(hid_t src, hid_t dst);

#endif
