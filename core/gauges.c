/*
 * gauges.c -- water-level gauges (sph_set_gauges): the free-surface elevation on a vertical
 * line x = x_g from the water's SPH colour function.
 *
 * With c(x, y) = sum_a V_a W(x - x_a, h) over the water particles (V_a = m_a / rho_a; 1 inside
 * the water, falling to 0 across the surface over 2h), the gauge reads
 *   level = y_lo + integral_{y_lo}^{y_hi} c(x_g, y) dy / c_bulk,
 * c_bulk the mean of c over the first dx of the line (one lattice period: the value c has in
 * the bulk, 1 up to the kernel's lattice-sum error of ~0.1 % at h = 1.2 dx, which would
 * otherwise scale the depth), i.e. the depth of water above y_lo as the kernel sees it: for a
 * lattice of spacing dx whose top row is at y_top, y_top + dx/2, the level a volume count
 * gives.  It moves continuously with the particles (a count above a line jumps by
 * dx^2 / width per particle).  NaN when no water reaches the line's bottom.
 * y_lo must lie in the water at least 2h + dx below the surface and at least 2h above a
 * floor, y_hi above the surface; the line at
 * least 2h from side walls (mirror ghosts are not counted).  Water inside soil counts with its
 * full volume (coupling_seepage.c), so a gauge may start in saturated soil.  The integral is a
 * midpoint rule with GAUGE_SUB samples per dx (the integrand is smooth at the kernel's scale:
 * error well below 1e-3 dx).  Serial over the particles in storage order: gauges are few and
 * output is rare, and the value does not depend on threads.
 */
#include <math.h>
#include <stdlib.h>
#include "sim.h"
#include "kernel_cubic.h"
#include "gauges.h"

#define GAUGE_SUB 8 /* samples of the integral per particle spacing */

double gauges_level(const struct sim *s, int k)
{
    struct kernel_cubic kc;
    kernel_cubic_init(&kc, s->par.h, s->par.dim);
    const double xg = s->gauge_xyy[3 * k], y0 = s->gauge_xyy[3 * k + 1], y1 = s->gauge_xyy[3 * k + 2];
    const double supp = s->support, dy = s->par.dx / GAUGE_SUB;
    const long m = (long)ceil((y1 - y0) / dy);
    const double step = (y1 - y0) / (double)m;
    const long mb = GAUGE_SUB < m ? GAUGE_SUB : m; /* the first dx of the line: the bulk value */
    double sum = 0.0, bulk = 0.0;
    for (long i = 0; i < s->n; i++) { /* each water particle adds its kernel to the samples it reaches */
        if (s->type[i] != SPH_FLUID) continue;
        const double ddx = xg - s->x[i];
        if (fabs(ddx) >= supp || s->y[i] <= y0 - supp || s->y[i] >= y1 + supp) continue;
        const double v = s->mass[i] / s->rho[i];
        long j0 = (long)floor((s->y[i] - supp - y0) / step), j1 = (long)ceil((s->y[i] + supp - y0) / step);
        if (j0 < 0) j0 = 0;
        if (j1 > m) j1 = m;
        double part = 0.0, pb = 0.0;
        for (long j = j0; j < j1; j++) {
            const double ddy = y0 + (j + 0.5) * step - s->y[i];
            const double r2 = ddx * ddx + ddy * ddy;
            if (r2 < supp * supp) {
                const double w = kernel_cubic_w(&kc, sqrt(r2) * kc.inv_h);
                part += w;
                if (j < mb) pb += w;
            }
        }
        sum += v * part;
        bulk += v * pb;
    }
    bulk /= (double)mb;
    return bulk > 0.0 ? y0 + sum / bulk * step : NAN;
}
