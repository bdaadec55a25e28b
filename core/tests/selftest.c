/*
 * selftest.c -- standalone self-test of the C core, meant to run under AddressSanitizer and
 * UndefinedBehaviorSanitizer (`make check-asan`).  It is linked with the core's C files and
 * uses only the public API of scoursph.h (plus the HDF5 library to read the output back).
 *
 * Sections:
 *   kernel      cubic spline: int W dA = 1 over the plane (radial and Cartesian quadrature),
 *               compact support, sign and monotonicity, dW/dr against a finite difference,
 *               grad W odd: int grad W dA = 0 and int x (x) grad W dA = -I.
 *   eos         Tait equation of state: p(rho0) = 0, B, inverse round trip.
 *   neighbours  summation density rho_i = sum_j m_j W_ij (scoursph.h) of a uniform lattice in a
 *               fully periodic box: every rho = rho0 (within 1e-3: the lattice kernel sum at
 *               h = 1.2 dx) and all equal; then a jittered block with varying masses compared
 *               with an O(N^2) brute-force sum over every periodic / mirror image:
 *               (a) periodic on both axes, (b) periodic on x with free-slip mirrors on y.
 *               Any neighbour missed by the cell list or the ghosts changes the result.
 *   dam break   20 x 20 water column with no-slip dummy walls, 200 steps, HDF5 + XDMF
 *               output; the same column with free-slip ghost sides; the dummy-wall run
 *               repeated on 1 thread must agree bit for bit (gather loops).
 *   errors      out-of-order calls, invalid parameters and particles, unwritable output.
 *   soil        a soil layer at rest under gravity (stress arrays, ghosts, walls, output).
 *   body        a footing pushed into soil: its motion, contact force, /bodies output, errors.
 *   emitter     a water jet from an emitter into an outflow box: insertion, removal, counts, errors.
 *   seepage     saturated soil under water with a screen row and an outflow box (coupling).
 *
 * Prints one line per failed check and "N passed, M failed"; exits 1 when M > 0.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <hdf5.h>
#include "../scoursph.h"

#define SELFTEST_PI 3.14159265358979323846

#include "check.h"

static double rel_err(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

/* Deterministic uniform numbers in [-1, 1) (64-bit LCG, Knuth's MMIX constants). */
static double lcg_uniform(unsigned long long *state)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*state >> 11) / 4503599627370496.0 - 1.0; /* 2^52 */
}

/* ---------------------------------------------------------------- kernel */

static void test_kernel_normalisation(double h)
{
    const double R = 2.0 * h;
    /* radial midpoint rule: int_0^2h W(r) 2 pi r dr */
    const int nr = 20000;
    double sr = 0.0;
    for (int k = 0; k < nr; k++) {
        double r = (k + 0.5) * R / nr;
        sr += sph_kernel_w(r, h, 2) * 2.0 * SELFTEST_PI * r * (R / nr);
    }
    CHECK(fabs(sr - 1.0) < 1e-3, "kernel: radial int W dA = %.8f for h = %g, want 1", sr, h);
    /* Cartesian midpoint rule over [-2h, 2h]^2 */
    const int nc = 800;
    const double d = 2.0 * R / nc;
    double sc = 0.0;
    for (int a = 0; a < nc; a++)
        for (int b = 0; b < nc; b++) {
            double x = -R + (a + 0.5) * d, y = -R + (b + 0.5) * d;
            sc += sph_kernel_w(sqrt(x * x + y * y), h, 2) * d * d;
        }
    CHECK(fabs(sc - 1.0) < 1e-3, "kernel: Cartesian int W dA = %.8f for h = %g, want 1", sc, h);
}

static void test_kernel_shape(double h)
{
    CHECK(sph_kernel_w(2.0 * h, h, 2) == 0.0 && sph_kernel_w(2.5 * h, h, 2) == 0.0,
          "kernel: W not zero at r >= 2h (h = %g)", h);
    CHECK(sph_kernel_dwdr(2.0 * h, h, 2) == 0.0 && sph_kernel_dwdr(3.0 * h, h, 2) == 0.0,
          "kernel: dW/dr not zero at r >= 2h (h = %g)", h);
    CHECK(sph_kernel_dwdr(0.0, h, 2) == 0.0, "kernel: dW/dr(0) = %g, want 0", sph_kernel_dwdr(0.0, h, 2));
    double w1 = sph_kernel_w(h * (1 - 1e-12), h, 2), w2 = sph_kernel_w(h * (1 + 1e-12), h, 2);
    CHECK(rel_err(w1, w2) < 1e-9, "kernel: W discontinuous at q = 1 (%g vs %g)", w1, w2);
    int bad_sign = 0, bad_fd = 0;
    double prev = INFINITY, worst = 0.0;
    for (int k = 1; k < 200; k++) {
        double r = k * 2.0 * h / 200.0;
        double w = sph_kernel_w(r, h, 2), g = sph_kernel_dwdr(r, h, 2);
        if (!(w > 0.0) || !(g < 0.0) || !(w < prev)) bad_sign++;
        prev = w;
        double e = 1e-6 * h;
        double fd = (sph_kernel_w(r + e, h, 2) - sph_kernel_w(r - e, h, 2)) / (2.0 * e);
        double err = fabs(fd - g) / fabs(sph_kernel_dwdr(h, h, 2));
        if (err > worst) worst = err;
        if (err > 1e-6) bad_fd++;
    }
    CHECK(bad_sign == 0, "kernel: W > 0, dW/dr < 0, W decreasing violated at %d radii in (0, 2h)", bad_sign);
    CHECK(bad_fd == 0, "kernel: dW/dr differs from a central difference of W (worst %.3g relative)", worst);
}

