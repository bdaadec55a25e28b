/*
 * output_folder.h -- the frames folder of a running output (output_hdf5.c): its file names,
 * pruning it, and combining it into the single output file.
 */
#ifndef SCOURSPH_OUTPUT_FOLDER_H
#define SCOURSPH_OUTPUT_FOLDER_H

#include <stddef.h>

/* The path of frame k's file in folder `dir` (dir/000007.h5), or with k < 0 of the header
 * (dir/header.h5).  0, or -1 when it does not fit in cap bytes. */
int output_folder_file(char *buf, size_t cap, const char *dir, long k);

/* Remove the frame files numbered keep and above and every temporary file (*.tmp) of `dir`,
 * so that the frames 0 .. keep-1 and the header remain.  0, or -1 with errno set. */
int output_folder_prune(const char *dir, long keep);

/* Combine the header and frames 0 .. nframes-1 of `dir` into the single file `path` (written
 * as path.tmp, flushed to disk and renamed), with `status` as its root attribute:
 *   /                  the header's root attributes, and `status`
 *   /<group>           each object of the header (probes, gauges, bodies) as it is there
 *   /frames/<k>        frame k's group as it is in its file
 *   /<series>          every dataset of a frame file outside /frames is that frame's row of
 *                      the series of the same path: stacked over the frames along the first
 *                      axis (1-D, or 2-D frame x item), extendible, with the row's attributes
 * 0, or -1 with errno set; the folder is left as it is either way. */
int output_folder_combine(const char *dir, long nframes, const char *path, const char *status);

/* Remove the folder of a combined output: its header first (a folder without one is no
 * output), then every frame and temporary file, then the folder itself. */
void output_folder_remove(const char *dir);

#endif
