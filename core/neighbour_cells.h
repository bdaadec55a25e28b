/*
 * neighbour_cells.h -- cell-linked list on a uniform grid whose cell size is the kernel
 * support 2h, built by a stable counting sort of particle indices (O(N)).
 *
 * Cells are numbered row-major (c = cy * nx + cx), so the three cells (cx-1..cx+1, cy+dy)
 * of a neighbour row are one contiguous range of `list`: a gather loop visits each
 * neighbour row as one run of indices, always in the same order.
 */
#ifndef SCOURSPH_NEIGHBOUR_CELLS_H
#define SCOURSPH_NEIGHBOUR_CELLS_H

struct cell_grid {
    double lo[2];     /* lower corner [m] */
    double size;      /* cell edge [m] */
    double inv_size;
    int nx, ny;       /* cells per axis */
    long ncell;
    long *start;      /* ncell + 1 offsets into list */
    long *fill;       /* ncell scatter cursors (scratch of neighbour_cells_build) */
    long *list;       /* particle indices grouped by cell, ascending within a cell */
    int *cell_of;     /* cell of each particle */
    long cap;         /* capacity of list / cell_of */
};

/* Lay out a grid covering [lo, hi] with cells of edge `size`. Returns 0 or -2 (memory). */
int neighbour_cells_init(struct cell_grid *g, const double lo[2], const double hi[2], double size);
void neighbour_cells_free(struct cell_grid *g);

/* Bin particles 0..n-1. Returns 0, or -1 with *bad set to the first particle outside the
 * grid, or -2 when memory runs out. */
int neighbour_cells_build(struct cell_grid *g, const double *x, const double *y, long n, long *bad);

/* Range [*b, *e) of `list` holding the cells of row cy + dy around column cx. */
static inline void neighbour_cells_row(const struct cell_grid *g, int cx, int cy, int dy,
                                       long *b, long *e)
{
    int r = cy + dy;
    if (r < 0 || r >= g->ny) { *b = *e = 0; return; }
    int c0 = cx > 0 ? cx - 1 : 0;
    int c1 = cx < g->nx - 1 ? cx + 1 : g->nx - 1;
    *b = g->start[(long)r * g->nx + c0];
    *e = g->start[(long)r * g->nx + c1 + 1];
}

/* The ranges [b[r], e[r]) of `list` holding the three rows of cells (r = 0, 1, 2 for dy = -1,
 * 0, 1) around the cell of the particle in list slot k (a pair record's number). */
static inline void neighbour_cells_rows_of(const struct cell_grid *g, long k, long b[3], long e[3])
{
    int cc = g->cell_of[g->list[k]];
    int cy = cc / g->nx;
    for (int dy = -1; dy <= 1; dy++) neighbour_cells_row(g, cc - cy * g->nx, cy, dy, &b[dy + 1], &e[dy + 1]);
}

/* Which of the n candidates (px[v], py[v]) are within the support of (ax, ay) (r^2 < supp2),
 * other than the point itself (r > 0), and selected (sel[v] != 0): one flag each in ok, from
 * plain arrays, so it vectorises (the pair loops' search over a row of records). */
void neighbour_cells_near(const double *restrict px, const double *restrict py, const int *restrict sel, double ax,
                          double ay, double supp2, long n, int *restrict ok);

#endif