/* grad_i W = dW/dr x / r is odd in x: int grad W dA = 0 and int x_a d_b W dA = -delta_ab. */
static void test_kernel_gradient(double h)
{
    const double R = 2.0 * h;
    const int nc = 800;
    const double d = 2.0 * R / nc;
    double gx = 0.0, gy = 0.0, mxx = 0.0, mxy = 0.0, myy = 0.0;
    int odd_bad = 0;
    for (int a = 0; a < nc; a++)
        for (int b = 0; b < nc; b++) {
            double x = -R + (a + 0.5) * d, y = -R + (b + 0.5) * d, r = sqrt(x * x + y * y);
            double f = sph_kernel_dwdr(r, h, 2) / r;
            double rm = sqrt((-x) * (-x) + (-y) * (-y)), fm = sph_kernel_dwdr(rm, h, 2) / rm;
            if (fm * -x != -(f * x) || fm * -y != -(f * y)) odd_bad++;
            gx += f * x * d * d;
            gy += f * y * d * d;
            mxx += x * f * x * d * d;
            mxy += x * f * y * d * d;
            myy += y * f * y * d * d;
        }
    double scale = fabs(sph_kernel_dwdr(h, h, 2)) * h * h; /* size of one term of int grad W */
    CHECK(odd_bad == 0, "kernel: grad W(-x) != -grad W(x) at %d points", odd_bad);
    CHECK(fabs(gx) < 1e-9 * scale && fabs(gy) < 1e-9 * scale, "kernel: int grad W dA = (%g, %g), want 0", gx, gy);
    CHECK(fabs(mxx + 1.0) < 1e-3 && fabs(myy + 1.0) < 1e-3 && fabs(mxy) < 1e-9,
          "kernel: int x (x) grad W dA = [[%.6f, %.3g], [., %.6f]], want -I", mxx, mxy, myy);
}

static void test_eos(void)
{
    const double rho0 = 1000.0, c0 = 20.0, gam = 7.0, b = rho0 * c0 * c0 / gam;
    CHECK(sph_eos_tait_pressure(rho0, rho0, c0, gam) == 0.0, "eos: p(rho0) = %g, want 0",
          sph_eos_tait_pressure(rho0, rho0, c0, gam));
    double p = sph_eos_tait_pressure(1.01 * rho0, rho0, c0, gam), want = b * (pow(1.01, 7.0) - 1.0);
    CHECK(rel_err(p, want) < 1e-12, "eos: p(1.01 rho0) = %.10g, want B (1.01^7 - 1) = %.10g", p, want);
    double worst = 0.0;
    for (double r = 0.95; r <= 1.05; r += 0.001) {
        double back = sph_eos_tait_density(sph_eos_tait_pressure(r * rho0, rho0, c0, gam), rho0, c0, gam);
        worst = fmax(worst, rel_err(back, r * rho0));
    }
    CHECK(worst < 1e-12, "eos: density(pressure(rho)) round trip off by %.3g relative", worst);
    double p5 = sph_eos_tait_pressure(1.0 * rho0, rho0, c0, 5.0);
    CHECK(p5 == 0.0, "eos: p(rho0) = %g for gamma = 5, want 0", p5);
}

/* ---------------------------------------------------------------- neighbours */

struct block {
    int nx, ny;            /* lattice cells */
    double lo[2], dx;
    long n;
    double *x, *y, *m, *rho; /* initial state, indexed by particle id */
};

/* nx x ny particles on the lattice lo + (i + 1/2) dx, moved by up to `jitter` dx and with
 * masses rho0 dx^2 (1 + mass_var u), u uniform in [-1, 1). */
static void block_make(struct block *b, int nx, int ny, double lo0, double lo1, double dx, double jitter,
                       double mass_var)
{
    unsigned long long st = 12345;
    b->nx = nx; b->ny = ny; b->lo[0] = lo0; b->lo[1] = lo1; b->dx = dx;
    b->n = (long)nx * ny;
    b->x = malloc((size_t)b->n * sizeof(double));
    b->y = malloc((size_t)b->n * sizeof(double));
    b->m = malloc((size_t)b->n * sizeof(double));
    b->rho = malloc((size_t)b->n * sizeof(double));
    for (long k = 0; k < b->n; k++) {
        int i = (int)(k % nx), j = (int)(k / nx);
        double x = lo0 + (i + 0.5 + jitter * lcg_uniform(&st)) * dx;
        double y = lo1 + (j + 0.5 + jitter * lcg_uniform(&st)) * dx;
        b->x[k] = x; /* jitter stays within the cell, so inside [lo, hi) */
        b->y[k] = y;
        b->m[k] = 1000.0 * dx * dx * (1.0 + mass_var * lcg_uniform(&st));
        b->rho[k] = 1000.0 * (1.0 + 0.02 * lcg_uniform(&st));
    }
}

static void block_free(struct block *b)
{
    free(b->x); free(b->y); free(b->m); free(b->rho);
}

/* Summation density sum_j m_j W_ij of particle i by brute force over every image of every j:
 * periodic shifts of +-L on periodic axes, mirrors 2 lo - y, 2 hi - y on a free-slip y axis. */
static double brute_density(const struct block *b, long i, double h, int per_y)
{
    const double supp2 = 4.0 * h * h;
    const double Lx = b->nx * b->dx, Ly = b->ny * b->dx;
    const double ylo = b->lo[1], yhi = b->lo[1] + Ly;
    double sum = 0.0;
    for (long j = 0; j < b->n; j++)
        for (int sx = -1; sx <= 1; sx++)
            for (int iy = 0; iy < 3; iy++) {
                double xj = sx == 0 ? b->x[j] : b->x[j] + sx * Lx, yj;
                if (per_y) yj = iy == 0 ? b->y[j] : (iy == 1 ? b->y[j] + Ly : b->y[j] - Ly);
                else yj = iy == 0 ? b->y[j] : (iy == 1 ? 2 * ylo - b->y[j] : 2 * yhi - b->y[j]);
                double ddx = b->x[i] - xj, ddy = b->y[i] - yj, r2 = ddx * ddx + ddy * ddy;
                if (r2 >= supp2) continue;
                sum += sph_kernel_w(sqrt(r2), h, 2) * b->m[j];
            }
    return sum;
}

