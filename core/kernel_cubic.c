/*
 * kernel_cubic.c -- constants of the cubic spline kernel (see kernel_cubic.h for the formula).
 */
#include "kernel_cubic.h"

#include <math.h>
#include <stddef.h>

int kernel_cubic_init(struct kernel_cubic *k, double h, int dim)
{
    if (!(h > 0.0)) return -1;
    k->h = h;
    k->inv_h = 1.0 / h;
    if (dim == 2) k->a_d = 15.0 / (7.0 * KERNEL_CUBIC_PI * h * h);
    else if (dim == 3) k->a_d = 3.0 / (2.0 * KERNEL_CUBIC_PI * h * h * h);
    else return -1;
    k->grad_c = k->a_d / h;
    return 0;
}

/* A loop over plain arrays with a square root and a division per pair, which the compiler
 * vectorises (4 pairs per instruction with AVX2, picked at run time where the CPU has it; the
 * same IEEE operations as kernel_cubic_pair_fw and _pair_w, so the same values).  It needs
 * -fno-trapping-math (python/scoursph/_build.py), which lets the compiler evaluate both kernel
 * pieces and select, as the source says. */
SPH_SIMD_CLONES
void kernel_cubic_pairs(const struct kernel_cubic *k, int n, const double *restrict dx, const double *restrict dy,
                        double *restrict r2, double *restrict q, double *restrict fw, double *restrict w)
{
    const struct kernel_cubic kc = *k; /* in registers: the output arrays cannot alias it */
    if (w) {
        for (int i = 0; i < n; i++) {
            const double rr = dx[i] * dx[i] + dy[i] * dy[i], r = sqrt(rr), qi = r * kc.inv_h;
            r2[i] = rr;
            q[i] = qi;
            fw[i] = kernel_cubic_pair_fw(&kc, qi, 1.0 / r);
            w[i] = kernel_cubic_pair_w(&kc, qi);
        }
        return;
    }
    for (int i = 0; i < n; i++) {
        const double rr = dx[i] * dx[i] + dy[i] * dy[i], r = sqrt(rr), qi = r * kc.inv_h;
        r2[i] = rr;
        q[i] = qi;
        fw[i] = kernel_cubic_pair_fw(&kc, qi, 1.0 / r);
    }
}

double sph_kernel_w(double r, double h, int dim)
{
    struct kernel_cubic k;
    if (kernel_cubic_init(&k, h, dim)) return 0.0;
    return kernel_cubic_w(&k, r / h);
}

double sph_kernel_dwdr(double r, double h, int dim)
{
    struct kernel_cubic k;
    if (kernel_cubic_init(&k, h, dim)) return 0.0;
    return kernel_cubic_dwdr(&k, r / h);
}
