/*
 * neighbour_cells.c -- counting-sort cell list (see neighbour_cells.h).
 */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "neighbour_cells.h"
#include "kernel_cubic.h" /* SPH_SIMD_CLONES */

int neighbour_cells_init(struct cell_grid *g, const double lo[2], const double hi[2], double size)
{
    neighbour_cells_free(g);
    g->lo[0] = lo[0];
    g->lo[1] = lo[1];
    g->size = size;
    g->inv_size = 1.0 / size;
    g->nx = (int)ceil((hi[0] - lo[0]) / size) + 1;
    g->ny = (int)ceil((hi[1] - lo[1]) / size) + 1;
    g->ncell = (long)g->nx * g->ny;
    g->start = calloc((size_t)g->ncell + 1, sizeof *g->start);
    g->fill = malloc((size_t)g->ncell * sizeof *g->fill);
    return g->start && g->fill ? 0 : -2;
}

void neighbour_cells_free(struct cell_grid *g)
{
    free(g->start);
    free(g->fill);
    free(g->list);
    free(g->cell_of);
    memset(g, 0, sizeof *g);
}

static int grow(struct cell_grid *g, long n)
{
    if (n <= g->cap) return 0;
    long cap = n + n / 4 + 16;
    long *l = realloc(g->list, (size_t)cap * sizeof *l);
    if (!l) return -2;
    g->list = l;
    int *c = realloc(g->cell_of, (size_t)cap * sizeof *c);
    if (!c) return -2;
    g->cell_of = c;
    g->cap = cap;
    return 0;
}

int neighbour_cells_build(struct cell_grid *g, const double *x, const double *y, long n, long *bad)
{
    if (grow(g, n)) return -2;
    long *start = g->start;
    memset(start, 0, ((size_t)g->ncell + 1) * sizeof *start);
    for (long i = 0; i < n; i++) {
        double fx = (x[i] - g->lo[0]) * g->inv_size;
        double fy = (y[i] - g->lo[1]) * g->inv_size;
        /* the negated test also catches NaN */
        if (!(fx >= 0.0 && fy >= 0.0 && fx < g->nx && fy < g->ny)) { *bad = i; return -1; }
        int c = (int)fy * g->nx + (int)fx;
        g->cell_of[i] = c;
        start[c + 1]++;
    }
    for (long c = 0; c < g->ncell; c++) start[c + 1] += start[c];
    /* stable scatter: within a cell, indices stay ascending */
    long *fill = g->fill;
    memcpy(fill, start, (size_t)g->ncell * sizeof *fill);
    for (long i = 0; i < n; i++) g->list[fill[g->cell_of[i]]++] = i;
    return 0;
}

SPH_SIMD_CLONES
void neighbour_cells_near(const double *restrict px, const double *restrict py, const int *restrict sel, double ax,
                          double ay, double supp2, long n, int *restrict ok)
{
    for (long v = 0; v < n; v++) {
        const double ddx = ax - px[v], ddy = ay - py[v], r2 = ddx * ddx + ddy * ddy;
        ok[v] = (r2 < supp2) & (r2 > 0.0) & (sel[v] != 0);
    }
}