static struct sim *block_sim(const struct block *b, double h, int per_y)
{
    struct sph_params p;
    sph_params_default(&p);
    p.dx = b->dx;
    p.h = h;
    p.c0 = 10.0;
    p.gravity[1] = 0.0;
    p.density_mode = SPH_DENSITY_SUMMATION;
    p.max_density_error = 10.0; /* the jittered block is far from rho0 on purpose */
    for (int a = 0; a < 2; a++) {
        p.domain_lo[a] = b->lo[a];
        p.domain_hi[a] = b->lo[a] + (a ? b->ny : b->nx) * b->dx;
    }
    p.side_lo[0] = p.side_hi[0] = SPH_SIDE_PERIODIC;
    p.side_lo[1] = p.side_hi[1] = per_y ? SPH_SIDE_PERIODIC : SPH_SIDE_FREE_SLIP;
    struct sim *s = sph_create();
    int rc = sph_configure(s, &p);
    if (!rc) rc = sph_alloc_particles(s, b->n, 0);
    CHECK(rc == 0, "neighbours: set-up failed (%d): %s", rc, sph_errmsg(s));
    if (rc) { sph_destroy(s); return NULL; }
    double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
    double *rho = sph_field_f64(s, "rho");
    int *type = sph_field_i32(s, "type");
    for (long k = 0; k < b->n; k++) {
        x[k] = b->x[k]; y[k] = b->y[k]; m[k] = b->m[k]; rho[k] = b->rho[k];
        type[k] = SPH_FLUID;
    }
    return s;
}

/* Uniform lattice, equal masses rho0 dx^2, periodic on both axes: every particle sees the
 * same neighbourhood, so all densities must agree and equal rho0 times the lattice kernel sum
 * (0.99976 at h = 1.2 dx). */
static void test_neighbours_lattice(void)
{
    struct block b;
    block_make(&b, 20, 20, 0.1, -0.2, 0.01, 0.0, 0.0);
    struct sim *s = block_sim(&b, 1.2 * b.dx, 1);
    int rc = s ? sph_prepare(s) : -1;
    CHECK(rc == 0, "neighbours (lattice): sph_prepare = %d: %s", rc, s ? sph_errmsg(s) : "");
    if (!rc) {
        const double *rho = sph_field_f64(s, "rho");
        double lo = INFINITY, hi = -INFINITY;
        for (long k = 0; k < b.n; k++) { lo = fmin(lo, rho[k]); hi = fmax(hi, rho[k]); }
        CHECK(fabs(lo / 1000.0 - 1.0) < 1e-3 && fabs(hi / 1000.0 - 1.0) < 1e-3,
              "neighbours (lattice): rho in [%.6f, %.6f], want 1000 within 1e-3 relative", lo, hi);
        CHECK((hi - lo) / hi < 1e-12, "neighbours (lattice): rho not uniform: [%.15g, %.15g]", lo, hi);
    }
    sph_destroy(s);
    block_free(&b);
}

static void test_neighbours(int per_y)
{
    const char *what = per_y ? "periodic x and y" : "periodic x, free-slip y";
    struct block b;
    block_make(&b, 24, 16, -0.05, 0.3, 0.01, 0.3, 0.05);
    const double h = 1.2 * b.dx;
    struct sim *s = block_sim(&b, h, per_y);
    if (!s) { block_free(&b); return; }
    int rc = sph_prepare(s);
    CHECK(rc == 0, "neighbours (%s): sph_prepare = %d: %s", what, rc, sph_errmsg(s));
    if (!rc) {
        const double *x = sph_field_f64(s, "x"), *rho = sph_field_f64(s, "rho");
        const int *id = sph_field_i32(s, "id");
        double worst = 0.0;
        long moved = 0, seen = 0;
        char *hit = calloc((size_t)b.n, 1);
        for (long k = 0; k < b.n; k++) {
            long i = id[k];
            if (i < 0 || i >= b.n || hit[i]) continue;
            hit[i] = 1;
            seen++;
            if (x[k] != b.x[i]) moved++;
            worst = fmax(worst, rel_err(rho[k], brute_density(&b, i, h, per_y)));
        }
        free(hit);
        CHECK(seen == b.n, "neighbours (%s): ids are not a permutation after sph_prepare", what);
        CHECK(moved == 0, "neighbours (%s): %ld particles moved in sph_prepare", what, moved);
        CHECK(worst < 1e-12, "neighbours (%s): summation density differs from brute force by %.3g", what, worst);
    }
    sph_destroy(s);
    block_free(&b);
}

/* ---------------------------------------------------------------- dam break */

#define DB_NF 20            /* fluid particles per side of the column */
#define DB_DX 0.01
#define DB_W 0.4            /* tank width and height [m] */

/* Fluid column plus (walls != 0) three layers of no-slip dummy particles on the left, right
 * and bottom, bottom layers covering the corners, as python/scoursph/scene.py builds them. */
static struct sim *dambreak_sim(int walls)
{
    struct sph_params p;
    sph_params_default(&p);
    const double H = DB_NF * DB_DX, g = 9.81;
    p.dx = DB_DX;
    p.h = 1.2 * DB_DX;
    p.c0 = 10.0 * sqrt(2.0 * g * H);
    p.gravity[1] = -g;
    p.domain_hi[0] = p.domain_hi[1] = DB_W;
    if (!walls) p.side_lo[0] = p.side_hi[0] = p.side_lo[1] = SPH_SIDE_FREE_SLIP;
    const int nl = (int)ceil(2.0 * p.h / p.dx - 1e-9);
    const int nt = (int)(DB_W / DB_DX + 0.5);
    long nw = walls ? (long)nl * (2 * nt + nt + 2 * nl) : 0, nf = (long)DB_NF * DB_NF;
    struct sim *s = sph_create();
    int rc = sph_configure(s, &p);
    if (!rc) rc = sph_alloc_particles(s, nf + nw, walls);
    CHECK(rc == 0, "dam break: set-up failed (%d): %s", rc, sph_errmsg(s));
    if (rc) { sph_destroy(s); return NULL; }
    double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
    double *rho = sph_field_f64(s, "rho");
    int *type = sph_field_i32(s, "type");
    long k = 0;
    for (int j = 0; j < DB_NF; j++)
        for (int i = 0; i < DB_NF; i++, k++) {
            x[k] = (i + 0.5) * DB_DX;
            y[k] = (j + 0.5) * DB_DX;
            rho[k] = sph_eos_tait_density(p.rho0 * g * (H - y[k]), p.rho0, p.c0, p.gamma);
            m[k] = rho[k] * DB_DX * DB_DX;
            type[k] = SPH_FLUID;
        }
    if (!walls) return s;
    double *nx = sph_field_f64(s, "wall_nx"), *ny = sph_field_f64(s, "wall_ny"), *d = sph_field_f64(s, "wall_d");
    for (int l = 0; l < nl; l++) {
        double depth = (l + 0.5) * DB_DX;
        for (int t = 0; t < nt; t++, k += 2) { /* left and right walls */
            x[k] = -depth; x[k + 1] = DB_W + depth;
            y[k] = y[k + 1] = (t + 0.5) * DB_DX;
            nx[k] = 1.0; nx[k + 1] = -1.0; ny[k] = ny[k + 1] = 0.0; d[k] = d[k + 1] = depth;
        }
        for (int t = -nl; t < nt + nl; t++, k++) { /* bottom, normals to the nearest surface point */
            x[k] = (t + 0.5) * DB_DX;
            y[k] = -depth;
            double sx = fmin(fmax(x[k], 0.0), DB_W), ddx = sx - x[k], ddy = depth;
            d[k] = sqrt(ddx * ddx + ddy * ddy);
            nx[k] = ddx / d[k];
            ny[k] = ddy / d[k];
        }
    }
    for (long q = nf; q < k; q++) {
        type[q] = SPH_WALL;
        rho[q] = p.rho0;
        m[q] = p.rho0 * DB_DX * DB_DX;
    }
    CHECK(k == nf + nw, "dam break: filled %ld of %ld particles", k, nf + nw);
    return s;
}

