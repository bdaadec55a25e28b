/*
 * file_create.c -- creating the files a run writes next to its output (the checkpoint's and
 * the XDMF sidecar's temporary files, the HDF5 .part) without following a symbolic link
 * planted at their names: the name is removed (unlink removes a link, not its target), then
 * created with O_EXCL | O_NOFOLLOW, which fails rather than follows a link put there in the
 * meantime.  The names stay fixed, so a killed run leaves no trail of random temporary files.
 */
#define _POSIX_C_SOURCE 200809L /* fdopen, lstat, O_NOFOLLOW, O_CLOEXEC */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>
#include "file_create.h"

int file_unlink_stale(const char *path)
{
    if (unlink(path) && errno != ENOENT) return -1;
    return 0;
}

FILE *file_create_new(const char *path)
{
    if (file_unlink_stale(path)) return NULL;
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) return NULL;
    FILE *f = fdopen(fd, "wb");
    if (!f) {
        int e = errno;
        close(fd);
        unlink(path);
        errno = e;
    }
    return f;
}

int file_is_regular(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0 && S_ISREG(st.st_mode);
}
