/*
 * file_create.c -- creating the files and the folder a run writes next to its output (the
 * temporary files of the checkpoint, the XDMF sidecar and the HDF5 files, the frames folder)
 * without following a symbolic link planted at their names: the name is removed (unlink
 * removes a link, not its target), then created with O_EXCL | O_NOFOLLOW (a folder: mkdir),
 * which fails rather than follows a link put there in the meantime.  The names stay fixed, so
 * a killed run leaves no trail of random temporary files.
 */
#define _POSIX_C_SOURCE 200809L /* fdopen, fsync, lstat, O_NOFOLLOW, O_CLOEXEC */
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

int file_sync(const char *path)
{
    int fd = open(path, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return -1;
    int rc = fsync(fd);
    int e = errno;
    close(fd);
    errno = e;
    return rc ? -1 : 0;
}

int file_real_dir(const char *path)
{
    struct stat st;
    if (lstat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode)) return 0;
        if (unlink(path)) return -1;
    } else if (errno != ENOENT) {
        return -1;
    }
    return mkdir(path, 0755) ? -1 : 0;
}

int file_is_dir(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0 && S_ISDIR(st.st_mode);
}