/* Frames in /frames and the status attribute of a finished output file. */
static long h5_frames(const char *path, char *status, size_t len)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return -1;
    long n = -1;
    hid_t g = H5Gopen2(f, "frames", H5P_DEFAULT);
    H5G_info_t info;
    if (g >= 0 && H5Gget_info(g, &info) >= 0) n = (long)info.nlinks;
    if (g >= 0) H5Gclose(g);
    status[0] = '\0';
    hid_t a = H5Aopen(f, "status", H5P_DEFAULT);
    if (a >= 0) {
        hid_t t = H5Aget_type(a);
        size_t sz = H5Tget_size(t);
        char *buf = calloc(sz + 1, 1);
        if (buf && H5Aread(a, t, buf) >= 0) snprintf(status, len, "%s", buf);
        free(buf);
        H5Tclose(t);
        H5Aclose(a);
    }
    H5Fclose(f);
    return n;
}

static int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* Run 4 x 50 steps, a frame after each when out_dir is given; return the final diagnostics. */
static int dambreak_run(struct sim *s, const char *out_dir, struct sph_diag *d)
{
    char path[600];
    int rc = sph_prepare(s);
    CHECK(rc == 0, "dam break: sph_prepare = %d: %s", rc, sph_errmsg(s));
    if (rc) return rc;
    if (out_dir) {
        snprintf(path, sizeof path, "%s/dam.h5", out_dir);
        rc = sph_output_open(s, path, "name: selftest\n", "vx vy rho p");
        if (!rc) rc = sph_output_frame(s);
        CHECK(rc == 0, "dam break: output open/first frame = %d: %s", rc, sph_errmsg(s));
    }
    for (int k = 0; k < 4 && !rc; k++) {
        rc = sph_step(s, 50);
        CHECK(rc == 0, "dam break: sph_step = %d at block %d: %s", rc, k, sph_errmsg(s));
        if (!rc && out_dir) {
            rc = sph_output_frame(s);
            CHECK(rc == 0, "dam break: sph_output_frame = %d: %s", rc, sph_errmsg(s));
        }
    }
    if (out_dir) {
        int rc2 = sph_output_close(s, rc ? "failed" : "completed");
        CHECK(rc2 == 0, "dam break: sph_output_close = %d: %s", rc2, sph_errmsg(s));
    }
    sph_diagnostics(s, d);
    return rc;
}

static void check_dambreak_state(struct sim *s, const struct sph_diag *d, const char *what)
{
    CHECK(d->step == 200 && d->time > 0.0, "dam break (%s): step %ld, time %g after 200 steps", what, d->step, d->time);
    CHECK(d->n_fluid == DB_NF * DB_NF, "dam break (%s): n_fluid = %ld", what, d->n_fluid);
    CHECK(d->ekin > 0.0 && d->max_rho_err < 0.05, "dam break (%s): ekin %g, max_rho_err %g", what, d->ekin,
          d->max_rho_err);
    const double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y");
    const int *type = sph_field_i32(s, "type");
    double front = 0.0;
    long outside = 0;
    for (long i = 0; i < sph_count(s); i++) {
        if (type[i] != SPH_FLUID) continue;
        front = fmax(front, x[i]);
        if (!(x[i] >= 0.0 && x[i] <= DB_W && y[i] >= 0.0 && y[i] <= DB_W)) outside++;
    }
    CHECK(outside == 0, "dam break (%s): %ld fluid particles outside the tank", what, outside);
    CHECK(front > DB_NF * DB_DX, "dam break (%s): front x = %g has not advanced", what, front);
    double t1 = d->time + 0.003;
    int rc = sph_advance_to(s, t1, 0);
    CHECK(rc == 0 && sph_time(s) == t1, "dam break (%s): sph_advance_to(%g) = %d, time %.17g: %s", what, t1, rc,
          sph_time(s), sph_errmsg(s));
}

