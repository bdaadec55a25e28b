/*
 * kernel_cubic.c -- constants of the cubic spline kernel (see kernel_cubic.h for the formula).
 */
#include "kernel_cubic.h"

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
