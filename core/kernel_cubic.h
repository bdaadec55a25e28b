/*
 * kernel_cubic.h -- cubic B-spline (M4) smoothing kernel, Monaghan & Lattanzio (1985).
 *
 *   W(q, h) = a_d (2/3 - q^2 + q^3/2)   0 <= q < 1
 *           = a_d (2 - q)^3 / 6         1 <= q < 2
 *           = 0                         q >= 2,        q = r / h
 *
 *   a_d = 15 / (7 pi h^2) in 2D, 3 / (2 pi h^3) in 3D, so that int W dV = 1.
 *   (One source prints 1.5 in place of 2/3; that kernel does not integrate to 1.)
 *
 * Gradient: grad_i W_ij = (dW/dr) x_ij / r_ij with dW/dr = (a_d / h) w'(q),
 *   w'(q) = -2q + 3q^2/2 (q < 1), -(2 - q)^2 / 2 (1 <= q < 2).
 * Units: h [m]; W [m^-d]; dW/dr [m^-(d+1)].
 */
#ifndef SCOURSPH_KERNEL_CUBIC_H
#define SCOURSPH_KERNEL_CUBIC_H

#define KERNEL_CUBIC_PI 3.14159265358979323846

/* The vectorised batch loops (kernel_cubic_pairs and the like) get an AVX2 clone, picked at run
 * time, where GCC builds for x86-64 Linux (an ifunc); elsewhere they compile once, as plain C. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SPH_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SPH_SIMD_CLONES
#endif

struct kernel_cubic {
    double h, inv_h;
    double a_d;       /* normalisation a_d [m^-d] */
    double grad_c;    /* a_d / h [m^-(d+1)] */
};

/* Set constants for smoothing length h [m] in dimension dim (2 or 3). Returns 0 or -1. */
int kernel_cubic_init(struct kernel_cubic *k, double h, int dim);

/* W(q) [m^-d] */
static inline double kernel_cubic_w(const struct kernel_cubic *k, double q)
{
    if (q < 1.0) return k->a_d * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
    if (q < 2.0) { double t = 2.0 - q; return k->a_d * t * t * t / 6.0; }
    return 0.0;
}

/* dW/dr [m^-(d+1)] at q = r/h */
/* kernel_cubic_w without branches (both pieces evaluated, then selected): the same value. */
static inline double kernel_cubic_w_select(const struct kernel_cubic *k, double q)
{
    double t = 2.0 - q;
    double w_in = k->a_d * (2.0 / 3.0 - q * q + 0.5 * q * q * q), w_out = k->a_d * t * t * t / 6.0;
    double w = q < 2.0 ? w_out : 0.0;
    return q < 1.0 ? w_in : w;
}

static inline double kernel_cubic_dwdr(const struct kernel_cubic *k, double q)
{
    if (q < 1.0) return k->grad_c * q * (-2.0 + 1.5 * q);
    if (q < 2.0) { double t = 2.0 - q; return -0.5 * k->grad_c * t * t; }
    return 0.0;
}

/* W(q) and dW/dr / r for 0 < q < 2 without branches (both pieces, then a select), for the
 * pair loops where the q < 1 test is unpredictable; apart, for loops that need W only for some
 * pairs.  inv_r = 1 / r [m^-1]. */
static inline double kernel_cubic_pair_w(const struct kernel_cubic *k, double q)
{
    double t = 2.0 - q;
    double w_in = 2.0 / 3.0 - q * q + 0.5 * q * q * q, w_out = t * t * t / 6.0;
    return k->a_d * (q < 1.0 ? w_in : w_out);
}

static inline double kernel_cubic_pair_fw(const struct kernel_cubic *k, double q, double inv_r)
{
    double t = 2.0 - q;
    double g_in = q * (-2.0 + 1.5 * q), g_out = -0.5 * t * t;
    return k->grad_c * (q < 1.0 ? g_in : g_out) * inv_r;
}

/* The same for n pairs x_ij = (dx, dy), r > 0: r^2, q = r/h, dW/dr / r and, where w is not
 * NULL, W (vectorised; kernel_cubic.c). */
void kernel_cubic_pairs(const struct kernel_cubic *k, int n, const double *restrict dx, const double *restrict dy,
                        double *restrict r2, double *restrict q, double *restrict fw, double *restrict w);

/* Public wrappers (exercised by the unit tests through the C self-test). */
double sph_kernel_w(double r, double h, int dim);
double sph_kernel_dwdr(double r, double h, int dim);

#endif