static void test_dambreak(const char *dir)
{
    char path[600], part[620], xdmf[600], status[64];
    struct sph_diag d;
    const int threads = sph_set_threads(0);
    struct sim *s = dambreak_sim(1);
    int ok = s && dambreak_run(s, dir, &d) == 0;
    snprintf(path, sizeof path, "%s/dam.h5", dir);
    snprintf(part, sizeof part, "%s/dam.frames", dir);
    snprintf(xdmf, sizeof xdmf, "%s/dam.xdmf", dir);
    long nfr = h5_frames(path, status, sizeof status);
    CHECK(nfr == 5 && strcmp(status, "completed") == 0, "dam break: %s has %ld frames, status '%s'", path, nfr,
          status);
    CHECK(!file_exists(part) && file_exists(xdmf), "dam break: frames folder left behind or .xdmf missing");
    /* the same run on one thread: gather loops make the result independent of the thread count */
    sph_set_threads(1);
    struct sph_diag d1;
    struct sim *s1 = dambreak_sim(1);
    if (ok && s1 && dambreak_run(s1, NULL, &d1) == 0) {
        const double *xa = sph_field_f64(s, "x"), *xb = sph_field_f64(s1, "x");
        const double *ya = sph_field_f64(s, "y"), *yb = sph_field_f64(s1, "y");
        const int *ia = sph_field_i32(s, "id"), *ib = sph_field_i32(s1, "id");
        long differ = 0;
        for (long i = 0; i < sph_count(s1); i++)
            if (ia[i] != ib[i] || xa[i] != xb[i] || ya[i] != yb[i]) differ++;
        CHECK(differ == 0 && d1.ekin == d.ekin, "dam break: %d threads and 1 thread differ at %ld particles "
              "(ekin %.17g vs %.17g)", threads, differ, d.ekin, d1.ekin);
    }
    sph_set_threads(threads);
    sph_destroy(s1);
    if (ok) check_dambreak_state(s, &d, "no-slip walls");
    sph_destroy(s);
    s = dambreak_sim(0);
    if (s && dambreak_run(s, NULL, &d) == 0) check_dambreak_state(s, &d, "free-slip sides");
    sph_destroy(s);
    remove(path);
    remove(xdmf);
}

/* ---------------------------------------------------------------- checkpoint */

/* Checkpoint round trip (checkpoint.c): a run restored from a checkpoint after 150 steps and
 * stepped 50 more equals the run that went through, bitwise; a truncated file is refused. */
static void test_checkpoint(const char *dir)
{
    char path[600], meta[64];
    snprintf(path, sizeof path, "%s/db.ckpt", dir);
    struct sim *a = dambreak_sim(1), *b = dambreak_sim(1);
    int rc = a && b ? sph_prepare(a) | sph_prepare(b) : -1;
    if (!rc) rc = sph_step(a, 150);
    if (!rc) rc = sph_checkpoint_write(a, path, "meta-text");
    if (!rc) rc = sph_step(a, 50);
    if (!rc) rc = sph_checkpoint_read(b, path, meta, sizeof meta);
    if (!rc) rc = sph_step(b, 50);
    CHECK(rc == 0, "checkpoint: write/read/step failed (%d): %s / %s", rc, a ? sph_errmsg(a) : "",
          b ? sph_errmsg(b) : "");
    if (!rc) {
        const char *f[] = { "x", "y", "vx", "vy", "rho", "p", "ax", "ay", "drho" };
        int differ = 0;
        for (size_t k = 0; k < sizeof f / sizeof f[0]; k++)
            differ += memcmp(sph_field_f64(a, f[k]), sph_field_f64(b, f[k]), (size_t)sph_count(a) * sizeof(double)) != 0;
        CHECK(differ == 0 && sph_time(a) == sph_time(b) && sph_step_count(b) == 200 && !strcmp(meta, "meta-text"),
              "checkpoint: restored run differs in %d fields (t %.17g vs %.17g, step %ld, meta '%s')", differ,
              sph_time(a), sph_time(b), sph_step_count(b), meta);
        struct stat st;
        int cut = stat(path, &st) == 0 && truncate(path, st.st_size - 9) == 0;
        CHECK(cut && sph_checkpoint_read(b, path, meta, sizeof meta) == SPH_EINVAL && sph_step(b, 1) == SPH_ESTATE,
              "checkpoint: a truncated file was accepted or left the run steppable: %s", sph_errmsg(b));
    }
    sph_destroy(a);
    sph_destroy(b);
    remove(path);
}

/* ---------------------------------------------------------------- errors */

static void test_errors(const char *dir)
{
    struct sph_params p;
    sph_params_default(&p);
    struct sim *s = sph_create();
    CHECK(sph_step(s, 1) == SPH_ESTATE, "errors: sph_step before prepare is not SPH_ESTATE");
    CHECK(sph_prepare(s) == SPH_ESTATE, "errors: sph_prepare before configure is not SPH_ESTATE");
    CHECK(sph_output_frame(s) == SPH_ESTATE, "errors: sph_output_frame without output is not SPH_ESTATE");
    p.dx = -1.0;
    CHECK(sph_configure(s, &p) == SPH_EINVAL && strstr(sph_errmsg(s), "dx"),
          "errors: dx = -1 not rejected with a message naming dx: '%s'", sph_errmsg(s));
    p.dx = 0.01;
    p.side_lo[0] = SPH_SIDE_PERIODIC;
    CHECK(sph_configure(s, &p) == SPH_EINVAL, "errors: one-sided periodic axis accepted");
    p.side_lo[0] = SPH_SIDE_OPEN;
    CHECK(sph_configure(s, &p) == 0, "errors: default parameters rejected: %s", sph_errmsg(s));
    CHECK(sph_alloc_particles(s, 0, 0) == SPH_EINVAL, "errors: zero particles accepted");
    CHECK(sph_alloc_particles(s, 4, 0) == 0, "errors: sph_alloc_particles(4) failed: %s", sph_errmsg(s));
    CHECK(sph_field_f64(s, "nope") == NULL && sph_field_i32(s, "x") == NULL && sph_field_f64(s, "wall_nx") == NULL,
          "errors: unknown, mistyped or unallocated field names return a pointer");
    double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
    double *rho = sph_field_f64(s, "rho");
    int *type = sph_field_i32(s, "type");
    for (int k = 0; k < 4; k++) { x[k] = 0.3 + 0.01 * k; y[k] = 0.5; m[k] = 0.1; rho[k] = 1000.0; type[k] = 0; }
    type[3] = SPH_WALL;
    CHECK(sph_prepare(s) == SPH_EINVAL, "errors: dummy wall particle without normals accepted");
    type[3] = SPH_FLUID;
    x[2] = 2.0;
    CHECK(sph_prepare(s) == SPH_EINVAL, "errors: fluid outside the domain accepted");
    x[2] = 0.32;
    m[1] = 0.0;
    CHECK(sph_prepare(s) == SPH_EINVAL, "errors: zero mass accepted");
    m[1] = 0.1;
    CHECK(sph_prepare(s) == 0, "errors: valid particles rejected: %s", sph_errmsg(s));
    char path[600];
    snprintf(path, sizeof path, "%s/no/such/dir/x.h5", dir);
    CHECK(sph_output_open(s, path, "", NULL) == SPH_EIO, "errors: output into a missing directory not SPH_EIO");
    CHECK(sph_output_open(s, path, "", "vx bogus") == SPH_EINVAL, "errors: unknown output field accepted");
    /* destroying a simulation with an open output must release it (leak check) */
    snprintf(path, sizeof path, "%s/abandoned.h5", dir);
    CHECK(sph_output_open(s, path, "", NULL) == 0, "errors: output open failed: %s", sph_errmsg(s));
    CHECK(sph_output_open(s, path, "", NULL) == SPH_ESTATE, "errors: second output open is not SPH_ESTATE");
    sph_destroy(s);
    snprintf(path, sizeof path, "%s/abandoned.frames/header.h5", dir);
    remove(path);
    snprintf(path, sizeof path, "%s/abandoned.frames", dir);
    remove(path);
}

