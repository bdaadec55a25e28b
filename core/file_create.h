/*
 * file_create.h -- creating the files and the folder a run writes next to its output without
 * following a symbolic link planted at their names.
 */
#ifndef SCOURSPH_FILE_CREATE_H
#define SCOURSPH_FILE_CREATE_H

#include <stdio.h>

/* Remove whatever is at `path` (a stale file or a symbolic link: the link itself, never its
 * target) and create a new, empty regular file there with O_CREAT | O_EXCL | O_NOFOLLOW, so
 * a link planted in between makes the call fail instead of being followed.  Returns a stream
 * open for writing ("wb"), or NULL with errno set. */
FILE *file_create_new(const char *path);

/* Remove whatever is at `path` (a link itself, not its target) so that a create with
 * O_EXCL (H5F_ACC_EXCL) can follow; 0, or -1 with errno set (a missing path is no error). */
int file_unlink_stale(const char *path);

/* Whether `path` is a regular file and not a symbolic link (lstat). */
int file_is_regular(const char *path);

/* Flush the regular file `path` (not through a link) to disk: 0, or -1 with errno set. */
int file_sync(const char *path);

/* Make `path` a directory: kept if it is one, else whatever is there (a file, a symbolic link
 * itself, never its target) is removed and the directory created.  0, or -1 with errno set. */
int file_real_dir(const char *path);

/* Whether `path` is a directory and not a symbolic link (lstat). */
int file_is_dir(const char *path);

#endif