/* A soil layer under gravity, periodic in x, on a no-slip wall with a free-slip top mirror,
 * with artificial stress: the soil arrays, ghosts, walls and output under the sanitizers. */
static void test_soil(const char *dir)
{
    struct sph_params p;
    sph_params_default(&p);
    const int nx = 12, ny = 8, nw = 3;
    p.dx = 0.01;
    p.h = 0.012;
    p.gravity[1] = -9.81;
    p.domain_hi[0] = nx * p.dx;
    p.domain_hi[1] = ny * p.dx;
    p.side_lo[0] = p.side_hi[0] = SPH_SIDE_PERIODIC;
    p.side_hi[1] = SPH_SIDE_FREE_SLIP;
    p.soil = 1;
    p.soil_E = 15e6; p.soil_nu = 0.3; p.soil_phi = 30.0; p.soil_c = 1e3; p.soil_psi = 0.0;
    p.soil_rho = 1800.0; p.soil_av_alpha = 0.1; p.soil_as_eps = 0.5; p.soil_as_n = 2.55;
    struct sim *s = sph_create();
    int rc = sph_configure(s, &p);
    if (!rc) rc = sph_alloc_particles(s, (long)nx * (ny + nw), 1);
    if (!rc) {
        double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
        double *rho = sph_field_f64(s, "rho"), *nyw = sph_field_f64(s, "wall_ny"), *d = sph_field_f64(s, "wall_d");
        double *syy = sph_field_f64(s, "syy");
        int *type = sph_field_i32(s, "type");
        for (int j = -nw, k = 0; j < ny; j++)
            for (int i = 0; i < nx; i++, k++) {
                x[k] = (i + 0.5) * p.dx;
                y[k] = (j + 0.5) * p.dx;
                m[k] = p.soil_rho * p.dx * p.dx;
                rho[k] = p.soil_rho;
                type[k] = j < 0 ? SPH_WALL : SPH_SOIL;
                if (j < 0) { nyw[k] = 1.0; d[k] = -y[k]; }
                else syy[k] = -p.soil_rho * 9.81 * (ny * p.dx - y[k]);
            }
        rc = sph_prepare(s);
    }
    char path[600];
    snprintf(path, sizeof path, "%s/soil.h5", dir);
    if (!rc) rc = sph_output_open(s, path, "", NULL);
    if (!rc) rc = sph_step(s, 50);
    if (!rc) rc = sph_output_frame(s);
    if (!rc) rc = sph_output_close(s, "completed");
    CHECK(rc == 0, "soil: layer run failed (%d): %s", rc, sph_errmsg(s));
    struct sph_diag dg;
    sph_diagnostics(s, &dg);
    CHECK(rc == 0 && dg.max_speed < 1e-2, "soil: layer at rest reached |v| = %g m/s", dg.max_speed);
    sph_destroy(s);
    remove(path);
    snprintf(path, sizeof path, "%s/soil.xdmf", dir);
    remove(path);
}

/* A footing (rigid body of 6 x 3 dummy particles) pushed into a weightless soil layer, periodic
 * in x, on a no-slip wall: the body arrays, its motion, contact force and /bodies output under
 * the sanitizers, and the body API's errors. */
static void test_body(const char *dir)
{
    struct sph_params p;
    sph_params_default(&p);
    const int nx = 12, ny = 6, nw = 3, nb = 3, bx0 = 3, bx1 = 9;
    const long n = (long)nx * (ny + nw) + (long)(bx1 - bx0) * nb;
    const double v = -0.02;
    p.dx = 0.01;
    p.h = 0.012;
    p.domain_hi[0] = nx * p.dx;
    p.domain_hi[1] = (ny + nb + 2) * p.dx;
    p.side_lo[0] = p.side_hi[0] = SPH_SIDE_PERIODIC;
    p.soil = 1;
    p.soil_E = 15e6; p.soil_nu = 0.35; p.soil_phi = 0.0; p.soil_c = 30e3; p.soil_psi = 0.0;
    p.soil_rho = 1800.0; p.soil_av_alpha = 0.1;
    p.n_bodies = 1;
    struct sim *s = sph_create();
    CHECK(sph_body_set(s, 1, "footing", 0.0, v, 0.06) == SPH_ESTATE, "body: set before configure is not SPH_ESTATE");
    int rc = sph_configure(s, &p);
    CHECK(sph_body_set(s, 2, "footing", 0.0, v, 0.06) == SPH_EINVAL, "body: body 2 of 1 accepted");
    CHECK(sph_body_set(s, 1, "foot/ing", 0.0, v, 0.06) == SPH_EINVAL, "body: a name with '/' accepted");
    CHECK(sph_body_set(s, 1, "footing", 0.0, v, 0.0) == SPH_EINVAL, "body: width 0 accepted");
    if (!rc) rc = sph_alloc_particles(s, n, 1);
    if (!rc) {
        double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
        double *rho = sph_field_f64(s, "rho"), *nyw = sph_field_f64(s, "wall_ny"), *d = sph_field_f64(s, "wall_d");
        int *type = sph_field_i32(s, "type"), *body = sph_field_i32(s, "body");
        CHECK(body != NULL, "body: no `body` field with n_bodies = 1");
        long k = 0;
        for (int j = -nw; j < ny; j++)
            for (int i = 0; i < nx; i++, k++) {
                x[k] = (i + 0.5) * p.dx;
                y[k] = (j + 0.5) * p.dx;
                type[k] = j < 0 ? SPH_WALL : SPH_SOIL;
                if (j < 0) { nyw[k] = 1.0; d[k] = -y[k]; }
            }
        for (int j = 0; j < nb; j++)
            for (int i = bx0; i < bx1; i++, k++) {
                x[k] = (i + 0.5) * p.dx;
                y[k] = (ny + j + 0.5) * p.dx;
                type[k] = SPH_WALL;
                body[k] = 1;
                nyw[k] = -1.0;
                d[k] = (j + 0.5) * p.dx;
            }
        for (k = 0; k < n; k++) { m[k] = p.soil_rho * p.dx * p.dx; rho[k] = p.soil_rho; }
        CHECK(sph_prepare(s) == SPH_EINVAL, "body: prepare with an undefined body is not SPH_EINVAL");
        rc = sph_body_set(s, 1, "footing", 0.0, v, (bx1 - bx0) * p.dx);
        if (!rc) rc = sph_prepare(s);
    }
    char path[600];
    snprintf(path, sizeof path, "%s/body.h5", dir);
    if (!rc) rc = sph_output_open(s, path, "", NULL);
    if (!rc) rc = sph_output_frame(s);
    if (!rc) rc = sph_step(s, 100);
    if (!rc) rc = sph_output_frame(s);
    struct sph_body_state b = { 0 };
    if (!rc) rc = sph_body_state(s, 1, &b);
    if (!rc) rc = sph_output_close(s, "completed");
    CHECK(rc == 0, "body: footing run failed (%d): %s", rc, sph_errmsg(s));
    double t = sph_time(s);
    CHECK(rc == 0 && rel_err(b.uy, v * t) < 1e-12 && b.ux == 0.0, "body: displacement (%g, %g), want (0, %g)",
          b.ux, b.uy, v * t);
    CHECK(rc == 0 && b.fy > 0.0 && isfinite(b.fx) && fabs(b.pressure * (bx1 - bx0) * p.dx - b.fy) < 1e-9 * b.fy,
          "body: force (%g, %g) N/m, pressure %g Pa", b.fx, b.fy, b.pressure);
    CHECK(sph_body_state(s, 2, &b) == SPH_EINVAL, "body: state of body 2 of 1 is not SPH_EINVAL");
    CHECK(sph_body_name(s, 1) && !strcmp(sph_body_name(s, 1), "footing"), "body: name of body 1");
    sph_destroy(s);
    if (rc == 0) {
        hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
        hid_t ds = f >= 0 ? H5Dopen2(f, "/bodies/footing/pressure", H5P_DEFAULT) : -1;
        hsize_t rows = 0;
        if (ds >= 0) {
            hid_t sp = H5Dget_space(ds);
            H5Sget_simple_extent_dims(sp, &rows, NULL);
            H5Sclose(sp);
            H5Dclose(ds);
        }
        if (f >= 0) H5Fclose(f);
        CHECK(rows == 2, "body: /bodies/footing/pressure has %llu rows, want 2", (unsigned long long)rows);
    }
    remove(path);
    snprintf(path, sizeof path, "%s/body.xdmf", dir);
    remove(path);
}

/* A water jet from an emitter falling onto a no-slip floor and leaving through an outflow box:
 * particle insertion (array growth) and removal (compaction) under the sanitizers, the
 * bookkeeping fluid = initial + emitted - removed, and the emitter API's errors. */
static void test_emitter(void)
{
    struct sph_params p;
    sph_params_default(&p);
    const int nx = 30, nw = 3;
    const long n = (long)nx * nw;
    p.dx = 0.01;
    p.h = 0.012;
    p.c0 = 30.0;
    p.gravity[1] = -9.81;
    p.domain_hi[0] = nx * p.dx;
    p.domain_hi[1] = 0.3;
    p.n_emitters = 1;
    p.n_outflows = 1;
    struct sim *s = sph_create();
    int rc = sph_configure(s, &p);
    CHECK(sph_emitter_set(s, 1, "jet", 0.05, 0.2, 0.05, 0.215, 1.0, 0.0, 1000.0, 0.1, 0.0) == SPH_EINVAL,
          "emitter: a segment of 1.5 dx accepted");
    CHECK(sph_outflow_set(s, 1, "drain", 0.3, 0.0, 0.2, 0.3, 0.0) == SPH_EINVAL, "emitter: an empty outflow box accepted");
    if (!rc) rc = sph_alloc_particles(s, n, 1);
    if (!rc) {
        double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
        double *rho = sph_field_f64(s, "rho"), *nyw = sph_field_f64(s, "wall_ny"), *d = sph_field_f64(s, "wall_d");
        int *type = sph_field_i32(s, "type"), *id = sph_field_i32(s, "id");
        long k = 0;
        for (int j = -nw; j < 0; j++)
            for (int i = 0; i < nx; i++, k++) {
                x[k] = (i + 0.5) * p.dx;
                y[k] = (j + 0.5) * p.dx;
                type[k] = SPH_WALL;
                nyw[k] = 1.0;
                d[k] = -y[k];
                m[k] = 1000.0 * p.dx * p.dx;
                rho[k] = 1000.0;
                id[k] = (int)k;
            }
        CHECK(sph_prepare(s) == SPH_EINVAL, "emitter: prepare with unset emitters is not SPH_EINVAL");
        rc = sph_emitter_set(s, 1, "jet", 0.05, 0.2, 0.05, 0.22, 1.0, 0.0, 1000.0, 0.1, 0.0);
        if (!rc) rc = sph_outflow_set(s, 1, "drain", 0.25, 0.0, 0.3, 0.3, 0.0);
        if (!rc) rc = sph_prepare(s);
    }
    if (!rc) rc = sph_advance_to(s, 0.5, 0);
    struct sph_flow_state e = { 0 }, o = { 0 };
    if (!rc) rc = sph_emitter_state(s, 1, &e) | sph_outflow_state(s, 1, &o);
    CHECK(rc == 0, "emitter: jet run failed (%d): %s", rc, sph_errmsg(s));
    long fluid = 0;
    int *type = sph_field_i32(s, "type");
    for (long i = 0; i < sph_count(s); i++) fluid += type[i] == SPH_FLUID;
    CHECK(rc == 0 && e.count > 0 && o.count > 0 && fluid == e.count - o.count,
          "emitter: fluid %ld != emitted %ld - removed %ld", fluid, e.count, o.count);
    CHECK(rc == 0 && rel_err(e.flux, 2 * p.dx * 1.0) < 1e-12, "emitter: flux %g, want %g", e.flux, 2 * p.dx);
    sph_destroy(s);
}

/* Saturated soil under water (seepage coupling), periodic in x on a no-slip wall, with a screen
 * row in the water and an outflow box at the top: pair lists, porosity, pressure share, implicit
 * drag kicks, screen type swap, particle removal and the porosity output under the sanitizers.
 * With substeps > 1 the same on a stiff soil in multi-rate stepping (the substeps' record
 * refresh, periodic soil ghosts included). */
static void test_seepage(const char *dir, int substeps)
{
    struct sph_params p;
    sph_params_default(&p);
    p.soil_substeps = substeps;
    const int nx = 12, ns = 6, nwat = 5, nw = 3;
    p.dx = 0.01;
    p.h = 0.012;
    p.c0 = 20.0;
    p.gravity[1] = -9.81;
    p.domain_hi[0] = nx * p.dx;
    p.domain_hi[1] = (ns + nwat + 2) * p.dx;
    p.side_lo[0] = p.side_hi[0] = SPH_SIDE_PERIODIC;
    p.soil = 1;
    p.soil_E = substeps > 1 ? 1e7 : 5e5; p.soil_nu = 0.3; p.soil_phi = 30.0; p.soil_c = 0.0; p.soil_psi = 0.0;
    p.soil_rho = 1608.0; p.soil_av_alpha = 0.1;
    p.seepage = 1; p.seepage_porosity = 0.4; p.seepage_k = 1e-4;
    p.n_outflows = 1;
    const long n = (long)nx * (nw + 2 * ns + nwat + 1);
    struct sim *s = sph_create();
    int rc = sph_configure(s, &p);
    if (!rc) rc = sph_outflow_set(s, 1, "top", 0.0, (ns + nwat - 1) * p.dx, nx * p.dx, p.domain_hi[1], 0.0);
    if (!rc) rc = sph_alloc_particles(s, n, 1);
    if (!rc) {
        double *x = sph_field_f64(s, "x"), *y = sph_field_f64(s, "y"), *m = sph_field_f64(s, "mass");
        double *rho = sph_field_f64(s, "rho"), *nyw = sph_field_f64(s, "wall_ny"), *d = sph_field_f64(s, "wall_d");
        double *syy = sph_field_f64(s, "syy");
        int *type = sph_field_i32(s, "type");
        long k = 0;
        for (int j = -nw; j < ns + nwat; j++)
            for (int pass = 0; pass < (j >= 0 && j < ns ? 2 : 1); pass++) /* soil rows: soil + pore water */
                for (int i = 0; i < nx; i++, k++) {
                    x[k] = (i + 0.5) * p.dx;
                    y[k] = (j + 0.5) * p.dx;
                    int soil = j >= 0 && j < ns && pass == 0;
                    type[k] = j < 0 ? SPH_WALL : soil ? SPH_SOIL : SPH_FLUID;
                    rho[k] = soil ? p.soil_rho : p.rho0;
                    m[k] = rho[k] * p.dx * p.dx;
                    if (j < 0) { nyw[k] = 1.0; d[k] = -y[k]; }
                    if (soil) syy[k] = -1008.0 * 9.81 * (ns * p.dx - y[k]);
                }
        for (int i = 0; i < nx; i++, k++) { /* a screen row in the free water: invisible to it */
            x[k] = (i + 0.5) * p.dx;
            y[k] = (ns + 2.0) * p.dx;
            type[k] = SPH_SCREEN;
            rho[k] = p.rho0;
            m[k] = p.rho0 * p.dx * p.dx;
            nyw[k] = 1.0;
            d[k] = 0.5 * p.dx;
        }
        rc = k == n ? sph_prepare(s) : -100;
    }
    long n0 = sph_count(s);
    char path[600];
    snprintf(path, sizeof path, "%s/seepage%d.h5", dir, substeps);
    if (!rc) rc = sph_output_open(s, path, "", NULL);
    if (!rc) rc = sph_step(s, 60);
    if (!rc) rc = sph_output_frame(s);
    if (!rc) rc = sph_output_close(s, "completed");
    CHECK(rc == 0, "seepage (%d substeps): run failed (%d): %s", substeps, rc, sph_errmsg(s));
    CHECK(rc == 0 && sph_field_f64(s, "porosity") != NULL, "seepage: no porosity field");
    CHECK(rc == 0 && sph_count(s) < n0, "seepage: the outflow removed nothing (%ld of %ld left)", sph_count(s), n0);
    struct sph_diag dg;
    sph_diagnostics(s, &dg);
    CHECK(rc == 0 && dg.max_speed < 0.2, "seepage (%d substeps): layer reached |v| = %g m/s", substeps,
          dg.max_speed);
    sph_destroy(s);
    remove(path);
    snprintf(path, sizeof path, "%s/seepage%d.xdmf", dir, substeps);
    remove(path);
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    char dir[512];
    snprintf(dir, sizeof dir, "%s/scoursph-selftest-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir)) {
        fprintf(stderr, "selftest: cannot create a temporary directory under %s: %s\n", dir, strerror(errno));
        return 2;
    }
    const double hs[] = { 0.012, 1.0 };
    for (int k = 0; k < 2; k++) {
        test_kernel_normalisation(hs[k]);
        test_kernel_shape(hs[k]);
        test_kernel_gradient(hs[k]);
    }
    test_eos();
    test_neighbours_lattice();
    test_neighbours(1);
    test_neighbours(0);
    test_dambreak(dir);
    test_errors(dir);
    test_checkpoint(dir);
    test_soil(dir);
    test_body(dir);
    test_emitter();
    test_seepage(dir, 1);
    test_seepage(dir, 4);
    rmdir(dir);
    printf("selftest: %d passed, %d failed (threads %d)\n", n_pass, n_fail, sph_set_threads(0));
    return n_fail ? 1 : 0;
}
